#include "address_sanitizer.hpp"
#include "dataset/tang.hpp"
#include "motion/bvh.hpp"
#include "motion/kinematics.hpp"
#include "motion/rotation.hpp"
#include "util/error.hpp"

#include <doctest/doctest.h>
#include <nlohmann/json.hpp>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <random>
#include <sstream>

using namespace groovenet;
using dataset::TangTake;

namespace {
// A standing figure facing -z with its right (points 3-11, 22) towards +x, in cm.
const double kPose[23][3] = {
    {5.5, 160, 0},  {-5.5, 160, 0}, {0, 100, 0},     {16, 140, 0},   {20, 112, 0},  {21, 100, -2},
    {22, 88, -4},   {10, 88, 0},    {11, 45, -2},    {11, 10, 0},    {5, 3, -6},    {12, 2, -14},
    {-16, 140, 0},  {-20, 112, 0},  {-21, 100, -2},  {-22, 88, -4},  {-10, 88, 0},  {-11, 45, -2},
    {-11, 10, 0},   {-5, 3, -6},    {-12, 2, -14},   {-23, 84, -6},  {23, 84, -6}};

double uniform(std::mt19937& rng, double lo, double hi) { return lo + (hi - lo) * (rng() / 4294967296.0); }

// skeletons.json / config.json text for frames of points (global = center + relative).
std::string skeletons_json(const std::vector<std::array<Eigen::Vector3d, 23>>& frames) {
  nlohmann::json skeletons = nlohmann::json::array(), center = nlohmann::json::array();
  for (const auto& frame : frames) {
    const Eigen::Vector3d c(frame[2].x() + 3, frame[2].y() - 5, frame[2].z() + 1);  // center is not point 2
    nlohmann::json points = nlohmann::json::array();
    for (const auto& p : frame) points.push_back({p.x() - c.x(), p.y() - c.y(), p.z() - c.z()});
    skeletons.push_back(points);
    center.push_back({c.x(), c.y(), c.z()});
  }
  return nlohmann::json{{"length", frames.size()}, {"skeletons", skeletons}, {"center", center}}.dump();
}

std::array<Eigen::Vector3d, 23> standing() {
  std::array<Eigen::Vector3d, 23> frame;
  for (int k = 0; k < 23; ++k) frame[k] = Eigen::Vector3d(kPose[k][0], kPose[k][1], kPose[k][2]);
  return frame;
}

std::string read_text(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return {};
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

// Every `step`-th frame of a take: the fitting error is a per-frame figure, so a subsample
// measures it at a fraction of the time.
TangTake subsample(const TangTake& take, int step) {
  TangTake out = take;
  const Eigen::Index n = (take.frame_count() + step - 1) / step;
  out.points.resize(n, take.points.cols());
  for (Eigen::Index f = 0; f < n; ++f) out.points.row(f) = take.points.row(f * step);
  return out;
}
}  // namespace

TEST_CASE("tang: a take parses into global points and its audio span") {
  std::vector<std::array<Eigen::Vector3d, 23>> frames(3, standing());
  frames[1][0].x() += 1;
  const TangTake take = dataset::parse_tang_take(skeletons_json(frames), R"({"start_position": 50, "end_position": 60})", "DANCE_X_1");
  CHECK(take.frame_count() == 3);
  CHECK((take.point(1, 0) - Eigen::Vector3d(6.5, 160, 0)).norm() < 1e-12);
  CHECK((take.point(2, 20) - Eigen::Vector3d(-12, 2, -14)).norm() < 1e-12);
  CHECK(take.audio_start_seconds() == doctest::Approx(2.0));
  CHECK(take.audio_end_seconds() == doctest::Approx(53.0 / 25));
}

TEST_CASE("tang: bad JSON names the file and the field") {
  const std::string good = skeletons_json({standing(), standing()});
  const std::string config = R"({"start_position": 0, "end_position": 10})";
  CHECK_THROWS_WITH(dataset::parse_tang_take(good.substr(0, good.size() / 2), config, "T"),
                    doctest::Contains("T/skeletons.json: [json.exception.parse_error"));
  CHECK_THROWS_WITH(dataset::parse_tang_take(good, R"({"start_position": 0})", "T"),
                    doctest::Contains("T/config.json: field 'end_position' is missing or not an integer"));
  CHECK_THROWS_WITH(dataset::parse_tang_take(good, R"({"start_position": 0, "end_position": 1})", "T"),
                    doctest::Contains("T/skeletons.json: 2 frames do not fit the span 0..1 of T/config.json"));
  nlohmann::json j = nlohmann::json::parse(good);
  j["length"] = 3;
  CHECK_THROWS_WITH(dataset::parse_tang_take(j.dump(), config, "T"),
                    doctest::Contains("'length' is 3 but 'skeletons' has 2 frames and 'center' 2"));
  j = nlohmann::json::parse(good);
  j["skeletons"][1][7] = {1, 2};
  CHECK_THROWS_WITH(dataset::parse_tang_take(j.dump(), config, "T"), doctest::Contains("T/skeletons.json: skeletons[1][7] is not 3 numbers"));
  j = nlohmann::json::parse(good);
  j["skeletons"][1][7][2] = "x";
  CHECK_THROWS_WITH(dataset::parse_tang_take(j.dump(), config, "T"), doctest::Contains("skeletons[1][7][2] is not a number"));
  j = nlohmann::json::parse(good);
  j["skeletons"][0].erase(22);
  CHECK_THROWS_WITH(dataset::parse_tang_take(j.dump(), config, "T"), doctest::Contains("skeletons[0] has 22 points, expected 23"));
  CHECK_THROWS_WITH(dataset::parse_tang_take(R"({"length": 0, "skeletons": [], "center": []})", config, "T"),
                    doctest::Contains("the take has no frames"));
  // JSON has no NaN: a file holding one fails to parse, with its line and column.
  CHECK_THROWS_WITH(dataset::parse_tang_take("{\"length\": 1,\n \"skeletons\": [[[NaN, 0, 0]]]}", config, "T"),
                    doctest::Contains("line 2, column"));
}

TEST_CASE("tang: a rigid figure in random poses is fitted exactly, and the rest pose is the mean pose") {
  const std::array<Eigen::Vector3d, 23> pose = standing();
  const TangTake rest = dataset::parse_tang_take(skeletons_json({pose, pose}), R"({"start_position": 0, "end_position": 2})", "rest");
  const dataset::TangFitter fitter = dataset::TangFitter::build({&rest}, 1);
  const motion::Skeleton& skeleton = fitter.skeleton();
  CHECK(skeleton.joint_count() == 25);
  CHECK(skeleton.channel_count() == 6 + 3 * 14);  // root + spine, neck, 3 per arm, 3 per leg

  // Zero rotations give the standing figure back: every point where the data put it.
  std::vector<double> zero(skeleton.channel_count(), 0.0);
  zero[0] = 0, zero[1] = 100, zero[2] = 0;
  Eigen::Matrix3Xd positions(3, skeleton.joint_count());
  motion::forward_kinematics(skeleton, zero.data(), positions);
  for (int k = 0; k < 23; ++k) {
    CAPTURE(k);
    CAPTURE(positions.col(fitter.point_joints()[k]).transpose());
    CHECK((positions.col(fitter.point_joints()[k]) - pose[k]).norm() < 1e-9);
  }

  // Random rotations on every joint and a moving root; points from forward kinematics.
  std::mt19937 rng(3);
  std::vector<std::array<Eigen::Vector3d, 23>> frames;
  std::vector<double> channels(skeleton.channel_count());
  for (int f = 0; f < 40; ++f) {
    for (double& c : channels) c = uniform(rng, -40, 40);
    channels[0] = uniform(rng, -100, 100), channels[1] = uniform(rng, 80, 110), channels[2] = uniform(rng, -100, 100);
    motion::forward_kinematics(skeleton, channels.data(), positions);
    std::array<Eigen::Vector3d, 23> frame;
    for (int k = 0; k < 23; ++k) frame[k] = positions.col(fitter.point_joints()[k]);
    frames.push_back(frame);
  }
  const TangTake take = dataset::parse_tang_take(skeletons_json(frames), R"({"start_position": 0, "end_position": 40})", "random");
  for (int steps : {0, 3}) {
    const motion::Motion fitted = fitter.fit(take, steps);
    const dataset::FitError e = fitter.error(take, fitted);
    CAPTURE(steps);
    CHECK(e.worst_cm < 1e-6);
    CHECK(e.frames_over_8cm == 0);
  }
  // A point moved by 10 cm in one frame: least squares spreads it, the error says where.
  frames[5][6].x() += 10;
  const TangTake glitched = dataset::parse_tang_take(skeletons_json(frames), R"({"start_position": 0, "end_position": 40})", "glitch");
  const dataset::FitError e = fitter.error(glitched, fitter.fit(glitched));
  CHECK(e.worst_frame == 5);
  CHECK(e.worst_cm > 2);
  CHECK(e.worst_cm < 10);
}

TEST_CASE("tang: every take of the real data is fitted within 2 cm mean error") {
  const std::filesystem::path root = std::filesystem::path(GROOVENET_SHARED_DATA_DIR) / "tang";
  if (!std::filesystem::is_directory(root)) {
    MESSAGE("skipped: " << root.string() << " is not present (../shared/data holds the test data)");
    return;
  }
  std::vector<std::string> names;
  for (const auto& entry : std::filesystem::directory_iterator(root)) {
    if (std::filesystem::exists(entry.path() / "skeletons.json")) names.push_back(entry.path().filename().string());
  }
  std::sort(names.begin(), names.end());
#if defined(__EMSCRIPTEN__)
  // Parsing 38 takes of JSON takes minutes in node: WASM checks one take (the native suite
  // checks them all), built from that take alone.
  names = {"DANCE_W_23"};
#elif defined(GROOVENET_UNDER_ASAN)
  // Under the sanitizers every take runs the same code, many times slower: every eighth take.
  std::vector<std::string> some;
  for (std::size_t i = 0; i < names.size(); i += 8) some.push_back(names[i]);
  names = some;
#endif
  REQUIRE(!names.empty());
  std::vector<TangTake> takes;
  for (const std::string& name : names) {
    takes.push_back(subsample(dataset::parse_tang_take(read_text(root / name / "skeletons.json"),
                                                       read_text(root / name / "config.json"), name), 4));
  }
  std::vector<const TangTake*> pointers;
  for (const TangTake& take : takes) pointers.push_back(&take);
  const dataset::TangFitter fitter = dataset::TangFitter::build(pointers, 1);
  double largest_mean = 0;
  for (const TangTake& take : takes) {
    const dataset::TangFitter own = fitter.with_proportions_of(take);
    const motion::Motion fitted = own.fit(take);
    const dataset::FitError e = own.error(take, fitted);
    MESSAGE(take.name << ": mean " << e.mean_cm << " cm, worst " << e.worst_cm << " cm (point " << e.worst_point
                      << "), " << e.frames_over_8cm << " of " << take.frame_count() << " frames over 8 cm, data's largest bone stretch "
                      << e.largest_bone_stretch_cm << " cm");
    CAPTURE(take.name);
    CHECK(e.mean_cm <= 2.0);
    largest_mean = std::max(largest_mean, e.mean_cm);
    // The written BVH reads back to the same motion.
    if (&take == &takes.front()) {
      const motion::Motion again = motion::parse_bvh(motion::write_bvh(fitted), "fitted.bvh");
      CHECK((again.frames - fitted.frames).cwiseAbs().maxCoeff() < 1e-6);
    }
  }
  MESSAGE("largest mean fitting error over " << takes.size() << " takes: " << largest_mean << " cm");
}
