#include "dance/performer.hpp"

#include "util/error.hpp"

namespace groovenet::dance {
namespace {
DancerOptions with_pose_limit(DancerOptions options) {
  if (options.pose_limit == 0) options.pose_limit = kPerformerLimit;
  return options;
}

const PlaybackConfig& checked(const PlaybackConfig& playback, const ModelFile& file, const std::string& source) {
  validate_playback_config(playback, file, source);
  return playback;
}

OutputShaping make_shaping(const ModelFile& file, const MotionBlock& block, const std::string& source) {
  const FcrbmDims& dims = file.model.dims;
  if (std::size_t(dims.visible) != block.representation.dimension()) {
    throw Error(source + ": the FCRBM has " + std::to_string(dims.visible) + " visible units, the motion representation " +
                std::to_string(block.representation.dimension()) + " dimensions");
  }
  if (block.seed_history.cols() < dims.order) {
    throw Error(source + ": the seed history has " + std::to_string(block.seed_history.cols()) + " frames, the model's order is " +
                std::to_string(dims.order));
  }
  const std::size_t visible = std::size_t(dims.visible);
  Eigen::VectorXf mean = normaliser_values(file.metadata.motion.mean, visible, "motion normaliser mean", source, 0.0f);
  Eigen::VectorXf deviation = normaliser_values(file.metadata.motion.std, visible, "motion normaliser std", source, 1.0f);
  if ((deviation.array() <= 0).any()) throw Error(source + ": a motion normaliser std is not positive");
  return OutputShaping(std::move(mean), std::move(deviation), file.metadata.fps);
}
}  // namespace

Performer::Performer(const ModelFile& file, const std::string& source, DancerOptions options)
    : Performer(file, playback_config_for(file, source), source, options) {}

Performer::Performer(const ModelFile& file, const PlaybackConfig& playback, const std::string& source, DancerOptions options)
    : fps_(file.metadata.fps),
      playback_(checked(playback, file, source)),
      block_(motion_block_from_json(file.metadata.skeleton, source)),
      dancer_(file.model, with_pose_limit(options)),
      shaping_(make_shaping(file, block_, source)),
      pose_(block_, file.metadata.fps, playback.foot_contact_height_m) {
  if (file.model.dims.label_mode()) {
    // The page and eval-patterns choose the pattern; the pattern clock's phase picks its label.
    patterns_ = pattern_count(file.model.dims, playback);
    if (playback.pattern_clock) phase_ = PatternPhase(*playback.pattern_clock, fps_);
  } else {
    music_ = std::make_unique<MusicContext>(file, source);
  }
  if (!file.metadata.label_names.empty() && int(file.metadata.label_names.size()) != patterns_) {
    throw Error(source + ": label_names names " + std::to_string(file.metadata.label_names.size()) + " patterns, the model has " +
                std::to_string(patterns_));
  }
  shaping_.set_smoothing(playback.output_smoothing);
  shaping_.set_motion_gain(playback.motion_gain);
  if (music_ && !music_->styles().empty()) shaping_.blend_styles(music_->style());
  reset();
}

void Performer::set_output_smoothing(const OutputSmoothing& smoothing) {
  shaping_.set_smoothing(smoothing);
  playback_.output_smoothing = smoothing;
}

void Performer::set_motion_gain(const MotionGain& gain) {
  const std::size_t patterns = gain.per_pattern.size();
  const int expected = patterns_ > 0 ? patterns_ : int(styles().size());
  if (patterns > 0 && expected == 0)
    throw Error("performer: motion gains per pattern need a pattern model or style units; this one dances to music without them");
  if (patterns > 0 && int(patterns) != expected)
    throw Error("performer: motion gains for " + std::to_string(patterns) + (patterns_ > 0 ? " patterns" : " styles") + ", the model has " +
                std::to_string(expected));
  shaping_.set_motion_gain(gain);
  if (music_ && !styles().empty()) shaping_.blend_styles(music_->style());
  playback_.motion_gain = gain;
}

const std::vector<std::string>& Performer::styles() const {
  static const std::vector<std::string> none;
  return music_ ? music_->styles() : none;
}

void Performer::set_style(const float* probabilities, std::size_t count) {
  if (styles().empty()) throw Error("performer: this model has no style units (set_style)");
  music_->set_style(probabilities, count);
  shaping_.blend_styles(music_->style());
}

void Performer::reset() {
  const Eigen::Index order = dancer_.dims().order;
  const Eigen::MatrixXf history = block_.seed_history.rightCols(order);
  dancer_.seed_history(history.data(), int(order));
  if (music_) music_->reset();
  phase_.reset();
  shaping_.reset();
  pose_.reset();
}

MusicContext& Performer::music(const char* step) const {
  if (!music_) throw Error(std::string("performer: this model is driven by labels, not descriptors (") + step + ")");
  return *music_;
}

const float* Performer::step(const float* descriptors) {
  const float* context = music("step").hear(descriptors);
  if (music_->style_follows_music()) shaping_.blend_styles(music_->style());
  return show(dancer_.step(context));
}

const float* Performer::step_without_music() { return show(dancer_.step(music("step_without_music").silence())); }

const float* Performer::step_label(int pattern) {
  if (pattern < 0 || pattern >= patterns_) {
    throw Error("performer: label " + std::to_string(pattern) + " is not one of the model's " + std::to_string(patterns_));
  }
  shaping_.select_pattern(pattern);
  return show(dancer_.step_label(phase_.step(pattern)));
}

}  // namespace groovenet::dance
