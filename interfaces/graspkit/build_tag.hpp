#pragma once
// The build tag: what must match between the host and a plugin for C++ objects (std::string,
// std::vector, Eigen types, exceptions) to cross the boundary safely. It is computed from
// predefined macros in the plugin's own translation unit, so it describes how the plugin was
// really compiled, not what its build system claims.
//
//   compiler and major.minor version  - layout and exception ABI
//   libstdc++ release + dual ABI flag - std::string / std::list layout
//   C++ standard                      - inline-variable and library differences
//   ndebug / debug                    - the build type as far as it can be seen from code
//
// Eigen's static alignment is included too: a plugin compiled with -mavx would lay out
// fixed-size Eigen members differently from an SSE2 host and corrupt memory silently.
#include <Eigen/Core>

#define GRASPKIT_STRINGIFY_IMPL(x) #x
#define GRASPKIT_STRINGIFY(x) GRASPKIT_STRINGIFY_IMPL(x)

#if defined(__clang__)
#define GRASPKIT_TAG_COMPILER \
  "clang-" GRASPKIT_STRINGIFY(__clang_major__) "." GRASPKIT_STRINGIFY(__clang_minor__)
#elif defined(__GNUC__)
#define GRASPKIT_TAG_COMPILER "gcc-" GRASPKIT_STRINGIFY(__GNUC__) "." GRASPKIT_STRINGIFY(__GNUC_MINOR__)
#else
#define GRASPKIT_TAG_COMPILER "unknown-compiler"
#endif

#if defined(_GLIBCXX_RELEASE)
#define GRASPKIT_TAG_STDLIB \
  "libstdc++-" GRASPKIT_STRINGIFY(_GLIBCXX_RELEASE) "-abi" GRASPKIT_STRINGIFY(_GLIBCXX_USE_CXX11_ABI)
#elif defined(_LIBCPP_VERSION)
#define GRASPKIT_TAG_STDLIB "libc++-" GRASPKIT_STRINGIFY(_LIBCPP_VERSION)
#else
#define GRASPKIT_TAG_STDLIB "unknown-stdlib"
#endif

#if defined(NDEBUG)
#define GRASPKIT_TAG_BUILD "ndebug"
#else
#define GRASPKIT_TAG_BUILD "debug"
#endif

#define GRASPKIT_BUILD_TAG_COMPUTED                                                       \
  GRASPKIT_TAG_COMPILER ";" GRASPKIT_TAG_STDLIB ";cxx" GRASPKIT_STRINGIFY(__cplusplus) ";" \
      GRASPKIT_TAG_BUILD ";eigen-align" GRASPKIT_STRINGIFY(EIGEN_MAX_STATIC_ALIGN_BYTES)

// Tests build deliberately mismatched plugins by overriding the tag.
#if defined(GRASPKIT_BUILD_TAG_OVERRIDE)
#define GRASPKIT_BUILD_TAG GRASPKIT_BUILD_TAG_OVERRIDE
#else
#define GRASPKIT_BUILD_TAG GRASPKIT_BUILD_TAG_COMPUTED
#endif
