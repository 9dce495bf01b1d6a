#pragma once
// A trained model dancing: raw descriptor frames in (exactly what the extractor emits), global
// joint positions out, one model frame per call. It chains the context normaliser (context_normaliser.hpp), the FCRBM
// Dancer (context: the z-scored descriptors and a constant 1), the motion normaliser's inverse, the representation's streaming decoder (which
// integrates the root's velocities) and forward kinematics. The CLI's `generate` and the page
// run this same object. Everything is allocated in the constructor; step() allocates nothing.
#include "dance/beat_clock.hpp"
#include "dance/context_normaliser.hpp"
#include "dance/foot_contact.hpp"
#include "dance/motion_block.hpp"
#include "dance/motion_gain.hpp"
#include "dance/output_smoother.hpp"
#include "dance/pattern_clock.hpp"
#include "dance/tempo_lock.hpp"
#include "dance/tempo_warp.hpp"
#include "model/dancer.hpp"
#include "model/model_file.hpp"

#include <Eigen/Core>

#include <cstdint>
#include <memory>
#include <optional>
#include <vector>

namespace groovenet::dance {

// Descriptors are clipped to this many training standard deviations, and so are generated poses
// before they join the history (DancerOptions::pose_limit): music unlike the training songs, or
// a weak model, then bends the dance instead of blowing it up.
constexpr float kPerformerLimit = kContextLimit;

// Floor keeping (PoseDecoder::set_floor_keeping): the captured dancers stayed within about 3 m of
// their floor's centre (DANCE_C_7: x -2.3..2.7 m, z -2.6..1.5 m); past that radius the dancer
// turns back in, fully at 1 m beyond it.
constexpr double kFloorRadiusMetres = 3.0;
constexpr double kFloorRampMetres = 1.0;

class Performer {
 public:
  // `source` names the model in error messages.
  Performer(const ModelFile& file, const std::string& source, DancerOptions options = {});
  Performer(const Performer&) = delete;
  Performer& operator=(const Performer&) = delete;

  double fps() const { return fps_; }
  std::size_t joint_count() const { return block_.representation.skeleton().joint_count(); }
  // Raw values per extractor frame that step() takes (the beat clock's, if the model has it,
  // are computed here from them).
  std::size_t descriptor_dimension() const { return descriptor_dimension_; }
  // The beat clock the context is computed with; null for a model without one.
  const BeatClock* beat_clock() const { return beat_clock_.get(); }
  const ContextNormaliser& context_normaliser() const { return context_normaliser_; }
  int label_count() const { return labels_; }
  const motion::Skeleton& skeleton() const { return block_.representation.skeleton(); }
  const MotionBlock& motion_block() const { return block_; }
  const DancerOptions& options() const { return dancer_.options(); }
  // For a tempo-warped model (tempo_warp.hpp), the warp, and the model frames the last step
  // advanced; null and 1 otherwise. A warped model's output is its motion interpolated between
  // its last two frames, so it runs one model frame behind the newest.
  const TempoWarp* tempo_warp() const { return warp_ ? &*warp_ : nullptr; }
  double tempo_rate() const { return rate_; }
  // The normalised context the model heard at its latest step (the FCRBM's K values): the
  // output frame's own, or for a warped model with context_between_frames the one interpolated
  // at that model frame's time. Null before the first step with music.
  const float* model_context() const { return heard_; }
  // Tempo lock (tempo_lock.hpp): the dance retimed onto the beat clock's period; nullopt is off.
  // Needs a model with the beat clock and not tempo-warped. The model file may carry settings
  // (tempo_lock_for); the constructor applies them. Once the lock has measured the dance (after
  // 6 s), a locked model, like a warped one, runs one model frame behind the newest, and
  // tempo_rate() is the lock's.
  void set_tempo_lock(const std::optional<TempoLockSettings>& settings);
  const TempoLock* tempo_lock() const { return lock_ ? &*lock_ : nullptr; }

  // Starts again from the model's seed history, at the origin, facing +z.
  void reset();

