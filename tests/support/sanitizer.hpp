// Whether the test program runs with AddressSanitizer: GCC defines __SANITIZE_ADDRESS__, clang answers
// __has_feature(address_sanitizer), and the sanitizer build, which instruments the libraries but not the
// test programs' own code, defines APO_LINKED_WITH_SANITIZERS. A test of resident memory skips itself
// there, since the sanitizer's shadow memory and quarantine count in the resident size.
#pragma once

namespace apo::testing {

#if defined(__SANITIZE_ADDRESS__) || defined(APO_LINKED_WITH_SANITIZERS)
inline constexpr bool kAddressSanitizer = true;
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
inline constexpr bool kAddressSanitizer = true;
#else
inline constexpr bool kAddressSanitizer = false;
#endif
#else
inline constexpr bool kAddressSanitizer = false;
#endif

}  // namespace apo::testing
