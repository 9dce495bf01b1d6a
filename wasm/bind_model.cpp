// Embind layer for the FCRBM: a model loaded from the bytes of a .gnm file (a Uint8Array the
// page fetched), and a Dancer that turns context frames into poses. Arrays cross in bulk: the
// model bytes with one TypedArray.set into C++ memory; history, context and pose through
// typed-array views of C++-owned buffers (make a fresh view per call: views go stale when
// memory grows).
#include "js_error.hpp"
#include "model/dancer.hpp"
#include "model/model_file.hpp"

#include <emscripten/bind.h>
#include <emscripten/val.h>

#include <memory>
#include <string>
#include <vector>

namespace {
using groovenet::wasm::rethrow_as_js_error;

class FcrbmModel {
 public:
  FcrbmModel(const emscripten::val& bytes, const std::string& source) {
    rethrow_as_js_error([&] {
      const std::size_t length = bytes["length"].as<std::size_t>();
      std::vector<std::uint8_t> buffer(length);
      emscripten::val(emscripten::typed_memory_view(length, buffer.data())).call<void>("set", bytes);
      file_ = groovenet::decode_model_file(buffer.data(), buffer.size(), source);
      return 0;
    });
  }
  int visible() const { return file_.model.dims.visible; }
  int hidden() const { return file_.model.dims.hidden; }
  int factors() const { return file_.model.dims.factors; }
  int order() const { return file_.model.dims.order; }
  int context() const { return file_.model.dims.context; }
  int labels() const { return file_.model.dims.labels; }
  double fps() const { return file_.metadata.fps; }
  // The header's descriptive part as JSON text: layout, normalisers, skeleton, provenance.
  std::string metadata_json() const {
    const groovenet::ModelMetadata& m = file_.metadata;
    nlohmann::json j = {{"fps", m.fps},
                        {"descriptorLayout", m.descriptor_layout},
                        {"normalizer", {{"motion", {{"mean", m.motion.mean}, {"std", m.motion.std}}},
                                        {"audio", {{"mean", m.audio.mean}, {"std", m.audio.std}}}}},
                        {"skeleton", m.skeleton},
                        {"provenance", m.provenance}};
    return j.dump();
  }
  const groovenet::Fcrbm& model() const { return file_.model; }

 private:
  groovenet::ModelFile file_;
};

struct DancerConfig {
  int gibbsIterations = 30;
  float initNoise = 0.05f;
  std::uint32_t seed = 1;
};

// The Dancer plus the history buffer JS fills before seedHistory().
class JsDancer {
 public:
  JsDancer(const FcrbmModel& model, const DancerConfig& config)
      : dancer_(make(model, config)),
        history_(std::size_t(model.visible()) * model.order(), 0.0f) {}
  emscripten::val history_view() { return emscripten::val(emscripten::typed_memory_view(history_.size(), history_.data())); }
  emscripten::val context_view() {
    return emscripten::val(emscripten::typed_memory_view(std::size_t(dancer_.dims().context), dancer_.context_input()));
  }
  emscripten::val pose_view() const {
    return emscripten::val(emscripten::typed_memory_view(std::size_t(dancer_.dims().visible), dancer_.pose()));
  }
  void seed_history() {
    rethrow_as_js_error([&] { dancer_.seed_history(history_.data(), dancer_.dims().order); return 0; });
  }
  // Steps with the context JS wrote into contextView(); returns a view of the pose.
  emscripten::val step() {
    rethrow_as_js_error([&] { return dancer_.step(dancer_.context_input()); });
    return pose_view();
  }
  emscripten::val step_label(int label) {
    rethrow_as_js_error([&] { return dancer_.step_label(label); });
    return pose_view();
  }
  int visible() const { return dancer_.dims().visible; }
  int order() const { return dancer_.dims().order; }
  int context() const { return dancer_.dims().context; }

 private:
  static groovenet::Dancer make(const FcrbmModel& model, const DancerConfig& config) {
    return rethrow_as_js_error([&] {
      groovenet::DancerOptions options;
      options.gibbs_iterations = config.gibbsIterations;
      options.init_noise = config.initNoise;
      options.seed = config.seed;
      return groovenet::Dancer(model.model(), options);
    });
  }
  groovenet::Dancer dancer_;
  std::vector<float> history_;
};
}  // namespace

EMSCRIPTEN_BINDINGS(groovenet_model) {
  emscripten::value_object<DancerConfig>("DancerConfig")
      .field("gibbsIterations", &DancerConfig::gibbsIterations)
      .field("initNoise", &DancerConfig::initNoise)
      .field("seed", &DancerConfig::seed);
  emscripten::class_<FcrbmModel>("FcrbmModel")
      .constructor<const emscripten::val&, const std::string&>()
      .property("visible", &FcrbmModel::visible)
      .property("hidden", &FcrbmModel::hidden)
      .property("factors", &FcrbmModel::factors)
      .property("order", &FcrbmModel::order)
      .property("context", &FcrbmModel::context)
      .property("labels", &FcrbmModel::labels)
      .property("fps", &FcrbmModel::fps)
      .function("metadataJson", &FcrbmModel::metadata_json);
  emscripten::class_<JsDancer>("Dancer")
      .constructor<const FcrbmModel&, const DancerConfig&>()
      .function("historyView", &JsDancer::history_view)
      .function("contextView", &JsDancer::context_view)
      .function("poseView", &JsDancer::pose_view)
      .function("seedHistory", &JsDancer::seed_history)
      .function("step", &JsDancer::step)
      .function("stepLabel", &JsDancer::step_label)
      .property("visible", &JsDancer::visible)
      .property("order", &JsDancer::order)
      .property("context", &JsDancer::context);
}
