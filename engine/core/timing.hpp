// Wall-clock timing of solver stages (the figures reports and benchmarks print).
#pragma once

#include <chrono>

namespace tpn::core {

using Clock = std::chrono::steady_clock;

// Seconds of wall-clock time since `start`.
inline double SecondsSince(Clock::time_point start) {
  return std::chrono::duration<double>(Clock::now() - start).count();
}

}  // namespace tpn::core
