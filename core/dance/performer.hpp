#pragma once
// A trained model dancing, one model frame per call: raw descriptor frames (exactly what the
// extractor emits) or a chosen pattern in, global joint positions out. A chain of stages:
//   context       MusicContext (normaliser and beat clock) for a music model, or for a pattern
//                 model the pattern's label at the pattern clock's phase (pattern_clock.hpp)
//   FCRBM step    the Dancer
//   output shaping  OutputShaping (denormalising, output smoothing, motion gain)
//   pose          PoseOutput (decoding with floor keeping, kinematics, foot-contact clean-up)
// set up from the model file's playback section (playback_config.hpp). The CLI's `generate` and
// the page run this same object. Everything is allocated in the constructor; a step allocates
// nothing.
#include "dance/motion_block.hpp"
#include "dance/music_context.hpp"
#include "dance/output_shaping.hpp"
#include "dance/pattern_clock.hpp"
#include "dance/playback_config.hpp"
#include "dance/pose_output.hpp"
#include "model/dancer.hpp"
#include "model/model_file.hpp"

#include <Eigen/Core>

#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace groovenet::dance {

// Generated poses are clipped to this many training standard deviations before they join the
// history (DancerOptions::pose_limit), as the context is: music unlike the training songs, or a
// weak model, then bends the dance instead of blowing it up.
constexpr float kPerformerLimit = kContextLimit;

class Performer {
 public:
  // `source` names the model in error messages. The first form reads the file's playback
  // section; the second takes one (the file's with some fields overridden), checked against the
  // model the same way.
  Performer(const ModelFile& file, const std::string& source, DancerOptions options = {});
  Performer(const ModelFile& file, const PlaybackConfig& playback, const std::string& source, DancerOptions options = {});
  Performer(const Performer&) = delete;
  Performer& operator=(const Performer&) = delete;

  double fps() const { return fps_; }
  std::size_t joint_count() const { return pose_.joint_count(); }
  // Raw values per extractor frame that step() takes (0 for a pattern model).
  std::size_t descriptor_dimension() const { return music_ ? music_->descriptor_dimension() : 0; }
  // The beat clock the context is computed with; null for a model without one.
  const BeatClock* beat_clock() const { return music_ ? music_->beat_clock() : nullptr; }
  // The styles of a model with style units (style_units.hpp), in their order; empty otherwise.
  const std::vector<std::string>& styles() const;
  // The style to dance from the next frame on: one probability per style, each in [0, 1],
  // summing to 1 (a fixed style is one-hot). Throws groovenet::Error for other values, or for a
  // model without style units. Until it is called every style is equally likely; reset() keeps it.
  void set_style(const float* probabilities, std::size_t count);
  // The classifier of the style heard in the music (style_classifier.hpp), for a model that
  // stores one; null otherwise. Its probabilities drive the style units until set_style.
  const StyleClassifier* style_classifier() const { return music_ ? music_->style_classifier() : nullptr; }
  // Patterns a pattern model dances (its labels over the pattern clock's bins); 0 for a music model.
  int label_count() const { return patterns_; }
  const motion::Skeleton& skeleton() const { return block_.representation.skeleton(); }
  const MotionBlock& motion_block() const { return block_; }
  const DancerOptions& options() const { return dancer_.options(); }
  // The settings it dances with, as given and as changed by the setters below.
  const PlaybackConfig& playback() const { return playback_; }

  // For fit-motion-gain, which searches them: the output shaping's settings, validated, from the
  // next frame on.
  void set_output_smoothing(const OutputSmoothing& smoothing);
  void set_motion_gain(const MotionGain& gain);
  // The last shown frame in the model's representation, smoothed, before the motion gain (what
  // motion_gain_fit.hpp compares with the real dancers'); zeros before the first step.
  const Eigen::VectorXd& shown_features() const { return shaping_.smoothed(); }

  // Starts again from the model's seed history, at the origin, facing +z.
  void reset();

  // One frame from descriptor_dimension() raw descriptor values. Returns joint positions in
  // metres, x y z per joint, valid until the next call.
  const float* step(const float* descriptors);
  // One frame with every context value at its training mean (z = 0, the beat clock's included):
  // the evaluation's motion-only baseline.
  const float* step_without_music();
  // A pattern model's frame for pattern `pattern` (0 .. label_count() - 1).
  const float* step_label(int pattern);

  // The last frame as BVH channel values (skeleton().channel_count() of them), in skeleton units.
  const double* channels() const { return pose_.channels(); }
  // The last frame in the model's z-scored visible units.
  const float* visible() const { return dancer_.pose(); }

 private:
  MusicContext& music(const char* step) const;
  const float* show(const float* pose) { return pose_.show(shaping_.shape(pose)); }

  double fps_;
  PlaybackConfig playback_;
  MotionBlock block_;
  Dancer dancer_;
  std::unique_ptr<MusicContext> music_;  // null for a pattern model
  int patterns_ = 0;                     // 0 for a music model
  PatternPhase phase_;                   // a pattern model's beat: its label per pattern and frame
  OutputShaping shaping_;
  PoseOutput pose_;
};

}  // namespace groovenet::dance
