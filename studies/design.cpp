#include "studies/design.hpp"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <random>

namespace tpn::studies {
namespace {

// Level l of f: its key and the keys that go with it (Factor::with), in that order.
void AppendLevel(const Factor& f, std::size_t l, Settings& s) {
  s.emplace_back(f.key, f.levels[l]);
  for (const auto& [key, values] : f.with) s.emplace_back(key, values[l]);
}

std::vector<Settings> FullFactorial(const std::vector<Factor>& factors) {
  std::vector<Settings> cases{{}};
  for (const Factor& f : factors) {
    std::vector<Settings> next;
    next.reserve(cases.size() * f.levels.size());
    for (const Settings& s : cases)
      for (std::size_t l = 0; l < f.levels.size(); ++l) {
        next.push_back(s);
        AppendLevel(f, l, next.back());
      }
    cases = std::move(next);
  }
  return cases;
}

// Each factor's first level is its base; `Settings` holds the factors' levels in order, so
// factor k's entries start where the entries of the factors before it end.
std::vector<Settings> OneAtATime(const std::vector<Factor>& factors) {
  Settings base;
  std::vector<std::size_t> first;
  for (const Factor& f : factors) {
    first.push_back(base.size());
    AppendLevel(f, 0, base);
  }
  std::vector<Settings> cases{base};
  for (std::size_t k = 0; k < factors.size(); ++k)
    for (std::size_t l = 1; l < factors[k].levels.size(); ++l) {
      Settings level;
      AppendLevel(factors[k], l, level);
      cases.push_back(base);
      std::copy(level.begin(), level.end(), cases.back().begin() + std::ptrdiff_t(first[k]));
    }
  return cases;
}

// A uniform draw in [0, 1) from the top 53 bits (std::uniform_real_distribution's algorithm is
// the library's choice; this is the same everywhere).
double Uniform(std::mt19937_64& rng) {
  return static_cast<double>(rng() >> 11) * 0x1.0p-53;
}

std::vector<Settings> LatinHypercube(const Design& d) {
  std::mt19937_64 rng(static_cast<std::uint64_t>(d.seed));
  const int n = d.samples;
  std::vector<Settings> cases(static_cast<std::size_t>(n));
  for (const Factor& f : d.factors) {
    std::vector<int> strata(static_cast<std::size_t>(n));
    for (int i = 0; i < n; ++i) strata[static_cast<std::size_t>(i)] = i;
    for (int i = n - 1; i > 0; --i)  // Fisher–Yates
      std::swap(strata[static_cast<std::size_t>(i)],
                strata[static_cast<std::size_t>(rng() % static_cast<std::uint64_t>(i + 1))]);
    for (int i = 0; i < n; ++i) {
      const double u = (strata[static_cast<std::size_t>(i)] + Uniform(rng)) / n;
      Settings& s = cases[static_cast<std::size_t>(i)];
      if (f.lower) {
        CaseValue v;
        v.number = f.logarithmic ? *f.lower * std::pow(*f.upper / *f.lower, u)
                                 : *f.lower + u * (*f.upper - *f.lower);
        if (f.integer) {
          v.kind = CaseValue::Kind::kInteger;
          v.number = std::round(v.number);
        }
        s.emplace_back(f.key, v);
      } else {
        const auto levels = f.levels.size();
        AppendLevel(f, std::min(levels - 1, static_cast<std::size_t>(u * double(levels))), s);
      }
    }
  }
  return cases;
}

bool Same(const Settings& a, const Settings& b) {
  if (a.size() != b.size()) return false;
  for (std::size_t k = 0; k < a.size(); ++k)
    if (a[k].first != b[k].first || a[k].second.Toml() != b[k].second.Toml()) return false;
  return true;
}

}  // namespace

std::vector<Settings> ExpandDesign(const Design& design) {
  switch (design.type) {
    case DesignType::kFullFactorial:
      return FullFactorial(design.factors);
    case DesignType::kOneAtATime:
      return OneAtATime(design.factors);
    case DesignType::kLatinHypercube:
      return LatinHypercube(design);
  }
  return {};
}

std::vector<Settings> ExpandDesigns(const std::vector<Design>& designs) {
  std::vector<Settings> all;
  for (const Design& d : designs)
    for (Settings& s : ExpandDesign(d)) {
      bool seen = false;
      for (const Settings& t : all) seen = seen || Same(s, t);
      if (!seen) all.push_back(std::move(s));
    }
  return all;
}

}  // namespace tpn::studies
