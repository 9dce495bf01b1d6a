#include "audio/descriptor_config.hpp"
#include "dance/model_descriptors.hpp"
#include "dance/model_timing.hpp"
#include "dance/warped_take.hpp"
#include "dance/performer.hpp"
#include "dance/training_set.hpp"
#include "model/model_file.hpp"
#include "motion/kinematics.hpp"
#include "util/error.hpp"

#include "allocation_counter.hpp"
#include "click_descriptors.hpp"

#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>

using namespace groovenet;

namespace {
constexpr double kPi = 3.14159265358979323846;

// A root stepping along z while one arm swings at `hz`; 25 fps, centimetres.
motion::Motion swinging_walker(int frames, double hz) {
  std::vector<motion::Joint> joints(3);
  joints[0].name = "Hips";
  joints[0].channels = {motion::Channel::x_position, motion::Channel::y_position, motion::Channel::z_position,
                        motion::Channel::y_rotation, motion::Channel::x_rotation, motion::Channel::z_rotation};
  joints[1].name = "Arm";
  joints[1].parent = 0;
  joints[1].offset = {10, 0, 0};
  joints[1].channels = {motion::Channel::z_rotation, motion::Channel::x_rotation, motion::Channel::y_rotation};
  joints[2].name = "Arm_End";
  joints[2].parent = 1;
  joints[2].offset = {0, -50, 0};
  joints[2].end_site = true;
  motion::Motion m;
  m.skeleton = motion::Skeleton(joints);
  m.frame_time = 1.0 / 25;
  m.frames.setZero(frames, 9);
  for (int f = 0; f < frames; ++f) {
    const double t = f * m.frame_time;
    m.frames(f, 1) = 95 + 3 * std::sin(2 * kPi * hz * t);
    m.frames(f, 2) = 20 * t;
    m.frames(f, 3) = 5 * std::sin(2 * kPi * 0.2 * t);
    m.frames(f, 6) = 40 * std::sin(2 * kPi * hz * t);
  }
  return m;
}

dance::DanceTake take(const std::string& name, int frames, double hz) {
  dance::DanceTake t;
  t.name = name;
  t.motion = swinging_walker(frames, hz);
  t.descriptor_dimension = DescriptorConfig::size();
  t.descriptors.resize(std::size_t(frames) * t.descriptor_dimension);
  for (int f = 0; f < frames; ++f)
    for (std::size_t k = 0; k < t.descriptor_dimension; ++k)
      t.descriptors[std::size_t(f) * t.descriptor_dimension + k] = float(std::sin(0.1 * f * (1 + double(k) / 10)) + double(k));
  return t;
}

ModelFile model_for(const dance::TrainingSet& set, int order) {
  ModelFile file;
  FcrbmDims dims{int(set.motion_block.representation.dimension()), 16, 12, 12, 12, order, int(DescriptorConfig::size()) + 1, 0};
  file.model = Fcrbm::initialised(dims, 7, 0.05f);
  DescriptorConfig config;
  config.fps = 25;
  dance::store_descriptor_config(config, file);
  file.metadata.motion = set.motion;
  file.metadata.audio = set.audio;
  file.metadata.skeleton = dance::motion_block_to_json(set.motion_block);
  return file;
}

// A random beat-clock model on the walker takes, whose context has the clock's values computed
// with `clock` (a tempo prior, or the defaults).
ModelFile beat_clock_model(int order, const dance::BeatClockSettings& clock) {
  std::vector<dance::DanceTake> takes = {take("a", 120, 1.0), take("b", 90, 2.0)};
  for (dance::DanceTake& t : takes) {
    t.descriptors = dance::with_beat_clock(t.descriptors, t.descriptor_dimension, 25.0, clock);
    t.descriptor_dimension += dance::BeatClock::kOutputs;
  }
  ModelFile file = model_for(dance::build_training_set(takes, {}, order), order);
  file.model = Fcrbm::initialised({file.model.dims.visible, 16, 12, 12, 12, order,
                                   int(DescriptorConfig::size() + dance::BeatClock::kOutputs) + 1, 0},
                                  7, 0.05f);
  DescriptorConfig config;
  config.fps = 25;
  dance::store_descriptor_config(config, file, true);
  return file;
}
}  // namespace

TEST_CASE("training set: z-scored motion, descriptors plus a constant unit, a seed history") {
  const int order = 4;
  const dance::TrainingSet set = dance::build_training_set({take("a", 120, 1.0), take("b", 90, 2.0)}, {take("v", 60, 1.5)}, order);
  REQUIRE(set.train.size() == 2);
  REQUIRE(set.validation.size() == 1);
  CHECK(set.train_frames == 210);
  CHECK(set.validation_frames == 60);
  const Eigen::Index d = Eigen::Index(set.motion_block.representation.dimension());
  CHECK(set.train[0].motion.rows() == d);
  CHECK(set.train[0].context.rows() == Eigen::Index(DescriptorConfig::size()) + 1);
  CHECK((set.train[1].context.row(set.train[1].context.rows() - 1).array() == 1.0f).all());
  // Training frames are z-scored by the training statistics: pooled mean 0, std 1 per row.
  Eigen::MatrixXf pooled(d, 210);
  pooled << set.train[0].motion, set.train[1].motion;
  for (Eigen::Index r = 0; r < d; ++r) {
    CHECK(pooled.row(r).mean() == doctest::Approx(0.0).epsilon(1e-4).scale(1));
  }
  CHECK(set.motion_block.seed_history.cols() == order);
  CHECK(set.motion_block.seed_history.col(0).isApprox(set.train[0].motion.col(50)));
  CHECK_THROWS_WITH(dance::build_training_set({}, {}, order), "training set: no training takes");
}

