// Wall-clock bounds in tests (a child's kill timeout, "stops within N s") are set for the
// Release build. The sanitizer build (-DGROVE_SANITIZE=ON: ASan + UBSan, LibTorch-using code
// instrumented too) runs the same code several times slower, so there those bounds are scaled
// by kSanitizerSlowdown, the same factor as CTest's per-test timeout (3000 s instead of 600 s,
// tests/CMakeLists.txt). The Release bounds and every non-timing assertion stay as they are.
#pragma once

#if defined(__SANITIZE_ADDRESS__)
#define GROVE_TEST_UNDER_ASAN 1
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
#define GROVE_TEST_UNDER_ASAN 1
#endif
#endif

namespace grove::test {

#ifdef GROVE_TEST_UNDER_ASAN
inline constexpr double kSanitizerSlowdown = 5.0;
#else
inline constexpr double kSanitizerSlowdown = 1.0;
#endif

// `seconds` as a bound for this build: unchanged in Release, kSanitizerSlowdown times it under ASan.
inline constexpr double scaled_seconds(double seconds) { return seconds * kSanitizerSlowdown; }
inline constexpr int scaled_seconds(int seconds) { return static_cast<int>(seconds * kSanitizerSlowdown); }

}  // namespace grove::test
