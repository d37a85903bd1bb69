#pragma once
// Whether this translation unit is built with AddressSanitizer (the asan preset): GCC defines
// __SANITIZE_ADDRESS__, Clang answers __has_feature(address_sanitizer). Statistical property
// tests run fewer random cases there (the asan preset looks for memory errors, which every case
// exercises alike; the default preset keeps the full counts and so the statistics).
namespace graspkit::test {

#if defined(__SANITIZE_ADDRESS__)
inline constexpr bool kSanitized = true;
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
inline constexpr bool kSanitized = true;
#else
inline constexpr bool kSanitized = false;
#endif
#else
inline constexpr bool kSanitized = false;
#endif

}  // namespace graspkit::test
