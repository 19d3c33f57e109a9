#pragma once
// Whether the test runs in a sanitizer build (`make test-asan`, `make test-tsan`).
//
// The sanitizers make the tests 2 to 35 times slower (AddressSanitizer + UBSan: 10 times over
// the tests that run under it; ThreadSanitizer up to 60 times on a regridding air run). The 27
// tests that take 5 s or more in a Release build, 91 % of the suite's CPU time, would not fit
// CI's time under them, so they skip themselves there, first thing, with
//   if (tpn::testing::kSanitizedBuild) GTEST_SKIP() << "<Release time>; <what covers its code>";
// Each names the smaller tests that run the same code under the sanitizers. The one test of 5 s or
// more that stays, GeneticSearch.OneAndTwoThreadsGiveTheSameSearch (14 s), the only one of the
// search's parallel evaluation, evaluates 4 candidates there in place of 12.

namespace tpn::testing {

// GCC's macros (clang, which `make fuzz` uses, does not build these suites).
#if defined(__SANITIZE_ADDRESS__) || defined(__SANITIZE_THREAD__)
inline constexpr bool kSanitizedBuild = true;
#else
inline constexpr bool kSanitizedBuild = false;
#endif

}  // namespace tpn::testing
