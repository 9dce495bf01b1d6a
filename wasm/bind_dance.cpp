// Embind layer for dancing in the page: a Performer built from the bytes of a model file.
// JS writes a descriptor frame into inputView() (a view of C++-owned memory), calls step(), and
// reads joint positions from positionsView(). Views go stale when memory grows: ask for fresh
// ones after any call that may allocate (construction, bvh()); step() never allocates.
// A label-mode model (labelCount > 0) is stepped with stepLabel(label) instead: the label picks
// the dance pattern (labelNamesJson() names them), the music then only sets the frame clock.
#include "dance/model_descriptors.hpp"
#include "dance/performer.hpp"
#include "js_error.hpp"
#include "model/model_file.hpp"
#include "motion/bvh.hpp"
#include "util/error.hpp"

#include <emscripten/bind.h>
#include <emscripten/val.h>

#include <memory>
#include <string>
#include <vector>

namespace {
using groovenet::wasm::rethrow_as_js_error;
namespace dance = groovenet::dance;

// The recording kept for "download this dance as BVH": the most recent frames, up to this many.
constexpr std::size_t kRecordedFramesMax = 25 * 60 * 10;

class PagePerformer {
 public:
  PagePerformer(const std::vector<std::uint8_t>& bytes, int gibbs, unsigned seed) {
    const groovenet::ModelFile file = groovenet::decode_model_file(bytes.data(), bytes.size(), "model");
    groovenet::DancerOptions options;
    options.gibbs_iterations = gibbs;
    options.seed = seed;
    performer_ = std::make_unique<dance::Performer>(file, "model", options);
    // A label-mode model takes no descriptors: the page still analyses the music (for the HUD and
    // for the frame clock), with the settings in its playback section.
    config_ = file.model.dims.label_mode() ? dance::recorded_descriptor_config(file, "model") : dance::descriptor_config_for(file, "model");
    // One name per pattern label: the model's own, else "pattern 1" ... "pattern n".
    for (int i = 0; i < performer_->label_count(); ++i)
      label_names_.push_back(file.metadata.label_names.empty() ? "pattern " + std::to_string(i + 1) : file.metadata.label_names[std::size_t(i)]);
    input_.assign(performer_->descriptor_dimension(), 0.0f);
    channels_ = performer_->skeleton().channel_count();
    recording_.assign(kRecordedFramesMax * channels_, 0.0);
    skeleton_json_ = nlohmann::json(performer_->skeleton()).dump();
  }

  emscripten::val input_view() { return emscripten::val(emscripten::typed_memory_view(input_.size(), input_.data())); }
  emscripten::val positions_view() const {
    return emscripten::val(emscripten::typed_memory_view(3 * performer_->joint_count(), last_positions_ ? last_positions_ : zero_positions()));
  }

  void step() {
    rethrow_as_js_error([&] { last_positions_ = performer_->step(input_.data()); });
    record();
  }
  void step_label(int label) {
    rethrow_as_js_error([&] { last_positions_ = performer_->step_label(label); });
    record();
  }
  void reset() {
    performer_->reset();
    recorded_ = 0;
    last_positions_ = nullptr;
  }

  std::string bvh() const {
    return rethrow_as_js_error([&] {
      groovenet::motion::Motion motion;
      motion.skeleton = performer_->skeleton();
      motion.frame_time = 1.0 / performer_->fps();
      const std::size_t frames = std::min(recorded_, kRecordedFramesMax);
      motion.frames.resize(Eigen::Index(frames), Eigen::Index(channels_));
      const std::size_t oldest = recorded_ > kRecordedFramesMax ? recorded_ % kRecordedFramesMax : 0;
      for (std::size_t t = 0; t < frames; ++t) {
        const double* frame = recording_.data() + ((oldest + t) % kRecordedFramesMax) * channels_;
        std::copy_n(frame, channels_, motion.frames.row(Eigen::Index(t)).data());
      }
      if (frames == 0) throw groovenet::Error("no dance recorded yet: play a song first");
      return groovenet::motion::write_bvh(motion);
    });
  }