  // Output smoothing (output_smoother.hpp): a low-pass of `order` one-pole sections,
  // y += (1 - s) (x - y), on the generated frames in the model's representation, after the model
  // and before the pose is decoded. The model's own history is not smoothed, so its dynamics are
  // unchanged; only what is shown is. s = 0 is off; the motion is delayed by order * s / (1 - s)
  // frames (one section of 0.5: one frame, 40 ms at 25 fps). The model file may carry settings
  // (output_smoothing_for); the constructor applies them.
  void set_output_smoothing(const OutputSmoothing& smoothing);
  // Motion gain (motion_gain.hpp): after the smoothing, each shown frame's deviation from its
  // slow running mean is scaled by the gain. The model file may carry settings (motion_gain_for);
  // the constructor applies them. Off (gain 1) otherwise. A pattern model's gains may be per
  // pattern (MotionGain::per_pattern, one set for each of label_count()); step_label() selects them.
  void set_motion_gain(const MotionGain& settings);
  const MotionGain& motion_gain() const { return gain_.settings(); }
  // The last shown frame in the model's representation, smoothed, before the motion gain (what
  // motion_gain_fit.hpp compares with the real dancers'); zeros before the first step.
  const Eigen::VectorXd& shown_features() const { return smoother_.output(); }
  // Floor keeping radius in metres (0: off; kFloorRadiusMetres by default).
  void set_floor_radius(double metres);
  // Foot-contact clean-up (foot_contact.hpp), its contact height in metres; height 0 is off. The
  // model file may carry settings (foot_cleanup_for); the constructor applies them. The move
  // changes what is shown and where the root integrates on from; the model's own frames are
  // unchanged.
  void set_foot_cleanup(const FootCleanupSettings& settings_m);
  FootCleanupSettings foot_cleanup() const {
    return {foot_cleanup_.contact_height() / block_.units_per_metre, foot_cleanup_.turns()};
  }
  const OutputSmoothing& output_smoothing() const { return smoother_.settings(); }

  // One frame from descriptor_dimension() raw descriptor values. Returns joint positions in
  // metres, x y z per joint, valid until the next call.
  const float* step(const float* descriptors);
  // One frame with every context value at its training mean (z = 0, the beat clock's included):
  // the evaluation's motion-only baseline. A tempo-warped model runs at its reference tempo.
  const float* step_without_music();
  // Label mode: one frame for pattern `label`.
  const float* step_label(int label);

  // The last frame as BVH channel values (skeleton().channel_count() of them), in skeleton units.
  const double* channels() const { return channels_.data(); }
  // The last frame in the model's z-scored visible units.
  const float* visible() const { return dancer_.pose(); }

 private:
  // The model's step for one output frame: one Dancer step, or for a warped model as many as
  // the rate asks (0 to 2) and the interpolation between the last two (`retimed`: a warped model,
  // or a locked one once the lock has measured the dance).
  void advance(double rate, bool retimed, bool step_label_mode, int label);
  void denormalise(const float* pose, Eigen::VectorXd& features) const;
  const float* show();  // features_ -> smoothing, gain, decoding, kinematics, foot-contact clean-up
  void apply_floor_move(const FloorMove& move);  // to the positions, the root's channels and the decoder

  double fps_;
  int labels_;
  MotionBlock block_;
  Eigen::VectorXf motion_mean_, motion_std_;
  Dancer dancer_;
  motion::PoseDecoder decoder_;
  ContextNormaliser context_normaliser_;
  std::unique_ptr<BeatClock> beat_clock_;  // null for a model without it
  std::size_t descriptor_dimension_ = 0;
  Eigen::VectorXf raw_context_, context_;
  // A warped model that hears each model frame's context at its own time (tempo_warp.hpp): the
  // last output frame's normalised context, and the one interpolated for a model step. Only such
  // a model keeps the previous frame; has_previous_context_ says one was heard since the reset.
  bool interpolates_context_ = false, has_previous_context_ = false;
  Eigen::VectorXf previous_context_, step_context_;
  const float* heard_ = nullptr;  // model_context()
  Eigen::VectorXd features_, channels_;
  OutputSmoother smoother_;
  MotionGainStage gain_;
  std::optional<TempoWarp> warp_;
  std::optional<TempoLock> lock_;
  std::optional<PatternPhase> pattern_phase_;  // a pattern model's beat (pattern_clock.hpp)
  double warp_phase_ = 0, rate_ = 1;
  bool warp_started_ = false;
  Eigen::VectorXd model_previous_, model_current_;  // a warped or locked model's last two frames, denormalised
  Eigen::VectorXd model_older_, model_old_;          // and the two before them, for the cubic display (tempo_warp.hpp)
  std::vector<Eigen::Index> velocity_dims_;          // per-second root velocities: scaled by the rate
  FootContactCleanup foot_cleanup_;
  Eigen::Matrix3Xd positions_;
  Eigen::VectorXf positions_out_;
};

}  // namespace groovenet::dance
