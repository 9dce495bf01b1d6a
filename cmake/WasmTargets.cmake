# WASM half of the build (emcmake): two modules and tiers 2-4 of the tests.
# Flags are those that work with Debian's emscripten 3.1.6 (../shared/notes/toolchain.md).

# The core throws groovenet::Error; the bindings catch it and throw a JavaScript Error.
target_compile_options(groovenet_core PUBLIC -fexceptions)
target_link_options(groovenet_core PUBLIC -fexceptions)

find_program(NODE_EXECUTABLE node REQUIRED)
set(GROOVENET_WASM_OUT ${CMAKE_BINARY_DIR}/wasm)
# DYNAMIC_EXECUTION=0: embind then builds no code from strings, which a strict CSP forbids.
set(wasm_common_link --bind -O3 -sALLOW_MEMORY_GROWTH=1 -sMODULARIZE=1 -sEXPORT_ES6=1 -sDYNAMIC_EXECUTION=0)

# Binding files by name: wasm/bind_*.cpp all go into the page/node module; the audio ones
# (wasm/bind_audio*.cpp) also into the worklet module.
file(GLOB GROOVENET_BIND_SOURCES CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/wasm/bind_*.cpp)
file(GLOB GROOVENET_BIND_AUDIO_SOURCES CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/wasm/bind_audio*.cpp)

# For the page (main thread or Worker) and for node.
add_executable(groovenet_wasm ${GROOVENET_BIND_SOURCES})
target_link_libraries(groovenet_wasm PRIVATE groovenet_core)
target_link_options(groovenet_wasm PRIVATE ${wasm_common_link}
  -sENVIRONMENT=web,worker,node -sEXPORT_NAME=createGrooveNet)
set_target_properties(groovenet_wasm PROPERTIES OUTPUT_NAME groovenet SUFFIX ".mjs"
  RUNTIME_OUTPUT_DIRECTORY ${GROOVENET_WASM_OUT})

# For the AudioWorklet: no browser globals (URL, fetch, TextDecoder...) and synchronous
# instantiation from a WebAssembly.Module compiled on the main thread. Audio only, to stay small.
add_executable(groovenet_worklet_wasm ${GROOVENET_BIND_AUDIO_SOURCES})
target_link_libraries(groovenet_worklet_wasm PRIVATE groovenet_core)
target_link_options(groovenet_worklet_wasm PRIVATE ${wasm_common_link}
  -sENVIRONMENT=shell -sWASM_ASYNC_COMPILATION=0 -sEXPORT_NAME=createGrooveNetWorklet)
set_target_properties(groovenet_worklet_wasm PROPERTIES OUTPUT_NAME groovenet-worklet SUFFIX ".mjs"
  RUNTIME_OUTPUT_DIRECTORY ${GROOVENET_WASM_OUT})

# Tier 2: the same doctest suite, run by node. NODERAWFS lets tests read ../shared/data.
set(node_emulator ${NODE_EXECUTABLE} --no-experimental-fetch)
target_compile_definitions(groovenet_core_tests PRIVATE DOCTEST_CONFIG_COLORS_NONE)
target_link_options(groovenet_core_tests PRIVATE -O3 -sALLOW_MEMORY_GROWTH=1 -sENVIRONMENT=node
  -sNODERAWFS=1 -sEXIT_RUNTIME=1)
# .cjs: the project's package.json says "type": "module", and these are CommonJS scripts.
set_target_properties(groovenet_core_tests groovenet_kernel_bench PROPERTIES
  CROSSCOMPILING_EMULATOR "${node_emulator}" SUFFIX ".cjs")
target_link_options(groovenet_kernel_bench PRIVATE -O3 -sALLOW_MEMORY_GROWTH=1 -sENVIRONMENT=node -sEXIT_RUNTIME=1)
include(/usr/lib/cmake/doctest/doctest.cmake)  # find_package(doctest) fails under emcmake
doctest_discover_tests(groovenet_core_tests TEST_PREFIX "wasm:" PROPERTIES LABELS wasm)

# The static site: web/, these modules, Three.js and models/, assembled for serving or deploying.
set(GROOVENET_SITE_DIR ${CMAKE_BINARY_DIR}/site)
add_custom_target(site ALL
  COMMAND ${NODE_EXECUTABLE} ${CMAKE_SOURCE_DIR}/scripts/build-site.mjs
          --wasm-dir ${GROOVENET_WASM_OUT} --out ${GROOVENET_SITE_DIR}
  DEPENDS groovenet_wasm groovenet_worklet_wasm
  COMMENT "Assembling the static site in ${GROOVENET_SITE_DIR}")

# Tier 3: node tests of the WASM module's JavaScript API.
add_test(NAME node:wasm-api
  COMMAND ${NODE_EXECUTABLE} --no-experimental-fetch --test ${CMAKE_SOURCE_DIR}/tests/node/)
# Tier 4: the served page in headless Chromium, one CTest test per file (each starts its own
# server and browser), so that each has its own time limit and a failure names its file.
file(GLOB GROOVENET_E2E_TESTS CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/tests/e2e/*.test.mjs)
set(GROOVENET_E2E_NAMES)
foreach(e2e_file ${GROOVENET_E2E_TESTS})
  get_filename_component(e2e_name ${e2e_file} NAME_WE)
  add_test(NAME e2e:${e2e_name} COMMAND ${NODE_EXECUTABLE} --test --test-concurrency=1 ${e2e_file})
  list(APPEND GROOVENET_E2E_NAMES e2e:${e2e_name})
endforeach()
# Node tests compare WASM against the native CLI built in this folder (scripts/test builds both).
set(GROOVENET_NATIVE_BUILD_DIR ${CMAKE_SOURCE_DIR}/build/native CACHE PATH "Native build folder the node tests compare against")
set_tests_properties(node:wasm-api ${GROOVENET_E2E_NAMES} PROPERTIES ENVIRONMENT
  "GROOVENET_WASM_DIR=${GROOVENET_WASM_OUT};GROOVENET_NATIVE_BUILD_DIR=${GROOVENET_NATIVE_BUILD_DIR};GROOVENET_SITE_DIR=${GROOVENET_SITE_DIR}")
set_tests_properties(node:wasm-api PROPERTIES LABELS node)
# Alone: the frame-rate check and the budgets measure software rendering and real-time audio,
# which other tests would slow down.
set_tests_properties(${GROOVENET_E2E_NAMES} PROPERTIES LABELS e2e TIMEOUT 300 RUN_SERIAL TRUE)
