#include "audio/descriptor_config.hpp"
#include "dance/model_descriptors.hpp"
#include "dance/performer.hpp"
#include "dance/playback_config.hpp"
#include "dance/style_units.hpp"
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
  dance::store_descriptor_layout(25, file);
  dance::store_playback_config({}, file);
  file.metadata.motion = set.motion;
  file.metadata.audio = set.audio;
  file.metadata.skeleton = dance::motion_block_to_json(set.motion_block);
  return file;
}

// A random beat-clock model on the walker takes, whose context has the clock's values.
ModelFile beat_clock_model(int order) {
  std::vector<dance::DanceTake> takes = {take("a", 120, 1.0), take("b", 90, 2.0)};
  for (dance::DanceTake& t : takes) {
    t.descriptors = dance::with_beat_clock(t.descriptors, t.descriptor_dimension, 25.0);
    t.descriptor_dimension += dance::BeatClock::kOutputs;
  }
  ModelFile file = model_for(dance::build_training_set(takes, {}, order), order);
  file.model = Fcrbm::initialised({file.model.dims.visible, 16, 12, 12, 12, order,
                                   int(DescriptorConfig::size() + dance::BeatClock::kOutputs) + 1, 0},
                                  7, 0.05f);
  dance::store_descriptor_layout(25, file, true);
  return file;
}

// The file with its playback section changed by `change`.
template <class Change>
void change_playback(ModelFile& file, Change&& change) {
  dance::PlaybackConfig playback = dance::playback_config_for(file, "test.gnm");
  change(playback);
  dance::store_playback_config(playback, file);
}

