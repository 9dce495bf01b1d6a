# Header-only dependencies, all from Debian packages, as interface targets:
#   groovenet::eigen            Eigen 3.4 (libeigen3-dev); under emcmake optionally patched, see below
#   groovenet::json             nlohmann/json (nlohmann-json3-dev)
#   groovenet::doctest_headers  doctest (doctest-dev)
#
# Under emcmake the host's /usr/include must never be on the include path (it holds glibc headers
# that break emscripten's libc), so each header tree is reached on its own: Eigen has its own
# folder, and the single-folder libraries are copied into the build tree.

add_library(groovenet_eigen INTERFACE)
add_library(groovenet::eigen ALIAS groovenet_eigen)
add_library(groovenet_json INTERFACE)
add_library(groovenet::json ALIAS groovenet_json)
add_library(groovenet_doctest_headers INTERFACE)
add_library(groovenet::doctest_headers ALIAS groovenet_doctest_headers)

if(NOT EMSCRIPTEN)
  find_package(Eigen3 3.4 REQUIRED NO_MODULE)
  find_package(nlohmann_json 3.10 REQUIRED)
  find_package(doctest REQUIRED)
  target_link_libraries(groovenet_eigen INTERFACE Eigen3::Eigen)
  target_link_libraries(groovenet_json INTERFACE nlohmann_json::nlohmann_json)
  target_link_libraries(groovenet_doctest_headers INTERFACE doctest::doctest)
  return()
endif()

find_path(GROOVENET_EIGEN_INCLUDE Eigen/Core PATHS /usr/include/eigen3 NO_DEFAULT_PATH NO_CMAKE_FIND_ROOT_PATH)
find_path(GROOVENET_JSON_INCLUDE nlohmann/json.hpp PATHS /usr/include NO_DEFAULT_PATH NO_CMAKE_FIND_ROOT_PATH)
find_path(GROOVENET_DOCTEST_INCLUDE doctest/doctest.h PATHS /usr/include NO_DEFAULT_PATH NO_CMAKE_FIND_ROOT_PATH)
foreach(dep EIGEN JSON DOCTEST)
  if(NOT GROOVENET_${dep}_INCLUDE)
    message(FATAL_ERROR "${dep} headers not found: run scripts/setup first")
  endif()
endforeach()

set(third_party ${CMAKE_BINARY_DIR}/third_party/include)
file(COPY ${GROOVENET_JSON_INCLUDE}/nlohmann DESTINATION ${third_party})
file(COPY ${GROOVENET_DOCTEST_INCLUDE}/doctest DESTINATION ${third_party})
target_include_directories(groovenet_json SYSTEM INTERFACE ${third_party})
target_include_directories(groovenet_doctest_headers SYSTEM INTERFACE ${third_party})

# WASM SIMD path. bench/README.md has the measurement behind the default.
#   eigen-sse : -msimd128 -msse -msse2, Eigen's SSE kernels mapped onto SIMD128 (patched Eigen)
#   simd128   : -msimd128 only; Eigen runs scalar code that clang auto-vectorizes
#   none      : plain WASM MVP
set(GROOVENET_WASM_SIMD "eigen-sse" CACHE STRING "WASM SIMD path: eigen-sse, simd128 or none")
set_property(CACHE GROOVENET_WASM_SIMD PROPERTY STRINGS eigen-sse simd128 none)

if(GROOVENET_WASM_SIMD STREQUAL "eigen-sse")
  include(PatchEigenForWasm)
  groovenet_patch_eigen_for_wasm(${GROOVENET_EIGEN_INCLUDE} ${CMAKE_BINARY_DIR}/third_party/eigen3 patched_eigen)
  target_include_directories(groovenet_eigen SYSTEM INTERFACE ${patched_eigen})
  target_compile_options(groovenet_eigen INTERFACE -msimd128 -msse -msse2)
  target_link_options(groovenet_eigen INTERFACE -msimd128)
elseif(GROOVENET_WASM_SIMD STREQUAL "simd128")
  target_include_directories(groovenet_eigen SYSTEM INTERFACE ${GROOVENET_EIGEN_INCLUDE})
  target_compile_options(groovenet_eigen INTERFACE -msimd128)
  target_link_options(groovenet_eigen INTERFACE -msimd128)
elseif(GROOVENET_WASM_SIMD STREQUAL "none")
  target_include_directories(groovenet_eigen SYSTEM INTERFACE ${GROOVENET_EIGEN_INCLUDE})
else()
  message(FATAL_ERROR "GROOVENET_WASM_SIMD must be eigen-sse, simd128 or none, not '${GROOVENET_WASM_SIMD}'")
endif()
message(STATUS "WASM SIMD path: ${GROOVENET_WASM_SIMD}")
