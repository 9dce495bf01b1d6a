// Embind layer for the audio half of the core; linked into both WASM modules (page and worklet).
// Samples cross the boundary without per-element calls: JS writes into a typed-array view of the
// C++-owned input buffer, then calls push(n). Views go stale when memory grows, so JS asks for a
// fresh one per block (wasm/groovenet.js does).
#include "audio/rms_meter.hpp"
#include "js_error.hpp"

#include <emscripten/bind.h>
#include <emscripten/val.h>

namespace {
using groovenet::RmsMeter;
using groovenet::wasm::rethrow_as_js_error;

RmsMeter* make_rms_meter(std::size_t window, std::size_t hop, std::size_t capacity) {
  return rethrow_as_js_error([&] { return new RmsMeter(window, hop, capacity); });
}

std::size_t rms_meter_push(RmsMeter& meter, std::size_t n) {
  return rethrow_as_js_error([&] { return meter.push(n); });
}

emscripten::val rms_meter_input_view(RmsMeter& meter) {
  return emscripten::val(emscripten::typed_memory_view(meter.capacity(), meter.input()));
}

emscripten::val rms_meter_output_view(const RmsMeter& meter) {
  return emscripten::val(emscripten::typed_memory_view(meter.output_capacity(), meter.output()));
}

std::size_t rms_meter_window(const RmsMeter& meter) { return meter.framer().window(); }
std::size_t rms_meter_hop(const RmsMeter& meter) { return meter.framer().hop(); }
}  // namespace

EMSCRIPTEN_BINDINGS(groovenet_audio) {
  emscripten::class_<RmsMeter>("RmsMeter")
      .constructor(&make_rms_meter, emscripten::allow_raw_pointers())
      .function("push", &rms_meter_push)
      .function("inputView", &rms_meter_input_view)
      .function("outputView", &rms_meter_output_view)
      .property("capacity", &RmsMeter::capacity)
      .property("window", &rms_meter_window)
      .property("hop", &rms_meter_hop);
}
