cmake_minimum_required(VERSION 3.20)
project(groovenet VERSION 0.1.0 LANGUAGES CXX)

# One root build. Natively: the core library, the `groovenet` CLI and the doctest suite.
# Under emcmake: the core, the WASM modules (page/node and AudioWorklet) and the same doctest
# suite as a node-run binary. The only platform switch is the single if(EMSCRIPTEN) below.

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

enable_testing()
list(APPEND CMAKE_MODULE_PATH ${CMAKE_CURRENT_SOURCE_DIR}/cmake)
include(ThirdParty)   # groovenet::eigen, groovenet::json, groovenet::doctest_headers

# Every .cpp under core/ belongs to the core: later pieces land by adding files, not by editing
# this list.
file(GLOB_RECURSE GROOVENET_CORE_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/core/*.cpp)
file(GLOB_RECURSE GROOVENET_CORE_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/tests/core/*.cpp)
file(GLOB GROOVENET_NATIVE_TEST_SOURCES_TO_CHECK ${CMAKE_CURRENT_SOURCE_DIR}/tests/native/*.cpp)
include(TestNameCheck)
groovenet_check_test_names(${GROOVENET_CORE_TEST_SOURCES} ${GROOVENET_NATIVE_TEST_SOURCES_TO_CHECK})

add_library(groovenet_core STATIC ${GROOVENET_CORE_SOURCES})
target_include_directories(groovenet_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/core)
target_link_libraries(groovenet_core PUBLIC groovenet::eigen groovenet::json)
target_compile_options(groovenet_core PRIVATE -Wall -Wextra)
set_source_files_properties(core/util/version.cpp PROPERTIES COMPILE_DEFINITIONS GROOVENET_VERSION="${PROJECT_VERSION}")

# The doctest suite of the core, the same sources in both homes.
add_executable(groovenet_core_tests ${GROOVENET_CORE_TEST_SOURCES})
target_link_libraries(groovenet_core_tests PRIVATE groovenet_core groovenet::doctest_headers)
target_compile_definitions(groovenet_core_tests PRIVATE
  GROOVENET_SOURCE_DIR="${CMAKE_CURRENT_SOURCE_DIR}"
  GROOVENET_SHARED_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/../shared/data")

# Benchmark kernel used to choose the WASM SIMD path (see bench/README.md). Not part of the
# default build: scripts/bench-wasm-simd builds it by name.
add_executable(groovenet_kernel_bench EXCLUDE_FROM_ALL bench/factored_kernel_bench.cpp)
target_link_libraries(groovenet_kernel_bench PRIVATE groovenet::eigen)

if(EMSCRIPTEN)
  include(WasmTargets)
else()
  include(NativeTargets)
endif()
