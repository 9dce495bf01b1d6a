# Native half of the build: the `groovenet` CLI and the native test tier.

# -DGROOVENET_SANITIZE=ON builds everything with AddressSanitizer and UndefinedBehaviorSanitizer;
# scripts/test runs the whole native suite that way too (build/sanitize, with the fuzzers).
# The fuzzers need the sanitizers, so GROOVENET_FUZZ turns them on as well.
option(GROOVENET_SANITIZE "Build with ASan and UBSan" OFF)
# -DGROOVENET_FUZZ=ON (clang only) adds the libFuzzer targets of tests/fuzz/ (scripts/fuzz).
option(GROOVENET_FUZZ "Build the libFuzzer targets (clang, ASan + UBSan)" OFF)
if(GROOVENET_SANITIZE OR GROOVENET_FUZZ)
  set(sanitizers -fsanitize=address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer)
  # Every target links groovenet::eigen, so its interface carries the flags to all of them.
  target_compile_options(groovenet_eigen INTERFACE ${sanitizers})
  target_link_options(groovenet_eigen INTERFACE ${sanitizers})
endif()
find_package(CLI11 2.1 REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(SNDFILE REQUIRED IMPORTED_TARGET sndfile>=1.1)
# Time-stretching (pitch kept) for the evaluation's tempo-following test.
pkg_check_modules(RUBBERBAND REQUIRED IMPORTED_TARGET rubberband>=2)
# Speed changes (tempo and pitch together) for the training augmentation.
pkg_check_modules(SAMPLERATE REQUIRED IMPORTED_TARGET samplerate)
# PNG plots (`features --plot x.png`): lines, text and the PNG encoder in one library.
pkg_check_modules(CAIRO REQUIRED IMPORTED_TARGET cairo>=1.16)
find_package(Threads REQUIRED)

file(GLOB_RECURSE GROOVENET_CLI_SOURCES CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/native/*.cpp)
add_executable(groovenet ${GROOVENET_CLI_SOURCES})
target_include_directories(groovenet PRIVATE ${CMAKE_SOURCE_DIR}/native)
target_link_libraries(groovenet PRIVATE groovenet_core CLI11::CLI11 PkgConfig::SNDFILE PkgConfig::RUBBERBAND PkgConfig::SAMPLERATE PkgConfig::CAIRO Threads::Threads)
target_compile_options(groovenet PRIVATE -Wall -Wextra)
# Where `generate`, `eval` and `soak` find the shipped default model when no -m is given; on one
# file only, so that the absolute path keeps the other files' compiler cache valid across clones.
set_source_files_properties(${CMAKE_SOURCE_DIR}/native/default_model.cpp PROPERTIES
  COMPILE_DEFINITIONS GROOVENET_MODELS_DIR="${CMAKE_SOURCE_DIR}/models")
set_target_properties(groovenet PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)

# Tier 1: the core's doctest suite, one CTest entry per test case.
include(doctest)
doctest_discover_tests(groovenet_core_tests TEST_PREFIX "native:" ADD_LABELS 1
  PROPERTIES LABELS native)

# Tier 1 too: doctest cases for the CLI's own pieces that need native libraries (the plots, the
# tempo change), the cache of fitted takes and the evaluation report's tables.
file(GLOB GROOVENET_NATIVE_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/tests/native/*.cpp)
add_executable(groovenet_native_tests ${GROOVENET_NATIVE_TEST_SOURCES}
  ${CMAKE_SOURCE_DIR}/native/descriptor_chart.cpp ${CMAKE_SOURCE_DIR}/native/png_plot.cpp
  ${CMAKE_SOURCE_DIR}/native/svg_plot.cpp ${CMAKE_SOURCE_DIR}/native/text_files.cpp
  ${CMAKE_SOURCE_DIR}/native/generation_options.cpp ${CMAKE_SOURCE_DIR}/native/model_io.cpp
  ${CMAKE_SOURCE_DIR}/native/tang_take_cache.cpp ${CMAKE_SOURCE_DIR}/native/evaluation_report.cpp
  ${CMAKE_SOURCE_DIR}/native/line_chart_svg.cpp ${CMAKE_SOURCE_DIR}/native/time_stretch.cpp
  ${CMAKE_SOURCE_DIR}/native/eval_songs.cpp ${CMAKE_SOURCE_DIR}/native/recipe_option.cpp
  ${CMAKE_SOURCE_DIR}/native/song_descriptor_cache.cpp ${CMAKE_SOURCE_DIR}/native/file_descriptors.cpp
  ${CMAKE_SOURCE_DIR}/native/audio_stream.cpp)
target_include_directories(groovenet_native_tests PRIVATE ${CMAKE_SOURCE_DIR}/native)
target_link_libraries(groovenet_native_tests PRIVATE groovenet_core groovenet::doctest_headers PkgConfig::CAIRO CLI11::CLI11
  PkgConfig::RUBBERBAND PkgConfig::SAMPLERATE PkgConfig::SNDFILE)
# The generation-option tests read the shipped model; the style classifier's, the real songs.
target_compile_definitions(groovenet_native_tests PRIVATE GROOVENET_MODELS_DIR="${CMAKE_SOURCE_DIR}/models"
  GROOVENET_SHARED_DATA_DIR="${CMAKE_SOURCE_DIR}/../shared/data")
set(native_test_properties LABELS native)
if(GROOVENET_SANITIZE OR GROOVENET_FUZZ)
  # fontconfig (cairo's text) keeps its caches until exit on purpose; LeakSanitizer would count them.
  list(APPEND native_test_properties ENVIRONMENT "LSAN_OPTIONS=suppressions=${CMAKE_SOURCE_DIR}/tests/native/lsan.supp")
endif()
doctest_discover_tests(groovenet_native_tests TEST_PREFIX "native:" ADD_LABELS 1
  PROPERTIES ${native_test_properties})

# The Dancer's AVX2 + FMA kernels: only this file is built for AVX2 and FMA, and the dispatcher
# (core/model/dancer_kernels.cpp) calls into it only where the CPU has both, so the binary still
# runs on any x86-64 (bench/README.md has the figures).
if(CMAKE_SYSTEM_PROCESSOR MATCHES "^(x86_64|AMD64|amd64)$")
  set_source_files_properties(${CMAKE_SOURCE_DIR}/core/model/dancer_kernels_avx2.cpp PROPERTIES COMPILE_OPTIONS "-mavx2;-mfma")
endif()

# -DGROOVENET_NATIVE_ARCH=native (or x86-64-v3, ...) compiles the core and the CLI for that CPU
# (AVX2/AVX-512 kernels in Eigen and in the compiler's vectorised loops; bench/README.md has the
# figures). The binary then runs only on such CPUs, so the default, empty, stays portable x86-64.
set(GROOVENET_NATIVE_ARCH "" CACHE STRING "-march for the native build (empty: portable x86-64)")
if(GROOVENET_NATIVE_ARCH)
  target_compile_options(groovenet_eigen INTERFACE -march=${GROOVENET_NATIVE_ARCH})
  message(STATUS "Native build for -march=${GROOVENET_NATIVE_ARCH}")
endif()

if(GROOVENET_FUZZ)
  include(FuzzTargets)
endif()

# What a user gets must not change by accident: `generate` writes the recorded BVH bit for bit.
# The record is of the release build, so a sanitized tree (another compiler, no CLI built) skips it.
if(NOT GROOVENET_SANITIZE AND NOT GROOVENET_FUZZ)
  add_test(NAME native:golden-bvh COMMAND ${CMAKE_SOURCE_DIR}/scripts/golden-bvh --cli $<TARGET_FILE:groovenet>)
  set_tests_properties(native:golden-bvh PROPERTIES LABELS native)
endif()