TEST_CASE("performer: steps give the forward kinematics of the decoded pose, in metres, deterministically") {
  const int order = 4;
  const dance::TrainingSet set = dance::build_training_set({take("a", 120, 1.0), take("b", 90, 2.0)}, {}, order);
  const ModelFile file = model_for(set, order);
  const std::vector<std::uint8_t> bytes = encode_model_file(file);
  const ModelFile loaded = decode_model_file(bytes.data(), bytes.size(), "performer.gnm");

  dance::Performer performer(loaded, "performer.gnm");
  dance::Performer twin(loaded, "performer.gnm");
  CHECK(performer.fps() == 25.0);
  CHECK(performer.joint_count() == 3);
  CHECK(performer.descriptor_dimension() == DescriptorConfig::size());
  const dance::DanceTake music = take("m", 40, 1.0);
  std::vector<float> first_run;
  Eigen::Matrix3Xd expected(3, 3);
  for (int t = 0; t < 40; ++t) {
    const float* descriptors = music.descriptors.data() + std::size_t(t) * music.descriptor_dimension;
    const float* positions = performer.step(descriptors);
    const float* again = twin.step(descriptors);
    motion::forward_kinematics(performer.skeleton(), performer.channels(), expected);
    for (int j = 0; j < 3; ++j) {
      for (int axis = 0; axis < 3; ++axis) {
        CHECK(std::isfinite(positions[3 * j + axis]));
        CHECK(positions[3 * j + axis] == doctest::Approx(expected(axis, j) / 100.0).epsilon(1e-5));
        CHECK(positions[3 * j + axis] == again[3 * j + axis]);
      }
    }
    // The arm's end hangs 50 cm below the shoulder, whatever the pose: the bone length holds.
    const Eigen::Vector3f shoulder(positions[3], positions[4], positions[5]), hand(positions[6], positions[7], positions[8]);
    CHECK((hand - shoulder).norm() == doctest::Approx(0.5).epsilon(1e-4));
    first_run.insert(first_run.end(), positions, positions + 9);
  }
  performer.reset();
  for (int t = 0; t < 40; ++t) {
    const float* positions = performer.step(music.descriptors.data() + std::size_t(t) * music.descriptor_dimension);
    for (int i = 0; i < 9; ++i) CHECK(positions[i] == first_run[std::size_t(9 * t + i)]);
  }
}

TEST_CASE("performer: a model for other descriptors is refused with the place they differ") {
  const dance::TrainingSet set = dance::build_training_set({take("a", 60, 1.0)}, {}, 4);
  ModelFile file = model_for(set, 4);
  file.metadata.descriptor_layout[3] = "loudness";
  CHECK_THROWS_WITH(dance::descriptor_config_for(file, "old.gnm"),
                    doctest::Contains("old.gnm: the model's descriptor layout differs from this build's at value 3 ('loudness' in the model"));
  ModelFile labels = model_for(set, 4);
  CHECK_THROWS_AS(dance::Performer(labels, "x.gnm").step_label(0), Error);
}

TEST_CASE("model descriptors: the analysis' oversampling is stored with the model, 1 for files from before it, and checked") {
  const dance::TrainingSet set = dance::build_training_set({take("a", 60, 1.0)}, {}, 4);
  ModelFile file = model_for(set, 4);
  CHECK(file.metadata.provenance["descriptor_oversampling"] == 1);
  DescriptorConfig config;
  config.fps = 25;
  config.oversampling = 4;
  dance::store_descriptor_config(config, file);
  CHECK(dance::descriptor_config_for(file, "new.gnm").oversampling == 4);
  CHECK(dance::recorded_descriptor_config(file, "new.gnm").oversampling == 4);
  file.metadata.provenance.erase("descriptor_oversampling");  // a model trained before oversampling existed
  CHECK(dance::descriptor_config_for(file, "old.gnm").oversampling == 1);
  file.metadata.provenance["descriptor_oversampling"] = 0;
  CHECK_THROWS_WITH(dance::descriptor_config_for(file, "bad.gnm"), "bad.gnm: provenance.descriptor_oversampling must be a whole number 1..16");
  file.metadata.provenance["descriptor_oversampling"] = "4";
  CHECK_THROWS_WITH(dance::recorded_descriptor_config(file, "bad.gnm"), "bad.gnm: provenance.descriptor_oversampling must be a whole number 1..16");
}

