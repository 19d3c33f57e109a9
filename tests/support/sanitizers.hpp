#pragma once
// Whether the test runs in a sanitizer build (`make test-asan`, `make test-tsan`).
//
// The sanitizers make the tests 2 to 35 times slower (AddressSanitizer + UBSan: 11 times over
// the suite, measured). The 13 tests that take 15 s or more in a Release build, 80 % of the
// suite's CPU time, would not fit CI's time under them, so they skip themselves there, first
// thing, with
//   if (tpn::testing::kSanitizedBuild) GTEST_SKIP() << "<Release time>; <what covers its code>";
// Each names the smaller tests that run the same code under the sanitizers.
//
// ThreadSanitizer (`make test-tsan`) runs only the suites labelled parallel and is slower still
// (up to 50 times on a coupled run), so there the tests of 7 s or more in Release skip themselves
// too (kThreadSanitizedBuild).

namespace tpn::testing {

// GCC's macros (clang, which `make fuzz` uses, does not build these suites).
#if defined(__SANITIZE_THREAD__)
inline constexpr bool kThreadSanitizedBuild = true;
#else
inline constexpr bool kThreadSanitizedBuild = false;
#endif

#if defined(__SANITIZE_ADDRESS__) || defined(__SANITIZE_THREAD__)
inline constexpr bool kSanitizedBuild = true;
#else
inline constexpr bool kSanitizedBuild = false;
#endif

}  // namespace tpn::testing
