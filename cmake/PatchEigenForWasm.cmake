# Eigen 3.4.0 has no WASM SIMD backend. Compiled with -msse -msse2, emscripten maps Eigen's SSE
# path onto SIMD128, but three things in Eigen 3.4.0 then break (../shared/notes/toolchain.md):
#   1. emscripten has no <mmintrin.h>, and clang's x86 one is found instead and fails: a stub;
#   2. pmin/pmax emit x86 inline asm for old GCC, and emscripten's clang claims GCC 4.2;
#   3. the GEBP kernel's `asm("" : "+x,m")` register-spilling workaround is x86-only.
# The system headers are never modified: a copy in the build tree is patched at configure time.
function(groovenet_patch_eigen_for_wasm source_dir dest_dir out_var)
  set(stamp ${dest_dir}/.groovenet-patched)
  if(NOT EXISTS ${stamp})
    file(REMOVE_RECURSE ${dest_dir})
    file(COPY ${source_dir}/Eigen DESTINATION ${dest_dir})
    file(COPY ${source_dir}/unsupported DESTINATION ${dest_dir})

    file(WRITE ${dest_dir}/mmintrin.h
      "// Stub: emscripten has no MMX; Eigen includes this header but uses nothing from it.\n#pragma once\n")

    set(packet_math ${dest_dir}/Eigen/src/Core/arch/SSE/PacketMath.h)
    file(READ ${packet_math} text)
    string(REPLACE "#if EIGEN_COMP_GNUC && EIGEN_COMP_GNUC < 63"
                   "#if EIGEN_COMP_GNUC && EIGEN_COMP_GNUC < 63 && !defined(__EMSCRIPTEN__)" patched "${text}")
    if(patched STREQUAL text)
      message(FATAL_ERROR "Eigen patch 2 (pmin/pmax asm) did not apply to ${packet_math}")
    endif()
    file(WRITE ${packet_math} "${patched}")

    set(gebp ${dest_dir}/Eigen/src/Core/products/GeneralBlockPanelKernel.h)
    file(READ ${gebp} text)
    string(REPLACE "#if EIGEN_GNUC_AT_LEAST(6,0) && defined(EIGEN_VECTORIZE_SSE)"
                   "#if EIGEN_GNUC_AT_LEAST(6,0) && defined(EIGEN_VECTORIZE_SSE) && !defined(__EMSCRIPTEN__)" patched "${text}")
    if(patched STREQUAL text)
      message(FATAL_ERROR "Eigen patch 3 (GEBP asm) did not apply to ${gebp}")
    endif()
    file(WRITE ${gebp} "${patched}")
    file(WRITE ${stamp} "${source_dir}\n")
  endif()
  set(${out_var} ${dest_dir} PARENT_SCOPE)
endfunction()