// A pattern model of random weights on the walker's representation.
ModelFile pattern_model(const dance::TrainingSet& set, int order, int labels, float scale) {
  ModelFile file;
  file.model = Fcrbm::initialised({int(set.motion_block.representation.dimension()), 16, 12, 12, 12, order, 5, labels}, 3, scale);
  file.model.params.L.setRandom();  // every label its own features, so a wrong label shows
  file.metadata.fps = 25;
  file.metadata.motion = set.motion;
  file.metadata.skeleton = dance::motion_block_to_json(set.motion_block);
  dance::store_playback_config({}, file);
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
    const std::size_t before = groovenet::testing::allocation_count();
    const float* positions = performer.step(music.descriptors.data() + std::size_t(t) * music.descriptor_dimension);
    CHECK(groovenet::testing::allocation_count() == before);  // a step allocates nothing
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

TEST_CASE("performer: output smoothing low-passes what is shown and leaves the model's own frames alone") {
  const int order = 4;
  const dance::TrainingSet set = dance::build_training_set({take("a", 120, 1.0), take("b", 90, 2.0)}, {}, order);
  ModelFile file = model_for(set, order);
  dance::Performer plain(file, "plain.gnm");
  change_playback(file, [](dance::PlaybackConfig& p) { p.output_smoothing = {0.5f, 1}; });
  dance::Performer smooth(file, "smooth.gnm");
  CHECK(plain.playback().output_smoothing.amount == 0.0f);
  CHECK(smooth.playback().output_smoothing.amount == 0.5f);
  CHECK(smooth.playback().output_smoothing.order == 1);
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
  change_playback(file, [](dance::PlaybackConfig& p) { p.output_smoothing = {0.3f, 1}; });
  dance::Performer one(file, "one.gnm");
  change_playback(file, [](dance::PlaybackConfig& p) { p.output_smoothing = {0.3f, 2}; });
  dance::Performer two(file, "two.gnm");
  CHECK(one.playback().output_smoothing.order == 1);
  CHECK(two.playback().output_smoothing.order == 2);
  CHECK(two.playback().output_smoothing.amount == 0.3f);
  CHECK_THROWS_WITH_AS(two.set_output_smoothing({0.3f, 5}), doctest::Contains("order must be 1 to 4, got 5"), groovenet::Error);
  CHECK(two.playback().output_smoothing.order == 2);  // a refused setting changes nothing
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
  options.foot_joints = {1, 2};  // the walker's arm and its end stand in for a foot
  const dance::TrainingSet set = dance::build_training_set({take("a", 120, 1.0), take("b", 90, 2.0)}, {}, order, options);
  ModelFile file = model_for(set, order);
  dance::Performer plain(file, "plain.gnm");
  change_playback(file, [](dance::PlaybackConfig& p) { p.foot_contact_height_m = 0.5; });  // contact within 50 cm of the lowest the end has been
  dance::Performer cleaned(file, "cleaned.gnm");
  CHECK(plain.playback().foot_contact_height_m == 0.0);
  CHECK(cleaned.playback().foot_contact_height_m == 0.5);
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
  dance::PlaybackConfig centimetres = cleaned.playback();
  centimetres.foot_contact_height_m = 2.5;  // centimetres written as metres
  CHECK_THROWS_WITH_AS(dance::Performer(file, centimetres, "bad.gnm"), "bad.gnm: playback.foot_contact_height_m must be in [0, 1) metres",
                       groovenet::Error);
}

TEST_CASE("performer: a beat-clock model takes the extractor's frames and computes the clock's context itself") {
  const int order = 4;
  ModelFile file = beat_clock_model(order);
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
  dance::store_descriptor_layout(25, file, false);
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

TEST_CASE("performer: a pattern model with a pattern clock is chosen by pattern, and its beat picks the label") {
  const int order = 4, patterns = 2, bins = 4;
  const dance::TrainingSet set = dance::build_training_set({take("a", 60, 1.0)}, {}, order);
  const ModelFile plain = pattern_model(set, order, patterns * bins, 0.05f);
  ModelFile clocked = plain;
  change_playback(clocked, [&](dance::PlaybackConfig& p) { p.pattern_clock = dance::PatternClock{bins, 0.32}; });  // 8 frames a beat at 25 fps: 2 frames a bin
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
  const ModelFile plain = pattern_model(set, order, patterns, 0.5f);  // large weights: it moves
  ModelFile gained = plain;
  dance::MotionGain settings;
  settings.per_pattern = {std::vector<float>(dimension, 1.0f), std::vector<float>(dimension, 2.5f)};
  change_playback(gained, [&](dance::PlaybackConfig& p) { p.motion_gain = settings; });
  dance::Performer without(plain, "plain.gnm"), with(gained, "gained.gnm");
  CHECK(with.playback().motion_gain.per_pattern.size() == 2);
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
  {
    const std::size_t before = groovenet::testing::allocation_count();
    with.step_label(0);  // a change of pattern too
    CHECK(groovenet::testing::allocation_count() == before);
  }

  settings.per_pattern.push_back(std::vector<float>(dimension, 1.0f));
  CHECK_THROWS_WITH_AS(with.set_motion_gain(settings), "performer: motion gains for 3 patterns, the model has 2", Error);
  ModelFile music = model_for(set, order);
  settings.per_pattern.pop_back();
  CHECK_THROWS_WITH_AS(dance::Performer(music, "music.gnm").set_motion_gain(settings),
                       doctest::Contains("motion gains per pattern need a pattern model"), Error);
}

namespace {
// A random music model on the walker takes whose context has the style units.
ModelFile style_model_for(const dance::TrainingSet& set, int order) {
  ModelFile file = model_for(set, order);
  const int styles = int(dance::dance_styles().size());
  file.model = Fcrbm::initialised({file.model.dims.visible, 16, 12, 12, 12, order, int(DescriptorConfig::size()) + styles + 1, 0}, 7, 0.3f);
  dance::store_descriptor_layout(25, file, false, true);
  dance::store_style_section(dance::dance_styles(), file);
  file.metadata.audio.mean.insert(file.metadata.audio.mean.end() - 1, std::size_t(styles), 0.0f);
  file.metadata.audio.std.insert(file.metadata.audio.std.end() - 1, std::size_t(styles), 1.0f);
  return file;
}

double max_apart(dance::Performer& a, dance::Performer& b, const std::vector<float>& descriptors, int frames) {
  double apart = 0;
  for (int t = 0; t < frames; ++t) {
    const float* x = a.step(descriptors.data());
    const float* y = b.step(descriptors.data());
    for (std::size_t i = 0; i < 3 * a.joint_count(); ++i) apart = std::max(apart, double(std::abs(x[i] - y[i])));
  }
  return apart;
}
}  // namespace

TEST_CASE("performer: a model with style units dances the style it is set to, with that style's motion gains") {
  const int order = 4;
  const dance::TrainingSet set = dance::build_training_set({take("a", 60, 1.0)}, {}, order);
  const auto dimension = std::size_t(set.motion_block.representation.dimension());
  const ModelFile plain = style_model_for(set, order);
  ModelFile gained = plain;
  dance::MotionGain settings;
  settings.per_pattern = {std::vector<float>(dimension, 1.0f), std::vector<float>(dimension, 1.0f), std::vector<float>(dimension, 1.0f),
                          std::vector<float>(dimension, 2.5f)};
  change_playback(gained, [&](dance::PlaybackConfig& p) { p.motion_gain = settings; });
  dance::Performer without(plain, "plain.gnm"), with(gained, "gained.gnm");
  CHECK(with.styles() == dance::dance_styles());
  const std::vector<float> descriptors(DescriptorConfig::size(), 0.5f);
  const float cha_cha[4] = {1, 0, 0, 0}, waltz[4] = {0, 0, 0, 1};

  // The style changes the dance.
  without.set_style(cha_cha, 4);
  with.set_style(waltz, 4);
  without.reset();
  with.reset();
  dance::Performer waltzing(plain, "plain.gnm");
  waltzing.set_style(waltz, 4);
  CHECK(max_apart(without, waltzing, descriptors, 40) > 1e-3);

  // Cha-cha's gains are 1: the same dance as without gains. Waltz's are 2.5: another.
  with.set_style(cha_cha, 4);
  without.reset();
  with.reset();
  CHECK(max_apart(without, with, descriptors, 40) < 1e-5);
  without.set_style(waltz, 4);
  with.set_style(waltz, 4);
  without.reset();
  with.reset();
  CHECK(max_apart(without, with, descriptors, 40) > 1e-3);

  settings.per_pattern.pop_back();
  CHECK_THROWS_WITH_AS(with.set_motion_gain(settings), "performer: motion gains for 3 styles, the model has 4", Error);
  const float three[3] = {0.5f, 0.5f, 0};
  CHECK_THROWS_WITH_AS(with.set_style(three, 3), doctest::Contains("3 style probabilities, the model has 4 styles"), Error);
  dance::Performer music(model_for(set, order), "music.gnm");
  CHECK(music.styles().empty());
  CHECK_THROWS_WITH_AS(music.set_style(waltz, 4), "performer: this model has no style units (set_style)", Error);
}

TEST_CASE("training set: the style units pass into the context raw, just before the constant unit") {
  const int order = 4;
  std::vector<dance::DanceTake> takes = {take("DANCE_C_1", 60, 1.0), take("DANCE_W_2", 60, 2.0)};
  for (dance::DanceTake& t : takes) {
    const std::vector<float> units = dance::smoothed_one_hot(dance::required_style_of_take(t.name), 4, 0.2f);
    std::vector<float> with_style;
    for (int f = 0; f < 60; ++f) {
      const auto row = t.descriptors.begin() + std::ptrdiff_t(std::size_t(f) * t.descriptor_dimension);
      with_style.insert(with_style.end(), row, row + std::ptrdiff_t(t.descriptor_dimension));
      with_style.insert(with_style.end(), units.begin(), units.end());
    }
    t.descriptors = with_style;
    t.descriptor_dimension += 4;
  }
  dance::TrainingSetOptions options;
  options.raw_rows = 4;
  const dance::TrainingSet set = dance::build_training_set(takes, {}, order, options);
  const Eigen::Index constant = Eigen::Index(DescriptorConfig::size()) + 4;
  REQUIRE(set.train[0].context.rows() == constant + 1);
  CHECK(set.audio.mean[std::size_t(constant) - 1] == 0.0f);
  CHECK(set.audio.std[std::size_t(constant) - 1] == 1.0f);
  CHECK(set.train[0].context(constant - 4, 10) == doctest::Approx(0.85));  // cha-cha
  CHECK(set.train[0].context(constant - 1, 10) == doctest::Approx(0.05));
  CHECK(set.train[1].context(constant - 1, 10) == doctest::Approx(0.85));  // waltz
  CHECK(set.train[1].context(constant, 10) == 1.0f);
  // The descriptors before them are still z-scored.
  CHECK(std::abs(set.train[0].context.row(0).mean() + set.train[1].context.row(0).mean()) < 0.2);
}
