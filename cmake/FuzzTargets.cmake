# libFuzzer targets of the parsers (tests/fuzz/), with AddressSanitizer and
# UndefinedBehaviorSanitizer, in the sanitized tree beside the sanitized test suites, so that one
# instrumented build of the core serves both (`scripts/build sanitize` makes build/sanitize).
# Every target links groovenet::eigen, so its interface carries the instrumentation to the core.
# CTest there (label fuzz) makes the seed corpus and runs each target for GROOVENET_FUZZ_SECONDS.
if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
  message(FATAL_ERROR "GROOVENET_FUZZ needs clang (libFuzzer): configure with -DCMAKE_CXX_COMPILER=clang++")
endif()
# The sanitizers come from NativeTargets.cmake; here only libFuzzer's coverage feedback. The test
# suites linked against this core take the coverage hooks from the sanitizer runtime, unused.
target_compile_options(groovenet_eigen INTERFACE -fsanitize=fuzzer-no-link)

set(GROOVENET_FUZZ_SECONDS 10 CACHE STRING "seconds each fuzz target runs under CTest")
set(GROOVENET_FUZZ_SHARED_DATA "${CMAKE_SOURCE_DIR}/../shared/data" CACHE PATH "real files for the seed corpus (optional)")
set(corpus ${CMAKE_BINARY_DIR}/corpus)

add_executable(groovenet_fuzz_seeds tests/fuzz/make_seeds.cpp native/audio_file.cpp native/model_io.cpp native/text_files.cpp)
target_include_directories(groovenet_fuzz_seeds PRIVATE ${CMAKE_SOURCE_DIR}/native)
target_link_libraries(groovenet_fuzz_seeds PRIVATE groovenet_core PkgConfig::SNDFILE)
set_target_properties(groovenet_fuzz_seeds PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)

add_custom_target(fuzzers)
add_dependencies(fuzzers groovenet_fuzz_seeds)
add_test(NAME fuzz:seeds COMMAND groovenet_fuzz_seeds ${corpus} ${CMAKE_SOURCE_DIR} ${GROOVENET_FUZZ_SHARED_DATA})
set_tests_properties(fuzz:seeds PROPERTIES LABELS fuzz FIXTURES_SETUP fuzz_corpus)

foreach(target bvh tang model_file descriptors)
  add_executable(fuzz_${target} tests/fuzz/fuzz_${target}.cpp)
  target_link_libraries(fuzz_${target} PRIVATE groovenet_core)
  target_link_options(fuzz_${target} PRIVATE -fsanitize=fuzzer)
  set_target_properties(fuzz_${target} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
  add_dependencies(fuzzers fuzz_${target})
  # New inputs go to a scratch folder; the seeds stay as made. A crash leaves its input in
  # artifacts/ of the build folder and fails the test.
  add_test(NAME fuzz:${target}
    COMMAND ${CMAKE_COMMAND} -E env ASAN_OPTIONS=detect_leaks=1:allocator_may_return_null=1
      $<TARGET_FILE:fuzz_${target}> -max_total_time=${GROOVENET_FUZZ_SECONDS} -rss_limit_mb=2048 -timeout=20
      -print_final_stats=1 -artifact_prefix=${CMAKE_BINARY_DIR}/artifacts/${target}-
      ${CMAKE_BINARY_DIR}/scratch/${target} ${corpus}/${target})
  set_tests_properties(fuzz:${target} PROPERTIES LABELS fuzz FIXTURES_REQUIRED fuzz_corpus
    TIMEOUT 600)
  file(MAKE_DIRECTORY ${CMAKE_BINARY_DIR}/scratch/${target} ${CMAKE_BINARY_DIR}/artifacts)
endforeach()
