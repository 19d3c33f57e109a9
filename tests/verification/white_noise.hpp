// Test helper: reproducible white noise for the acoustics verification tests.
#pragma once

#include <cmath>
#include <cstdint>
#include <random>
#include <vector>

namespace tpn::acoustics::testing {

// Zero-mean uniform noise of variance σ² from mt19937_64's (standard-fixed) bits: u ∈ [0, 1) from
// the top 53 bits, p = σ·√3·(2u − 1). Uniform white noise has the same flat spectrum as Gaussian.
inline std::vector<double> WhiteNoise(std::size_t n, double sigma, std::uint64_t seed) {
  std::mt19937_64 gen(seed);
  std::vector<double> p(n);
  const double scale = sigma * std::sqrt(3.0);
  for (double& v : p) v = scale * (2.0 * static_cast<double>(gen() >> 11) * 0x1.0p-53 - 1.0);
  return p;
}

}  // namespace tpn::acoustics::testing