TEST_CASE("performer: output smoothing low-passes what is shown and leaves the model's own frames alone") {
  const int order = 4;
  const dance::TrainingSet set = dance::build_training_set({take("a", 120, 1.0), take("b", 90, 2.0)}, {}, order);
  ModelFile file = model_for(set, order);
  dance::Performer plain(file, "plain.gnm");
  dance::store_output_smoothing({0.5f, 1}, file);
  dance::Performer smooth(file, "smooth.gnm");
  CHECK(plain.output_smoothing().amount == 0.0f);
  CHECK(smooth.output_smoothing().amount == 0.5f);
  CHECK(smooth.output_smoothing().order == 1);
  CHECK_THROWS_WITH_AS(smooth.set_output_smoothing({1.0f, 1}), doctest::Contains("[0, 1)"), groovenet::Error);
  const dance::DanceTake music = take("m", 60, 1.0);
  // Root yaw speed and joint angles, as channels: the smoothed channels move less per frame.
  double plain_change = 0, smooth_change = 0;
  std::vector<double> plain_last, smooth_last;
  for (int t = 0; t < 60; ++t) {
    const float* descriptors = music.descriptors.data() + std::size_t(t) * music.descriptor_dimension;
    plain.step(descriptors);
    smooth.step(descriptors);
    // The models' own frames are identical: smoothing does not feed back.
    for (int i = 0; i < int(set.motion_block.representation.dimension()); ++i) CHECK(plain.visible()[i] == smooth.visible()[i]);
    const std::size_t channels = plain.skeleton().channel_count();
    std::vector<double> p(plain.channels() + 3, plain.channels() + channels), s(smooth.channels() + 3, smooth.channels() + channels);
    if (t == 0) {
      for (std::size_t i = 0; i < p.size(); ++i) CHECK(p[i] == doctest::Approx(s[i]));  // the first frame is shown as it is
    } else {
      for (std::size_t i = 0; i < p.size(); ++i) {
        plain_change += std::abs(p[i] - plain_last[i]);
        smooth_change += std::abs(s[i] - smooth_last[i]);
      }
    }
    plain_last = p;
    smooth_last = s;
  }
  CHECK(smooth_change < 0.9 * plain_change);
}

TEST_CASE("performer: the output smoothing's sections come from the model file, and two sections smooth what is shown more than one") {
  const int order = 4;
  const dance::TrainingSet set = dance::build_training_set({take("a", 120, 1.0), take("b", 90, 2.0)}, {}, order);
  ModelFile file = model_for(set, order);
  dance::store_output_smoothing({0.3f, 1}, file);
  dance::Performer one(file, "one.gnm");
  dance::store_output_smoothing({0.3f, 2}, file);
  dance::Performer two(file, "two.gnm");
  CHECK(one.output_smoothing().order == 1);
  CHECK(two.output_smoothing().order == 2);
  CHECK(two.output_smoothing().amount == 0.3f);
  CHECK_THROWS_WITH_AS(two.set_output_smoothing({0.3f, 5}), doctest::Contains("order must be 1 to 4, got 5"), groovenet::Error);
  CHECK(two.output_smoothing().order == 2);  // a refused setting changes nothing
  const dance::DanceTake music = take("m", 60, 1.0);
  // The second difference of the channels (their acceleration), summed: the cascade takes off more.
  double one_bend = 0, two_bend = 0;
  std::vector<std::vector<double>> one_frames, two_frames;
  const std::size_t channels = one.skeleton().channel_count();
  for (int t = 0; t < 60; ++t) {
    const float* descriptors = music.descriptors.data() + std::size_t(t) * music.descriptor_dimension;
    one.step(descriptors);
    two.step(descriptors);
    for (int i = 0; i < int(set.motion_block.representation.dimension()); ++i) CHECK(one.visible()[i] == two.visible()[i]);
    one_frames.emplace_back(one.channels() + 3, one.channels() + channels);
    two_frames.emplace_back(two.channels() + 3, two.channels() + channels);
  }
  for (std::size_t t = 2; t < one_frames.size(); ++t)
    for (std::size_t i = 0; i < one_frames[t].size(); ++i) {
      one_bend += std::abs(one_frames[t][i] - 2 * one_frames[t - 1][i] + one_frames[t - 2][i]);
      two_bend += std::abs(two_frames[t][i] - 2 * two_frames[t - 1][i] + two_frames[t - 2][i]);
    }
  CHECK(two_bend > 0);
  CHECK(two_bend < 0.9 * one_bend);
}