  double fps() const { return performer_->fps(); }
  std::size_t joint_count() const { return performer_->joint_count(); }
  std::size_t descriptor_dimension() const { return performer_->descriptor_dimension(); }
  int label_count() const { return performer_->label_count(); }
  int gibbs() const { return performer_->options().gibbs_iterations; }
  double units_per_metre() const { return performer_->motion_block().units_per_metre; }
  std::string skeleton_json() const { return skeleton_json_; }
  std::string label_names_json() const { return nlohmann::json(label_names_).dump(); }
  double window_seconds() const { return config_.window_seconds; }
  double lowpass_hz() const { return config_.lowpass_hz; }
  std::size_t recorded_frames() const { return std::min(recorded_, kRecordedFramesMax); }
  // The style heard in the music, for a model that stores a style classifier: four
  // probabilities (cha-cha, rumba, tango, waltz), and how much they count yet (0 before a song
  // or in silence, 1 once settled on music). An empty view for a model without one.
  emscripten::val style_probabilities() const {
    const dance::StyleClassifier* classifier = performer_->style_classifier();
    return emscripten::val(emscripten::typed_memory_view(classifier ? dance::kStyleCount : 0, classifier ? classifier->probabilities() : nullptr));
  }
  double style_evidence() const {
    const dance::StyleClassifier* classifier = performer_->style_classifier();
    return classifier ? classifier->evidence() : 0.0;
  }
  std::string style_names_json() const {
    return performer_->style_classifier() ? nlohmann::json(dance::style_names()).dump() : std::string("[]");
  }

 private:
  void record() {
    std::copy_n(performer_->channels(), channels_, recording_.data() + (recorded_ % kRecordedFramesMax) * channels_);
    ++recorded_;
  }
  const float* zero_positions() const {
    zeros_.assign(3 * performer_->joint_count(), 0.0f);
    return zeros_.data();
  }

  std::unique_ptr<dance::Performer> performer_;
  groovenet::DescriptorConfig config_;
  std::vector<float> input_;
  const float* last_positions_ = nullptr;
  mutable std::vector<float> zeros_;
  std::size_t channels_ = 0;
  std::vector<double> recording_;  // a ring of kRecordedFramesMax frames
  std::size_t recorded_ = 0;
  std::string skeleton_json_;
  std::vector<std::string> label_names_;
};

PagePerformer* make_performer(const emscripten::val& bytes, int gibbs, unsigned seed) {
  return rethrow_as_js_error([&] {
    const std::vector<std::uint8_t> copy = emscripten::convertJSArrayToNumberVector<std::uint8_t>(bytes);
    return new PagePerformer(copy, gibbs, seed);
  });
}
}  // namespace

EMSCRIPTEN_BINDINGS(groovenet_dance) {
  emscripten::class_<PagePerformer>("Performer")
      .constructor(&make_performer, emscripten::allow_raw_pointers())
      .function("inputView", &PagePerformer::input_view)
      .function("positionsView", &PagePerformer::positions_view)
      .function("step", &PagePerformer::step)
      .function("stepLabel", &PagePerformer::step_label)
      .function("reset", &PagePerformer::reset)
      .function("bvh", &PagePerformer::bvh)
      .function("skeletonJson", &PagePerformer::skeleton_json)
      .function("labelNamesJson", &PagePerformer::label_names_json)
      .function("styleProbabilitiesView", &PagePerformer::style_probabilities)
      .function("styleNamesJson", &PagePerformer::style_names_json)
      .property("styleEvidence", &PagePerformer::style_evidence)
      .property("fps", &PagePerformer::fps)
      .property("jointCount", &PagePerformer::joint_count)
      .property("descriptorDimension", &PagePerformer::descriptor_dimension)
      .property("labelCount", &PagePerformer::label_count)
      .property("gibbs", &PagePerformer::gibbs)
      .property("unitsPerMetre", &PagePerformer::units_per_metre)
      .property("windowSeconds", &PagePerformer::window_seconds)
      .property("lowpassHz", &PagePerformer::lowpass_hz)
      .property("recordedFrames", &PagePerformer::recorded_frames);
}
