// Whether wall-clock bounds mean anything in this build: not under sanitizers or without optimisation
// (the timing tests then only print). Thread-safety: constant.
#pragma once

namespace smc::test {

#if defined(__SANITIZE_ADDRESS__) || defined(__SANITIZE_THREAD__) || !defined(NDEBUG) || !defined(__OPTIMIZE__)
inline constexpr bool kTimingIsMeaningful = false;
#elif defined(__has_feature)
#if __has_feature(address_sanitizer) || __has_feature(thread_sanitizer) || __has_feature(undefined_behavior_sanitizer)
inline constexpr bool kTimingIsMeaningful = false;
#else
inline constexpr bool kTimingIsMeaningful = true;
#endif
#else
inline constexpr bool kTimingIsMeaningful = true;
#endif

}  // namespace smc::test