TEST_CASE("performer: the foot-contact clean-up holds a foot on the floor, and what is shown stays the kinematics of the channels") {
  const int order = 4;
  dance::TrainingSetOptions options;
  options.foot_joints = {1, 2};  // the walker's arm and its end stand in for a foot: two joints, so it can be turned
  const dance::TrainingSet set = dance::build_training_set({take("a", 120, 1.0), take("b", 90, 2.0)}, {}, order, options);
  ModelFile file = model_for(set, order);
  dance::Performer plain(file, "plain.gnm");
  dance::store_foot_cleanup({0.5, dance::TurnHold::always}, file);  // contact within 50 cm of the lowest the end has been; turns held
  dance::Performer cleaned(file, "cleaned.gnm");
  CHECK(plain.foot_cleanup().contact_height == 0.0);
  CHECK(cleaned.foot_cleanup().contact_height == doctest::Approx(0.5));
  CHECK(cleaned.foot_cleanup().turns == dance::TurnHold::always);
  const dance::DanceTake music = take("m", 80, 1.0);
  // The end's horizontal travel while in contact, weighted as the clean-up weighs it.
  auto held_travel = [](const std::vector<Eigen::Vector3d>& end) {
    double floor = end.front().y(), travel = 0;
    for (const Eigen::Vector3d& p : end) floor = std::min(floor, p.y());
    for (std::size_t t = 1; t < end.size(); ++t) {
      const double h = end[t].y() - floor;
      travel += std::clamp(2.0 - h / 0.5, 0.0, 1.0) * std::hypot(end[t].x() - end[t - 1].x(), end[t].z() - end[t - 1].z());
    }
    return travel;
  };
  std::vector<Eigen::Vector3d> plain_end, cleaned_end;
  Eigen::Matrix3Xd expected(3, 3);
  for (int t = 0; t < 80; ++t) {
    const float* descriptors = music.descriptors.data() + std::size_t(t) * music.descriptor_dimension;
    const float* p = plain.step(descriptors);
    const float* c = cleaned.step(descriptors);
    for (int i = 0; i < int(set.motion_block.representation.dimension()); ++i) CHECK(plain.visible()[i] == cleaned.visible()[i]);
    motion::forward_kinematics(cleaned.skeleton(), cleaned.channels(), expected);
    for (int j = 0; j < 3; ++j)
      for (int axis = 0; axis < 3; ++axis) CHECK(c[3 * j + axis] == doctest::Approx(expected(axis, j) / 100.0).epsilon(1e-5));
    CHECK(c[7] == doctest::Approx(p[7]).epsilon(1e-6));  // heights are never changed
    plain_end.emplace_back(p[6], p[7], p[8]);
    cleaned_end.emplace_back(c[6], c[7], c[8]);
  }
  CHECK(held_travel(plain_end) > 0.01);
  CHECK(held_travel(cleaned_end) < 0.5 * held_travel(plain_end));
  // A model written before the two-feet setting stored true or false.
  file.metadata.provenance["foot_cleanup_turns"] = true;
  CHECK(dance::Performer(file, "old.gnm").foot_cleanup().turns == dance::TurnHold::always);
  file.metadata.provenance["foot_cleanup_turns"] = false;
  CHECK(dance::Performer(file, "old.gnm").foot_cleanup().turns == dance::TurnHold::none);
  file.metadata.provenance["foot_cleanup_turns"] = "two-feet";
  CHECK(dance::Performer(file, "new.gnm").foot_cleanup().turns == dance::TurnHold::two_feet);
  file.metadata.provenance["foot_cleanup_turns"] = "yes";
  CHECK_THROWS_WITH_AS(dance::Performer(file, "bad.gnm"), "model: provenance.foot_cleanup_turns must be none, two-feet or always, got 'yes'",
                       groovenet::Error);
  file.metadata.provenance["foot_cleanup_turns"] = 1;
  CHECK_THROWS_WITH_AS(dance::Performer(file, "bad.gnm"), "model: provenance.foot_cleanup_turns must be none, two-feet or always",
                       groovenet::Error);
  file.metadata.provenance["foot_cleanup_height_m"] = 2.5;  // centimetres written as metres
  CHECK_THROWS_WITH_AS(dance::Performer(file, "bad.gnm"), "model: provenance.foot_cleanup_height_m must be a number of metres in [0, 1)",
                       groovenet::Error);
  CHECK_THROWS_WITH_AS(cleaned.set_foot_cleanup({-1, dance::TurnHold::none}), "performer: the foot-contact height must be >= 0 metres", groovenet::Error);
}

TEST_CASE("performer: a beat-clock model takes the extractor's frames and computes the clock's context itself") {
  const int order = 4;
  ModelFile file = beat_clock_model(order, {});
  DescriptorConfig config;
  config.fps = 25;
  CHECK(dance::uses_beat_clock(file));
  CHECK(file.metadata.descriptor_layout[DescriptorConfig::size()] == "onset_strength");
  CHECK(dance::descriptor_config_for(file, "clock.gnm").fps == 25.0);

  dance::Performer performer(file, "clock.gnm");
  REQUIRE(performer.beat_clock() != nullptr);
  CHECK(performer.descriptor_dimension() == DescriptorConfig::size());
  // The Performer's clock is the clock the training set was built with: the same values.
  const dance::DanceTake music = take("m", 60, 1.0);
  dance::BeatClock clock(25.0, DescriptorConfig::size());
  float expected[dance::BeatClock::kOutputs];
  for (int t = 0; t < 60; ++t) {
    const float* descriptors = music.descriptors.data() + std::size_t(t) * music.descriptor_dimension;
    const float* positions = performer.step(descriptors);
    clock.step(descriptors, expected);
    CHECK(std::isfinite(positions[0]));
    CHECK(performer.beat_clock()->phase() == doctest::Approx(clock.phase()));
  }
  CHECK(std::isfinite(performer.step_without_music()[0]));
  // A model trained without the clock is not read as one with it.
  dance::store_descriptor_config(config, file, false);
  CHECK_FALSE(dance::uses_beat_clock(file));
}

