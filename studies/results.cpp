#include "studies/results.hpp"

#include <algorithm>
#include <cmath>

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

std::vector<UnsettledRecord> UnsettledRecords(const std::vector<CaseResult>& results,
                                              double threshold_dB) {
  constexpr std::string_view kPrefix = "microphones.";
  constexpr std::string_view kSuffix = ".settling.change_dB";
  std::vector<UnsettledRecord> unsettled;
  for (const CaseResult& r : results) {
    if (!r.ok) continue;
    for (const auto& [path, change_dB] : r.metrics) {  // a std::map: by microphone name
      const std::string_view p(path);
      if (p.size() <= kPrefix.size() + kSuffix.size() || !p.starts_with(kPrefix) ||
          !p.ends_with(kSuffix) || std::abs(change_dB) <= threshold_dB)
        continue;
      const std::string_view name =
          p.substr(kPrefix.size(), p.size() - kPrefix.size() - kSuffix.size());
      if (name.find('.') != std::string_view::npos) continue;  // not a microphone's own settling
      unsettled.push_back({r.id, std::string(name), change_dB});
    }
  }
  return unsettled;
}

}  // namespace tpn::studies
