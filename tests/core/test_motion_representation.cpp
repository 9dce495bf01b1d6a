#include "motion/bvh.hpp"
#include "motion/kinematics.hpp"
#include "motion/normaliser.hpp"
#include "motion/representation.hpp"
#include "motion/resample.hpp"
#include "util/error.hpp"

#include <doctest/doctest.h>
#include <nlohmann/json.hpp>

#include <cmath>
#include <fstream>
#include <sstream>

using namespace groovenet::motion;

namespace {
constexpr double kPi = 3.14159265358979323846;

std::string read_text(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return {};
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

// A root that walks a circle (radius 100, one turn in 4 s, facing along its path) with one
// swinging arm; frame time 1/50 s.
Motion circle_walk(int frames) {
  std::vector<Joint> joints(3);
  joints[0].name = "Hips";
  // Y X Z: heading first, then the body-frame lean, as q = yaw * tilt.
  joints[0].channels = {Channel::x_position, Channel::y_position, Channel::z_position,
                        Channel::y_rotation, Channel::x_rotation, Channel::z_rotation};
  joints[1].name = "Arm";
  joints[1].parent = 0;
  joints[1].offset = {10, 0, 0};
  joints[1].channels = {Channel::z_rotation, Channel::x_rotation, Channel::y_rotation};
  joints[2].name = "Arm_End";
  joints[2].parent = 1;
  joints[2].offset = {0, -50, 0};
  joints[2].end_site = true;
  Motion m;
  m.skeleton = Skeleton(joints);
  m.frame_time = 0.02;
  m.frames.setZero(frames, 9);
  for (int f = 0; f < frames; ++f) {
    const double t = f * m.frame_time;
    const double angle = 2 * kPi * t / 4.0;  // position on the circle
    m.frames(f, 0) = 100 * std::sin(angle);
    m.frames(f, 1) = 90 + 2 * std::sin(2 * kPi * t);
    m.frames(f, 2) = 100 * std::cos(angle);
    // Heading: yaw = angle + 90 degrees (tangent), plus a constant 10-degree forward lean (X).
    m.frames(f, 3) = angle * 180 / kPi + 90;
    m.frames(f, 4) = 10;
    m.frames(f, 5) = 0;
    m.frames(f, 6) = 40 * std::sin(2 * kPi * t);
  }
  return m;
}

double max_position_error(const Motion& a, const Motion& b) {
  return (joint_positions(a) - joint_positions(b)).cwiseAbs().maxCoeff();
}
}  // namespace

TEST_CASE("representation: a root walking a circle has constant yaw velocity and forward speed") {
  const Motion m = circle_walk(200);
  const MotionRepresentation r = MotionRepresentation::fit(m.skeleton, {&m});
  CHECK(r.root_joint() == 0);
  const std::vector<std::string> names = r.names();
  // Constant: yaw velocity, forward, lateral, tilt (constant lean); the arm's y and z are 0.
  // Varying: height and the arm's Z rotation.
  CHECK(names == std::vector<std::string>{"root.height", "Arm.rot.z"});
  CHECK(r.constants()[0] == doctest::Approx(2 * kPi / 4.0));      // rad/s
  // Speed along the circle is 2*pi*100/4 = 157.08 per second, all of it in one floor axis.
  const double speed = std::hypot(r.constants()[1], r.constants()[2]);
  CHECK(speed == doctest::Approx(2 * kPi * 100 / 4.0).epsilon(2e-4));  // chord vs arc: 1 - 1.6e-5
  const double smaller = std::min(std::abs(r.constants()[1]), std::abs(r.constants()[2]));
  CHECK(smaller < 1e-3 * speed);
  CHECK(r.constants()[4] == doctest::Approx(10 * kPi / 180));  // the lean, as tilt.x

  const FeatureClip clip = r.encode(m);
  CHECK(clip.frames.rows() == 200);
  CHECK(clip.start.yaw == doctest::Approx(kPi / 2));
  const Motion back = r.decode(clip, m.frame_time);
  CHECK(max_position_error(m, back) < 1e-6);
}

TEST_CASE("representation: JSON round trip keeps the layout and constants") {
  const Motion m = circle_walk(50);
  const MotionRepresentation r = MotionRepresentation::fit(m.skeleton, {&m});
  const nlohmann::json json = r;
  const MotionRepresentation again = json.get<MotionRepresentation>();
  CHECK(again.names() == r.names());
  CHECK(again.constants() == r.constants());
  CHECK(again.skeleton().joint(2).name == "Arm_End");
  CHECK(json["skeleton"]["joints"][1]["parent"] == 0);
  CHECK(json["skeleton"]["joints"][1]["offset"][0] == 10.0);
  nlohmann::json broken = json;
  broken["constants"].erase(0);
  CHECK_THROWS_WITH(broken.get<MotionRepresentation>(), doctest::Contains("'constants' has"));
}

TEST_CASE("normaliser: z-scores known data and restores it") {
  Eigen::MatrixXd x(4, 2);
  x << 1, 10, 2, 10, 3, 10, 4, 10;
  const Normaliser n = Normaliser::fit(x);
  CHECK(n.mean()[0] == doctest::Approx(2.5));
  CHECK(n.std_dev()[0] == doctest::Approx(std::sqrt(1.25)));
  CHECK(n.std_dev()[1] == 1.0);  // constant: left unscaled
  double frame[2] = {4, 11};
  n.normalise(frame);
  CHECK(frame[0] == doctest::Approx(1.5 / std::sqrt(1.25)));
  CHECK(frame[1] == doctest::Approx(1));
  n.denormalise(frame);
  CHECK(frame[0] == doctest::Approx(4));
  const Normaliser again = nlohmann::json(n).get<Normaliser>();
  CHECK(again.mean() == n.mean());
  CHECK(again.std_dev() == n.std_dev());
  CHECK_THROWS_WITH(nlohmann::json({{"mean", {1.0}}, {"std", {0.0}}}).get<Normaliser>(), doctest::Contains("std must be positive"));
}

TEST_CASE("resample: slerp halfway between two frames, and frame counts") {
  Motion m = circle_walk(3);
  m.frames.row(0).setZero();
  m.frames.row(1).setZero();
  m.frames(1, 3) = 90;  // yaw 90 degrees
  m.frames(1, 0) = 10;
  m.frames.row(2) = m.frames.row(1);
  const Motion half = resample(m, m.frame_time / 2);
  REQUIRE(half.frames.rows() == 5);
  CHECK(half.frames(1, 3) == doctest::Approx(45));
  CHECK(half.frames(1, 0) == doctest::Approx(5));
  CHECK(half.frames(2, 3) == doctest::Approx(90));
  // A rotation about a tilted axis: slerp stays on the great circle, unlike Euler lerp.
  Motion tilted = m;
  tilted.frames(1, 4) = 60;
  tilted.frames(1, 5) = 30;
  const Motion mid = resample(tilted, m.frame_time / 2);
  const Eigen::Quaterniond q0 = local_rotation(tilted.skeleton, 0, tilted.frames.row(0).data());
  const Eigen::Quaterniond q1 = local_rotation(tilted.skeleton, 0, tilted.frames.row(1).data());
  const Eigen::Quaterniond qm = local_rotation(mid.skeleton, 0, mid.frames.row(1).data());
  CHECK(qm.angularDistance(q0) == doctest::Approx(0.5 * q0.angularDistance(q1)));
  CHECK(qm.angularDistance(q1) == doctest::Approx(0.5 * q0.angularDistance(q1)));
  // 25 fps to 60 fps: 101 frames (4 s) become 241.
  const Motion walk = resample(circle_walk(101), 0.04);
  CHECK(walk.frames.rows() == 51);
  CHECK(resample(circle_walk(101), 1.0 / 120).frames.rows() == 241);
}

TEST_CASE("representation: the Bandai clip survives BVH -> representation -> BVH within 1 mm") {
  const std::string path = std::string(GROOVENET_SHARED_DATA_DIR) + "/bandai/dataset-1_dance-short_normal_001.bvh";
  const std::string text = read_text(path);
  if (text.empty()) {
    MESSAGE("skipped: " << path << " is not present (../shared/data holds the test data)");
    return;
  }
  const Motion m = parse_bvh(text, path);
  const MotionRepresentation r = MotionRepresentation::fit(m.skeleton, {&m});
  CHECK(m.skeleton.joint(std::size_t(r.root_joint())).name == "Hips");
  const FeatureClip clip = r.encode(m);
  MESSAGE("Bandai: " << r.full_dimension() << " full dimensions, " << r.dimension() << " kept");
  CHECK(r.dimension() < r.full_dimension());
  CHECK(clip.frames.allFinite());
  // Through the BVH text as well, as a model's output would go.
  const Motion back = parse_bvh(write_bvh(r.decode(clip, m.frame_time)), "decoded.bvh");
  const double error = max_position_error(m, back);
  MESSAGE("Bandai round trip: worst joint-position error " << error << " cm over 1901 frames");
  CHECK(error < 0.1);  // centimetres

  // Exp maps stay continuous frame to frame (no jumps of 2*pi).
  double largest_step = 0;
  for (Eigen::Index f = 1; f < clip.frames.rows(); ++f) {
    for (std::size_t k = 3; k < r.dimension(); ++k) {
      if (r.names()[k].find(".rot.") == std::string::npos) continue;
      largest_step = std::max(largest_step, std::abs(clip.frames(f, Eigen::Index(k)) - clip.frames(f - 1, Eigen::Index(k))));
    }
  }
  MESSAGE("Bandai: largest exp-map step between frames " << largest_step << " rad");
  CHECK(largest_step < 1.0);

  // 30 fps -> 60 fps -> 30 fps returns the original frames (even frames are the originals).
  const Motion up = resample(m, m.frame_time / 2);
  CHECK(up.frames.rows() == 2 * m.frames.rows() - 1);
  const Motion down = resample(up, m.frame_time);
  CHECK(down.frames.rows() == m.frames.rows());
  CHECK(max_position_error(m, down) < 1e-6);
}