TEST_CASE("floor keeping turns a dancer who walks straight on back in at the edge of the floor") {
  const dance::TrainingSet set = dance::build_training_set({take("a", 120, 1.0)}, {}, 4);
  const motion::MotionRepresentation& representation = set.motion_block.representation;
  // The walker goes forward at 20 units per second: repeat one of its frames for ten minutes.
  const motion::FeatureClip clip = representation.encode(swinging_walker(120, 1.0));
  Eigen::VectorXd frame = clip.frames.row(10).transpose();
  const std::vector<std::string> names = representation.names();
  for (std::size_t k = 0; k < names.size(); ++k)
    if (names[k] == "root.yaw_velocity") frame[Eigen::Index(k)] = 0.0;  // straight ahead, no turning of its own
  std::vector<double> channels(representation.skeleton().channel_count());
  auto furthest = [&](double radius) {
    motion::PoseDecoder decoder(representation, 1.0 / 25);
    decoder.set_floor_keeping(radius, 100.0);
    decoder.reset({});
    double far = 0;
    for (int t = 0; t < 25 * 600; ++t) {
      decoder.decode(frame.data(), channels.data());
      far = std::max(far, std::hypot(decoder.root().x, decoder.root().z));
    }
    return far;
  };
  CHECK(furthest(0.0) == doctest::Approx(20.0 * 600).epsilon(0.01));  // off: 12,000 units in a straight line
  const double kept = furthest(300.0);
  CHECK(kept > 300.0);  // it reaches the edge, and turns there
  CHECK(kept < 400.0);
  motion::PoseDecoder decoder(representation, 1.0 / 25);
  CHECK_THROWS(decoder.set_floor_keeping(-1.0, 100.0));
}

TEST_CASE("a warped take is the take in model time: more frames for a fast beat, velocities per model second") {
  dance::DanceTake t = take("a", 120, 1.0);
  t.descriptors = dance::with_beat_clock(t.descriptors, t.descriptor_dimension, 25.0);
  const std::size_t period_column = t.descriptor_dimension + dance::BeatClock::kPeriodOutput;
  t.descriptor_dimension += dance::BeatClock::kOutputs;
  for (int f = 0; f < 120; ++f) t.descriptors[std::size_t(f) * t.descriptor_dimension + period_column] = 0.44f;  // a beat 1.25x the reference's
  dance::TempoWarpSettings settings;  // reference 0.55 s
  const dance::DanceTake warped = dance::warped_take(t, period_column, 25.0, settings);
  CHECK(warped.motion.frames.rows() == 1 + 148);  // 1 + floor(119 * 1.25)
  CHECK(warped.descriptors.size() == std::size_t(warped.motion.frames.rows()) * t.descriptor_dimension);
  CHECK(warped.motion.frame_time == t.motion.frame_time);
  // The model reads the clock's period in model time: the reference, once the rate settled.
  CHECK(warped.descriptors[100 * t.descriptor_dimension + period_column] == doctest::Approx(0.55).epsilon(1e-5));
  // The walker covers 20 cm per second of music; a model second is 1/1.25 of one.
  const dance::TrainingSet set = dance::build_training_set({warped}, {}, 4);
  const motion::FeatureClip clip = set.motion_block.representation.encode(warped.motion);
  const std::vector<std::string> names = set.motion_block.representation.names();
  for (std::size_t k = 0; k < names.size(); ++k)
    if (names[k] == "root.floor_velocity.z") CHECK(clip.frames(60, Eigen::Index(k)) == doctest::Approx(16.0).epsilon(0.05));
  CHECK_THROWS_AS(dance::warped_take(t, t.descriptor_dimension, 25.0, settings), Error);
}

