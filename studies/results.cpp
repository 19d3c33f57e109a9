#include "studies/results.hpp"

#include <algorithm>

namespace tpn::studies {

const FactorValue* CaseResult::Factor(std::string_view key) const {
  const auto it =
      std::find_if(factors.begin(), factors.end(), [&](const auto& kv) { return kv.first == key; });
  return it == factors.end() ? nullptr : &it->second;
}

std::optional<double> CaseResult::Metric(std::string_view path) const {
  const auto it = metrics.find(std::string(path));
  if (it == metrics.end()) return std::nullopt;
  return it->second;
}

}  // namespace tpn::studies
