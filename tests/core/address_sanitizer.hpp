#pragma once
// GROOVENET_UNDER_ASAN is defined when the build has AddressSanitizer: gcc says so by
// __SANITIZE_ADDRESS__, clang by __has_feature.
#if defined(__SANITIZE_ADDRESS__)
#define GROOVENET_UNDER_ASAN 1
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
#define GROOVENET_UNDER_ASAN 1
#endif
#endif
