#pragma once
// Turns a C++ exception into a real JavaScript Error carrying its message, so that a failure in
// the core never reaches JS as a bare pointer-sized number.
#include <emscripten/val.h>

#include <exception>
#include <utility>

namespace groovenet::wasm {

template <class Function>
decltype(auto) rethrow_as_js_error(Function&& function) {
  try {
    return std::forward<Function>(function)();
  } catch (const std::exception& error) {
    emscripten::val::global("Error").new_(emscripten::val(error.what())).throw_();
  }
}

}  // namespace groovenet::wasm
