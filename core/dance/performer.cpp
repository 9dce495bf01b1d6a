#include "dance/performer.hpp"

#include "dance/model_descriptors.hpp"
#include "dance/model_timing.hpp"
#include "motion/kinematics.hpp"
#include "util/catmull_rom.hpp"
#include "util/error.hpp"

#include <algorithm>
#include <cmath>

namespace groovenet::dance {
namespace {
Eigen::VectorXf statistics(const std::vector<float>& values, std::size_t expected, const std::string& what,
                           const std::string& source, float fallback) {
  if (values.empty()) return Eigen::VectorXf::Constant(Eigen::Index(expected), fallback);
  if (values.size() != expected) {
    throw Error(source + ": " + what + " has " + std::to_string(values.size()) + " values, the model has " + std::to_string(expected));
  }
  return Eigen::Map<const Eigen::VectorXf>(values.data(), Eigen::Index(values.size()));
}
// The context is the descriptors and the constant unit (model_descriptors.hpp).
ContextNormaliser make_context_normaliser(const ModelFile& file, const std::string& source) {
  const FcrbmDims& dims = file.model.dims;
  const std::size_t context = dims.label_mode() ? 0 : std::size_t(dims.context);
  if (context == 1) throw Error(source + ": a context of one unit leaves no room for descriptors");
  const auto descriptors = Eigen::Index(context ? context - 1 : 0);
  Eigen::VectorXf mean = statistics(file.metadata.audio.mean, context, "audio normaliser mean", source, 0.0f).head(descriptors);
  Eigen::VectorXf deviation = statistics(file.metadata.audio.std, context, "audio normaliser std", source, 1.0f).head(descriptors);
  if ((deviation.array() <= 0).any()) throw Error(source + ": an audio normaliser std is not positive");
  return ContextNormaliser(std::move(mean), std::move(deviation), context_running_seconds(file) * file.metadata.fps);
}

DancerOptions with_pose_limit(DancerOptions options) {
  if (options.pose_limit == 0) options.pose_limit = kPerformerLimit;
  return options;
}
}  // namespace

Performer::Performer(const ModelFile& file, const std::string& source, DancerOptions options)
    : fps_(file.metadata.fps),
      labels_(file.model.dims.labels),
      block_(motion_block_from_json(file.metadata.skeleton, source)),
      dancer_(file.model, with_pose_limit(options)),
      decoder_(block_.representation, 1.0 / file.metadata.fps),
      context_normaliser_(make_context_normaliser(file, source)) {
  const FcrbmDims& dims = file.model.dims;
  if (std::size_t(dims.visible) != block_.representation.dimension()) {
    throw Error(source + ": the FCRBM has " + std::to_string(dims.visible) + " visible units, the motion representation " +
                std::to_string(block_.representation.dimension()) + " dimensions");
  }
  if (block_.seed_history.cols() < dims.order) {
    throw Error(source + ": the seed history has " + std::to_string(block_.seed_history.cols()) + " frames, the model's order is " +
                std::to_string(dims.order));
  }
  const std::size_t visible = std::size_t(dims.visible);
  motion_mean_ = statistics(file.metadata.motion.mean, visible, "motion normaliser mean", source, 0.0f);
  motion_std_ = statistics(file.metadata.motion.std, visible, "motion normaliser std", source, 1.0f);
  if ((motion_std_.array() <= 0).any()) throw Error(source + ": a motion normaliser std is not positive");
  context_.resize(dims.label_mode() ? 0 : Eigen::Index(dims.context));
  previous_context_.resize(context_.size());
  step_context_.resize(context_.size());
  raw_context_.resize(context_normaliser_.dimension());
  descriptor_dimension_ = std::size_t(context_normaliser_.dimension());
  if (const std::optional<PatternClock> clock = pattern_clock_for(file, source)) {
    pattern_phase_.emplace(*clock, fps_);
    labels_ /= clock->bins;  // the page and eval-patterns choose the pattern; the phase picks its label
  }
  if (!file.metadata.label_names.empty() && int(file.metadata.label_names.size()) != labels_) {
    throw Error(source + ": label_names names " + std::to_string(file.metadata.label_names.size()) + " patterns, the model has " +
                std::to_string(labels_));
  }
  if (!dims.label_mode() && uses_beat_clock(file)) {
    descriptor_dimension_ -= BeatClock::kOutputs;
    beat_clock_ = std::make_unique<BeatClock>(fps_, descriptor_dimension_, beat_clock_settings_for(file));
  }
  if (const std::optional<TempoWarpSettings> warp = tempo_warp_for(file)) {
    if (!beat_clock_) throw Error(source + ": a tempo-warped model needs the beat clock in its context");
    warp_.emplace(fps_, *warp);
    interpolates_context_ = warp->context_between_frames;
  }
  const std::vector<std::string> names = block_.representation.names();
  for (std::size_t i = 0; i < names.size(); ++i)
    if (names[i].rfind("root.", 0) == 0 && names[i].find("velocity") != std::string::npos) velocity_dims_.push_back(Eigen::Index(i));
  model_previous_.resize(dims.visible);
  model_current_.resize(dims.visible);
  model_older_.resize(dims.visible);
  model_old_.resize(dims.visible);
  features_.resize(dims.visible);
  smoother_.resize(dims.visible);
  gain_.resize(dims.visible);
  set_motion_gain(motion_gain_for(file, dims.visible));
  set_output_smoothing(output_smoothing_for(file));
  set_floor_radius(kFloorRadiusMetres);
  set_foot_cleanup(foot_cleanup_for(file));
  set_tempo_lock(tempo_lock_for(file));
  channels_.resize(Eigen::Index(skeleton().channel_count()));
  positions_.resize(3, Eigen::Index(joint_count()));
  positions_out_.resize(Eigen::Index(3 * joint_count()));
  reset();
}

void Performer::reset() {
  const Eigen::Index order = dancer_.dims().order;
  const Eigen::MatrixXf history = block_.seed_history.rightCols(order);
  dancer_.seed_history(history.data(), int(order));
  decoder_.reset(motion::RootState{});
  context_normaliser_.reset();
  if (beat_clock_) beat_clock_->reset();
  if (pattern_phase_) pattern_phase_->reset();
  smoother_.reset();
  gain_.reset();
  foot_cleanup_.reset();
  if (warp_) warp_->reset();
  if (lock_) lock_->reset();
  warp_phase_ = 0;
  warp_started_ = false;
  has_previous_context_ = false;
  heard_ = nullptr;
  denormalise(history.data() + (order - 1) * history.rows(), model_current_);
  model_older_ = model_old_ = model_previous_ = model_current_;
  rate_ = 1;
}

void Performer::set_tempo_lock(const std::optional<TempoLockSettings>& settings) {
  if (!settings) {
    lock_.reset();
    return;
  }
  if (!beat_clock_) throw Error("performer: the tempo lock needs a model with the beat clock in its context");
  if (warp_) throw Error("performer: a tempo-warped model already sets its own rate; it cannot also be tempo-locked");
  lock_.emplace(fps_, std::size_t(dancer_.dims().visible), *settings);
}

void Performer::set_floor_radius(double metres) {
  if (!(metres >= 0)) throw Error("performer: the floor radius must be >= 0 metres");
  decoder_.set_floor_keeping(metres * block_.units_per_metre, kFloorRampMetres * block_.units_per_metre);
}

void Performer::set_foot_cleanup(const FootCleanupSettings& settings_m) {
  if (!(settings_m.contact_height >= 0)) throw Error("performer: the foot-contact height must be >= 0 metres");
  std::vector<int> parents;
  for (const motion::Joint& joint : block_.representation.skeleton().joints()) parents.push_back(joint.parent);
  foot_cleanup_.configure(block_.foot_joints, {settings_m.contact_height * block_.units_per_metre, settings_m.turns},
                          feet_of(block_.foot_joints, parents));
}

void Performer::set_output_smoothing(const OutputSmoothing& smoothing) { smoother_.configure(smoothing); }
void Performer::set_motion_gain(const MotionGain& settings) {
  const std::size_t patterns = settings.per_pattern.size();
  if (patterns > 0 && labels_ == 0) throw Error("performer: motion gains per pattern need a pattern model; this one dances to music");
  if (patterns > 0 && int(patterns) != labels_)
    throw Error("performer: motion gains for " + std::to_string(patterns) + " patterns, the model has " + std::to_string(labels_));
  gain_.configure(settings, fps_);
}

const float* Performer::step(const float* descriptors) {
  if (labels_ > 0) throw Error("performer: this model is driven by labels, not descriptors");
  // A non-finite descriptor (it should not happen) must not poison the history forever: the
  // normaliser reads it as the mean.
  const float* raw = descriptors;
  if (beat_clock_) {
    std::copy_n(descriptors, descriptor_dimension_, raw_context_.data());
    beat_clock_->step(descriptors, raw_context_.data() + descriptor_dimension_);
    raw = raw_context_.data();
  }
  // The frame before this one, for a model step that lies between the two (advance).
  if (interpolates_context_) previous_context_ = context_;
  double rate = 1.0;
  if (warp_ || lock_) {
    rate = warp_ ? warp_->advance(beat_clock_->period_seconds()) : lock_->advance(beat_clock_->period_seconds());
    // A warped or locked model hears the clock's period in model time, so the beat it hears has
    // the period it dances at (tempo_warp.hpp: as warped_take gave it in training).
    float& period = raw_context_[Eigen::Index(descriptor_dimension_ + BeatClock::kPeriodOutput)];
    period = float(double(period) * rate);
  }
  context_normaliser_.apply(raw, context_.data(), kPerformerLimit);
  context_[context_normaliser_.dimension()] = 1.0f;
  // A locked model is retimed once it has measured its own period; until then, and without
  // music, it plays at its own speed exactly as unlocked.
  advance(rate, warp_ || (lock_ && lock_->engaged()), false, 0);
  has_previous_context_ = true;
  return show();
}

const float* Performer::step_without_music() {
  if (labels_ > 0) throw Error("performer: this model is driven by labels, not descriptors");
  if (interpolates_context_) previous_context_ = context_;
  context_.setZero();
  context_[context_.size() - 1] = 1.0f;
  advance(1.0, warp_.has_value(), false, 0);
  has_previous_context_ = true;
  return show();
}

const float* Performer::step_label(int label) {
  if (label < 0 || label >= labels_) {
    throw Error("performer: label " + std::to_string(label) + " is not one of the model's " + std::to_string(labels_));
  }
  if (!gain_.settings().per_pattern.empty()) gain_.select_pattern(label);
  advance(1.0, warp_.has_value(), true, pattern_phase_ ? pattern_phase_->step(label) : label);
  return show();
}

void Performer::advance(double rate, bool retimed, bool step_label_mode, int label) {
  const bool between_frames = interpolates_context_ && has_previous_context_ && !step_label_mode;
  auto model_step = [&] {
    const float* heard = context_.data();
    if (between_frames && warp_phase_ > 0) {
      // This model frame lies warp_phase_ / rate of a frame before the current one (the same
      // position warp_frames gives it in training): it hears the context there.
      const float back = float(std::min(1.0, warp_phase_ / rate));
      step_context_ = context_ + back * (previous_context_ - context_);
      heard = step_context_.data();
    }
    if (!step_label_mode) heard_ = heard;
    const float* pose = step_label_mode ? dancer_.step_label(label) : dancer_.step(heard);
    if (lock_) lock_->observe(pose);
    return pose;
  };
  if (!retimed) {
    denormalise(model_step(), features_);
    rate_ = 1;
    if (lock_) {
      // Shown as the retiming loop shows its newest frame (phase 1), so that when the lock
      // engages the dance goes on from here without a step back.
      warp_started_ = true;
      warp_phase_ = 1;
      model_previous_ = model_current_;
      model_current_ = features_;
    }
    return;
  }
  // The same loop as warp_frames (tempo_warp.cpp), which made the training takes.
  rate_ = rate;
  auto next_model_frame = [&] {
    model_older_ = model_old_;
    model_old_ = model_previous_;
    model_previous_ = model_current_;
    denormalise(model_step(), model_current_);
  };
  if (!warp_started_) {
    warp_started_ = true;
    next_model_frame();
  } else {
    warp_phase_ += rate;
    while (warp_phase_ >= 1) {
      warp_phase_ -= 1;
      next_model_frame();
    }
  }
  if (warp_ && warp_->settings().cubic_display) {
    for (Eigen::Index i = 0; i < features_.size(); ++i)
      features_[i] = catmull_rom(model_older_[i], model_old_[i], model_previous_[i], model_current_[i], warp_phase_);
  } else {
    features_ = model_previous_ + warp_phase_ * (model_current_ - model_previous_);
  }
  // The model's velocities are per second of model time; the output's, per second of music.
  for (const Eigen::Index i : velocity_dims_) features_[i] *= rate;
}

void Performer::denormalise(const float* pose, Eigen::VectorXd& features) const {
  for (Eigen::Index i = 0; i < features.size(); ++i) features[i] = double(pose[i]) * motion_std_[i] + motion_mean_[i];
}

void Performer::apply_floor_move(const FloorMove& move) {
  if (move.is_identity()) return;
  for (Eigen::Index j = 0; j < positions_.cols(); ++j) {
    const Eigen::Vector2d xz = move.apply(Eigen::Vector2d(positions_(0, j), positions_(2, j)));
    positions_(0, j) = xz.x();
    positions_(2, j) = xz.y();
  }
  // The root is the top of the skeleton: its local translation and rotation are global.
  const motion::Skeleton& figure = skeleton();
  const std::size_t root = std::size_t(block_.representation.root_joint());
  const Eigen::Vector3d at = motion::local_translation(figure, root, channels_.data());
  const Eigen::Vector2d xz = move.apply(Eigen::Vector2d(at.x(), at.z()));
  motion::set_local_translation(figure, root, Eigen::Vector3d(xz.x(), at.y(), xz.y()), channels_.data());
  const Eigen::Quaterniond turn(Eigen::AngleAxisd(move.turn, Eigen::Vector3d::UnitY()));
  motion::set_local_rotation(figure, root, turn * motion::local_rotation(figure, root, channels_.data()), channels_.data());
  decoder_.place_root(move.turn, xz.x(), xz.y());
}

const float* Performer::show() {
  decoder_.decode(gain_.apply(smoother_.filter(features_)).data(), channels_.data());
  motion::forward_kinematics(skeleton(), channels_.data(), positions_);
  if (foot_cleanup_.enabled()) apply_floor_move(foot_cleanup_.move_for(positions_));
  const double scale = 1.0 / block_.units_per_metre;
  for (Eigen::Index j = 0; j < positions_.cols(); ++j)
    for (int axis = 0; axis < 3; ++axis) positions_out_[3 * j + axis] = float(positions_(axis, j) * scale);
  return positions_out_.data();
}

}  // namespace groovenet::dance
