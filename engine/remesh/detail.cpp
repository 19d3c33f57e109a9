#include "remesh/detail.hpp"

#include <fmt/format.h>
#include <tbb/parallel_for.h>

#include "core/error.hpp"

namespace tpn::remesh::detail {

void CheckSize(std::string_view key, std::size_t given, std::size_t expected) {
  if (given == expected) return;
  throw core::InputError(core::ValueError(
      std::string(key), fmt::format("{} values", given), "one value per cell is needed",
      fmt::format("{} values (the grid's cell count)", expected)));
}

double DeterministicSum(std::span<const double> values) {
  constexpr std::size_t kChunk = 16384;
  const std::size_t chunks = (values.size() + kChunk - 1) / kChunk;
  std::vector<double> partial(chunks, 0.0);
  tbb::parallel_for(std::size_t{0}, chunks, [&](std::size_t c) {
    const std::size_t end = std::min(values.size(), (c + 1) * kChunk);
    double s = 0.0;
    for (std::size_t e = c * kChunk; e < end; ++e) s += values[e];
    partial[c] = s;
  });
  double total = 0.0;
  for (double p : partial) total += p;
  return total;
}

}  // namespace tpn::remesh::detail