TEST_CASE("a warped take's model frames hear the context at their own time between two output frames") {
  dance::DanceTake t = take("a", 120, 1.0);
  const std::size_t width = t.descriptor_dimension + dance::BeatClock::kOutputs, period_column = t.descriptor_dimension + 1;
  std::vector<float> rows(120 * width, 0.0f);
  for (std::size_t f = 0; f < 120; ++f) {
    std::copy_n(t.descriptors.data() + f * t.descriptor_dimension, t.descriptor_dimension, rows.data() + f * width);
    rows[f * width] = float(f);                        // a ramp: interpolation between frames is exact on it
    rows[f * width + period_column] = f < 60 ? 0.44f : 0.5f;  // the beat slows halfway
  }
  t.descriptors = rows;
  t.descriptor_dimension = width;
  dance::TempoWarpSettings settings;  // reference 0.55 s: 1.25 then 1.1 model frames per frame
  settings.smoothing_seconds = 0;
  const dance::WarpedFrames frames = dance::warp_frames(t.descriptors.data() + period_column, width, 120, 25.0, settings);
  const dance::DanceTake made_at = dance::warped_take(t, period_column, 25.0, settings);
  settings.context_between_frames = true;
  const dance::DanceTake between = dance::warped_take(t, period_column, 25.0, settings);
  REQUIRE(between.descriptors.size() == made_at.descriptors.size());
  std::size_t moved = 0;
  for (std::size_t k = 0; k < frames.positions.size(); ++k) {
    CAPTURE(k);
    CHECK(made_at.descriptors[k * width] == doctest::Approx(double(frames.made_at[k])));
    CHECK(between.descriptors[k * width] == doctest::Approx(frames.positions[k]).epsilon(1e-5));
    if (double(frames.made_at[k]) - frames.positions[k] > 0.05) ++moved;
    // The clock's period in model time, each output frame's own rate: the reference, but for the
    // model frame that lies across the change of beat.
    const double period = double(between.descriptors[k * width + period_column]);
    if (frames.made_at[k] != 60) CHECK(period == doctest::Approx(0.55).epsilon(1e-5));
  }
  CHECK(moved > frames.positions.size() / 2);  // at 1.25 and 1.1 most model frames lie between two
}

TEST_CASE("performer: a tempo-warped model dances 10% faster to the same clicks 10% faster, allocating nothing") {
  const int order = 4;
  dance::BeatClockSettings clock;
  clock.tempo_prior_seconds = 0.55;
  ModelFile file = beat_clock_model(order, clock);
  dance::store_beat_clock_settings(clock, file);
  // Both ways of hearing and showing the model's frames (tempo_warp.hpp).
  for (const bool timed_between_frames : {false, true}) {
    CAPTURE(timed_between_frames);
    dance::TempoWarpSettings warp;
    warp.context_between_frames = warp.cubic_display = timed_between_frames;
    dance::store_tempo_warp(warp, file);
    dance::Performer performer(file, "warp.gnm");
    REQUIRE(performer.tempo_warp() != nullptr);
    CHECK(performer.tempo_warp()->settings().cubic_display == timed_between_frames);

    // Clicks every 0.5 s, then the same 10% faster: the median rate follows by 1.1.
    auto median_rate = [&](double period_s) {
      const std::size_t dimension = DescriptorConfig::size(), frames = 750;
      const std::vector<float> d = groovenet::testing::click_descriptors(frames, period_s * 25, 2.0);
      performer.reset();
      std::vector<double> rates;
      std::size_t allocations = 0;
      for (std::size_t f = 0; f < frames; ++f) {
        const std::size_t before = groovenet::testing::allocation_count();
        const float* positions = performer.step(d.data() + f * dimension);
        allocations += groovenet::testing::allocation_count() - before;
        CHECK(std::isfinite(positions[0]));
        if (f > 400) rates.push_back(performer.tempo_rate());
      }
      CHECK(allocations == 0);
      std::nth_element(rates.begin(), rates.begin() + std::ptrdiff_t(rates.size() / 2), rates.end());
      return rates[rates.size() / 2];
    };
    const double normal = median_rate(0.5), fast = median_rate(0.5 / 1.1);
    CHECK(normal == doctest::Approx(0.55 / 0.5).epsilon(0.03));
    CHECK(fast / normal == doctest::Approx(1.1).epsilon(0.02));
    // Without music it keeps the reference tempo.
    performer.step_without_music();
    CHECK(performer.tempo_rate() == 1.0);
  }
  // A warped model without the clock cannot keep time and is refused.
  ModelFile no_clock = model_for(dance::build_training_set({take("a", 120, 1.0)}, {}, order), order);
  dance::store_tempo_warp(dance::TempoWarpSettings{}, no_clock);
  CHECK_THROWS_WITH(dance::Performer(no_clock, "bad.gnm"), doctest::Contains("bad.gnm: a tempo-warped model needs the beat clock"));
}

