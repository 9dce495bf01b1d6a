// Embind layer for the descriptor extractor: the class the AudioWorklet (and node, and the page)
// drives. JS writes each block into inputView() (a view of the C++-owned input buffer; ask for a
// fresh view per block, since views go stale when memory grows), calls push(n), and reads the
// completed frames from outputView() (frames × dimension floats). finish() ends a stream.
#include "audio/descriptor_extractor.hpp"
#include "js_error.hpp"

#include <emscripten/bind.h>
#include <emscripten/val.h>

#include <string>

namespace {
using groovenet::DescriptorConfig;
using groovenet::DescriptorExtractor;
using groovenet::wasm::rethrow_as_js_error;

// The JS shape of a config: {sampleRate, fps, windowSeconds, lowpassHz, lowpassDelayFrames}.
struct JsDescriptorConfig {
  double sampleRate = 48000.0;
  double fps = 60.0;
  double windowSeconds = 0.0667;
  double lowpassHz = 5.0;
  unsigned lowpassDelayFrames = 0;
};

DescriptorConfig to_core(const JsDescriptorConfig& js) {
  DescriptorConfig c;
  c.sample_rate = js.sampleRate;
  c.fps = js.fps;
  c.window_seconds = js.windowSeconds;
  c.lowpass_hz = js.lowpassHz;
  c.lowpass_delay_frames = js.lowpassDelayFrames;
  return c;
}

JsDescriptorConfig default_config() { return JsDescriptorConfig{}; }

DescriptorExtractor* make_extractor(const JsDescriptorConfig& config, std::size_t capacity) {
  return rethrow_as_js_error([&] { return new DescriptorExtractor(to_core(config), capacity); });
}

std::size_t extractor_push(DescriptorExtractor& e, std::size_t n) {
  return rethrow_as_js_error([&] { return e.push(n); });
}

std::size_t extractor_finish(DescriptorExtractor& e) {
  return rethrow_as_js_error([&] { return e.finish(); });
}

emscripten::val extractor_input_view(DescriptorExtractor& e) {
  return emscripten::val(emscripten::typed_memory_view(e.capacity(), e.input()));
}

emscripten::val extractor_output_view(const DescriptorExtractor& e) {
  return emscripten::val(
      emscripten::typed_memory_view(e.output_capacity_frames() * e.dimension(), e.output()));
}

emscripten::val descriptor_names() {
  emscripten::val names = emscripten::val::array();
  for (const std::string& name : DescriptorConfig::names()) names.call<void>("push", name);
  return names;
}

std::size_t extractor_dimension(const DescriptorExtractor& e) { return e.dimension(); }
std::size_t extractor_delay(const DescriptorExtractor& e) { return e.delay_frames(); }
double extractor_latency(const DescriptorExtractor& e) { return e.latency_seconds(); }
std::size_t extractor_capacity(const DescriptorExtractor& e) { return e.capacity(); }
std::size_t extractor_frames(const DescriptorExtractor& e) { return e.frames_emitted(); }
std::size_t extractor_hop(const DescriptorExtractor& e) { return e.config().hop_samples(); }
std::size_t extractor_window(const DescriptorExtractor& e) { return e.config().window_samples(); }
}  // namespace

EMSCRIPTEN_BINDINGS(groovenet_audio_descriptors) {
  emscripten::value_object<JsDescriptorConfig>("DescriptorConfig")
      .field("sampleRate", &JsDescriptorConfig::sampleRate)
      .field("fps", &JsDescriptorConfig::fps)
      .field("windowSeconds", &JsDescriptorConfig::windowSeconds)
      .field("lowpassHz", &JsDescriptorConfig::lowpassHz)
      .field("lowpassDelayFrames", &JsDescriptorConfig::lowpassDelayFrames);
  emscripten::function("defaultDescriptorConfig", &default_config);
  emscripten::function("descriptorNames", &descriptor_names);

  emscripten::class_<DescriptorExtractor>("DescriptorExtractor")
      .constructor(&make_extractor, emscripten::allow_raw_pointers())
      .function("push", &extractor_push)
      .function("finish", &extractor_finish)
      .function("reset", &DescriptorExtractor::reset)
      .function("inputView", &extractor_input_view)
      .function("outputView", &extractor_output_view)
      .property("dimension", &extractor_dimension)
      .property("delayFrames", &extractor_delay)
      .property("latencySeconds", &extractor_latency)
      .property("capacity", &extractor_capacity)
      .property("framesEmitted", &extractor_frames)
      .property("hop", &extractor_hop)
      .property("window", &extractor_window);
}