TEST_CASE("performer: a warped model's frames hear the context where warp_frames puts them between output frames") {
  ModelFile file = beat_clock_model(4, {});
  dance::TempoWarpSettings warp;  // reference 0.55 s
  warp.context_between_frames = true;
  dance::store_tempo_warp(warp, file);
  dance::Performer performer(file, "warp.gnm");
  CHECK(performer.model_context() == nullptr);
  // Clicks every 0.44 s (about 1.25 model frames per frame once the clock has them), and the
  // first descriptor a ramp from -2 to +2 training standard deviations, so that the context it
  // gives is linear in time and its value tells where in time the model frame was heard.
  const std::size_t dimension = DescriptorConfig::size(), frames = 400;
  std::vector<float> d = groovenet::testing::click_descriptors(frames, 0.44 * 25, 2.0);
  const double mean = file.metadata.audio.mean[0], std = file.metadata.audio.std[0];
  auto z = [&](std::size_t t) { return -2.0 + 4.0 * double(t) / double(frames); };
  for (std::size_t t = 0; t < frames; ++t) d[t * dimension] = float(mean + std * z(t));
  // The stepping loop of warp_frames, replayed from the rates the Performer reports: the last
  // model frame made in output frame t lies phase / rate of a frame before it.
  double phase = 0;
  std::size_t checked = 0, between = 0;
  for (std::size_t t = 0; t < frames; ++t) {
    performer.step(d.data() + t * dimension);
    const double rate = performer.tempo_rate();
    int made = 1;
    if (t > 0) {
      phase += rate;
      for (made = 0; phase >= 1; ++made) phase -= 1;
    }
    if (made == 0 || t == 0) continue;
    const double back = phase / rate;
    CAPTURE(t);
    CHECK(double(performer.model_context()[0]) == doctest::Approx(z(t) - back * (z(t) - z(t - 1))).epsilon(1e-4));
    ++checked;
    if (back > 0.05) ++between;
  }
  CHECK(checked > 350);
  CHECK(between > checked / 2);  // most model frames fall between two output frames
  // Without the setting every model frame hears its output frame's own context.
  dance::store_tempo_warp(dance::TempoWarpSettings{}, file);
  dance::Performer plain(file, "warp.gnm");
  for (std::size_t t = 0; t < 100; ++t) {
    plain.step(d.data() + t * dimension);
    CHECK(double(plain.model_context()[0]) == doctest::Approx(z(t)).epsilon(1e-4));
  }
}

TEST_CASE("performer: a tempo-locked model plays at its own period over the clock's, allocating nothing") {
  const int order = 4;
  ModelFile file = beat_clock_model(order, {});
  dance::TempoLockSettings instant;
  instant.smoothing_seconds = 0;
  dance::store_tempo_lock(instant, file);
  dance::Performer performer(file, "lock.gnm");
  REQUIRE(performer.tempo_lock() != nullptr);
  ModelFile unlocked_file = file;
  dance::store_tempo_lock(std::nullopt, unlocked_file);
  dance::Performer unlocked(unlocked_file, "unlocked.gnm");
  REQUIRE(unlocked.tempo_lock() == nullptr);
  const std::size_t dimension = DescriptorConfig::size(), frames = 400, joints = performer.joint_count();
  const std::vector<float> d = groovenet::testing::click_descriptors(frames, 0.5 * 25, 2.0);
  std::size_t allocations = 0, locked = 0, same_before = 0, differ_after = 0;
  for (std::size_t f = 0; f < frames; ++f) {
    const std::size_t before = groovenet::testing::allocation_count();
    const float* positions = performer.step(d.data() + f * dimension);
    allocations += groovenet::testing::allocation_count() - before;
    CHECK(std::isfinite(positions[0]));
    // Until the lock has measured the dance it plays exactly as unlocked; then it is retimed.
    const float* plain_positions = unlocked.step(d.data() + f * dimension);
    const bool same = std::equal(positions, positions + 3 * joints, plain_positions);
    if (!performer.tempo_lock()->engaged()) same_before += same ? 1 : 0;
    else differ_after += same ? 0 : 1;
    const double rate = performer.tempo_rate();
    CHECK(rate >= std::sqrt(0.5));
    CHECK(rate < std::sqrt(2.0));
    // With no smoothing the rate is the dance's period over the clock's, folded.
    const dance::TempoLock& lock = *performer.tempo_lock();
    if (lock.engaged()) {
      ++locked;
      CHECK(rate == doctest::Approx(dance::folded_ratio(lock.dance_period_seconds(), performer.beat_clock()->period_seconds())));
    } else {
      CHECK(rate == 1.0);
    }
  }
  CHECK(allocations == 0);
  CHECK(locked > 200);  // measured from 6 s on
  CHECK(same_before == frames - locked);
  CHECK(differ_after > locked / 2);
  // Without music it plays at the model's own speed.
  performer.step_without_music();
  CHECK(performer.tempo_rate() == 1.0);
  performer.set_tempo_lock(std::nullopt);
  CHECK(performer.tempo_lock() == nullptr);

  // The lock needs the clock, and a warped model sets its own rate.
  ModelFile no_clock = model_for(dance::build_training_set({take("a", 120, 1.0)}, {}, order), order);
  dance::Performer plain(no_clock, "plain.gnm");
  CHECK_THROWS_WITH(plain.set_tempo_lock(dance::TempoLockSettings{}), doctest::Contains("the tempo lock needs a model with the beat clock"));
  dance::store_tempo_lock(dance::TempoLockSettings{}, no_clock);
  CHECK_THROWS_WITH(dance::Performer(no_clock, "bad.gnm"), doctest::Contains("the tempo lock needs a model with the beat clock"));
  ModelFile warped = beat_clock_model(order, {});
  dance::store_tempo_warp(dance::TempoWarpSettings{}, warped);
  dance::Performer warped_performer(warped, "warp.gnm");
  CHECK_THROWS_WITH(warped_performer.set_tempo_lock(dance::TempoLockSettings{}), doctest::Contains("cannot also be tempo-locked"));
}

TEST_CASE("performer: a pattern model with a pattern clock is chosen by pattern, and its beat picks the label") {
  const int order = 4, patterns = 2, bins = 4;
  const dance::TrainingSet set = dance::build_training_set({take("a", 60, 1.0)}, {}, order);
  ModelFile plain;
  plain.model = Fcrbm::initialised({int(set.motion_block.representation.dimension()), 16, 12, 12, 12, order, 5, patterns * bins}, 3, 0.05f);
  plain.model.params.L.setRandom();  // every label its own features, so a wrong label shows
  plain.metadata.fps = 25;
  plain.metadata.motion = set.motion;
  plain.metadata.skeleton = dance::motion_block_to_json(set.motion_block);
  ModelFile clocked = plain;
  dance::store_pattern_clock({bins, 0.32}, clocked);  // 8 frames a beat at 25 fps: 2 frames a bin
  clocked.metadata.label_names = {"first", "second"};
  dance::Performer by_label(plain, "plain.gnm"), by_pattern(clocked, "clocked.gnm");
  CHECK(by_label.label_count() == patterns * bins);
  CHECK(by_pattern.label_count() == patterns);
  // Pattern 1 for a beat and a half, then pattern 0: the clocked model must dance exactly the
  // labels pattern * bins + the beat's bin.
  const double per_frame = 1.0 / (0.32 * 25);
  double phase = 0;
  int differing = 0;
  for (int t = 0; t < 24; ++t) {
    const int pattern = t < 12 ? 1 : 0;
    const int label = pattern * bins + dance::phase_bin(phase, bins);
    phase += per_frame;
    by_label.step_label(label);
    by_pattern.step_label(pattern);
    for (int i = 0; i < int(set.motion_block.representation.dimension()); ++i) differing += by_label.visible()[i] != by_pattern.visible()[i];
  }
  CHECK(differing == 0);
  // A different bin is a different label: pattern 1 held from the start differs from label 4 held.
  by_label.reset();
  by_pattern.reset();
  double apart = 0;
  for (int t = 0; t < 8; ++t) {
    by_label.step_label(4);
    by_pattern.step_label(1);
    for (int i = 0; i < int(set.motion_block.representation.dimension()); ++i) apart += std::abs(by_label.visible()[i] - by_pattern.visible()[i]);
  }
  CHECK(apart > 1e-3);
  CHECK_THROWS_WITH_AS(by_pattern.step_label(2), "performer: label 2 is not one of the model's 2", Error);
  clocked.metadata.label_names = {"one", "two", "three", "four"};
  CHECK_THROWS_WITH_AS(dance::Performer(clocked, "bad.gnm"), "bad.gnm: label_names names 4 patterns, the model has 2", Error);
}

TEST_CASE("performer: a pattern model's gains per pattern follow the label held, and a music model refuses them") {
  const int order = 4, patterns = 2;
  const dance::TrainingSet set = dance::build_training_set({take("a", 60, 1.0)}, {}, order);
  const auto dimension = std::size_t(set.motion_block.representation.dimension());
  ModelFile plain;
  plain.model = Fcrbm::initialised({int(dimension), 16, 12, 12, 12, order, 5, patterns}, 3, 0.5f);  // large weights: it moves
  plain.model.params.L.setRandom();
  plain.metadata.fps = 25;
  plain.metadata.motion = set.motion;
  plain.metadata.skeleton = dance::motion_block_to_json(set.motion_block);
  ModelFile gained = plain;
  dance::MotionGain settings;
  settings.per_pattern = {std::vector<float>(dimension, 1.0f), std::vector<float>(dimension, 2.5f)};
  dance::store_motion_gain(settings, gained);
  dance::Performer without(plain, "plain.gnm"), with(gained, "gained.gnm");
  CHECK(with.motion_gain().per_pattern.size() == 2);
  // Pattern 0's gains are 1: the same dance. Pattern 1's are 2.5: another.
  double apart0 = 0, apart1 = 0;
  for (int t = 0; t < 50; ++t) {
    const float* a = without.step_label(0);
    const float* b = with.step_label(0);
    for (int i = 0; i < 3 * without.joint_count(); ++i) apart0 = std::max(apart0, double(std::abs(a[i] - b[i])));
  }
  for (int t = 0; t < 50; ++t) {
    const float* a = without.step_label(1);
    const float* b = with.step_label(1);
    for (int i = 0; i < 3 * without.joint_count(); ++i) apart1 = std::max(apart1, double(std::abs(a[i] - b[i])));
  }
  CHECK(apart0 < 1e-5);
  CHECK(apart1 > 1e-3);

  settings.per_pattern.push_back(std::vector<float>(dimension, 1.0f));
  CHECK_THROWS_WITH_AS(with.set_motion_gain(settings), "performer: motion gains for 3 patterns, the model has 2", Error);
  ModelFile music = model_for(set, order);
  settings.per_pattern.pop_back();
  CHECK_THROWS_WITH_AS(dance::Performer(music, "music.gnm").set_motion_gain(settings),
                       doctest::Contains("motion gains per pattern need a pattern model"), Error);
}
