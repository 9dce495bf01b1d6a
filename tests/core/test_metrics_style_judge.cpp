#include "metrics/style_judge.hpp"

#include <doctest/doctest.h>

#include <cmath>
#include <functional>
#include <optional>
#include <string>
#include <vector>

using namespace groovenet::metrics;

namespace {
// Six joints: pelvis, head, two hands, two feet.
const BodyParts kParts{0, {1}, {2, 3}, {4, 5}};
const double kPi = 3.14159265358979323846;

struct Pose {
  double x[6], y[6], z[6];
};

// The standing pose the synthetic dancers move about.
Pose standing(double hand_reach) {
  return {{0, 0, hand_reach, -hand_reach, 0.15, -0.15}, {1.0, 1.7, 1.3, 1.3, 0.1, 0.1}, {0, 0, 0, 0, 0, 0}};
}

std::vector<float> frames_of(std::size_t frames, double fps, const std::function<Pose(double)>& pose_at) {
  std::vector<float> xyz;
  for (std::size_t t = 0; t < frames; ++t) {
    const Pose p = pose_at(double(t) / fps);
    for (int j = 0; j < 6; ++j) xyz.insert(xyz.end(), {float(p.x[j]), float(p.y[j]), float(p.z[j])});
  }
  return xyz;
}

// Slow wide sway: the whole body sways sideways over a 2-s period, arms held wide.
std::vector<float> sway(std::size_t frames, double fps, double variation) {
  return frames_of(frames, fps, [&](double t) {
    Pose p = standing(0.7 + 0.05 * variation);
    const double dx = (0.12 + 0.02 * variation) * std::sin(2 * kPi * t / (2.0 + 0.1 * variation));
    for (double& x : p.x) x += dx;
    return p;
  });
}

// Fast small steps: the feet step in turn every 0.5 s and the pelvis bobs, arms held close.
std::vector<float> steps(std::size_t frames, double fps, double variation) {
  return frames_of(frames, fps, [&](double t) {
    Pose p = standing(0.25 + 0.02 * variation);
    const double w = 2 * kPi * t / (0.5 + 0.02 * variation);
    p.z[4] += 0.08 * std::sin(w);
    p.z[5] -= 0.08 * std::sin(w);
    p.y[4] += 0.03 * std::max(0.0, std::sin(w));
    p.y[5] += 0.03 * std::max(0.0, -std::sin(w));
    for (int j = 0; j < 4; ++j) p.y[j] += 0.02 * std::sin(2 * w);
    return p;
  });
}

std::vector<StyleExample> clips_of(const std::string& style, const std::string& take, const std::vector<float>& xyz, double fps) {
  std::vector<StyleExample> out;
  const JointPositions whole{xyz.data(), xyz.size() / 18, 6, fps};
  for (const JointPositions& w : style_windows(whole, 8.0, 2.0)) out.push_back({style, take, style_features(w, kParts)});
  return out;
}
}  // namespace

TEST_CASE("style features of a body bobbing up and down have their known values") {
  // Every joint moves y = y0 + 0.1 sin(pi t): speed 0.1 pi |cos|, mean 0.2 m/s; acceleration
  // mean 0.1 pi^2 (2/pi).
  const double fps = 50;
  const std::vector<float> xyz = frames_of(500, fps, [](double t) {
    Pose p = standing(0.5);
    for (double& y : p.y) y += 0.1 * std::sin(kPi * t);
    return p;
  });
  const Eigen::VectorXd f = style_features({xyz.data(), 500, 6, fps}, kParts);
  REQUIRE(f.size() == kStyleFeatureCount);
  for (int speed : {kBodySpeed, kHandSpeed, kFootSpeed, kHeadSpeed, kPelvisRise}) CHECK(f(speed) == doctest::Approx(0.2).epsilon(0.01));
  CHECK(f(kFloorSpeed) == doctest::Approx(0.0));
  // The joints' RMS distance from their centroid: sqrt(2.79333 / 6) in this pose.
  CHECK(f(kExtent) == doctest::Approx(0.68232).epsilon(1e-4));
  CHECK(f(kHandHeight) == doctest::Approx(0.3).epsilon(1e-5));
  CHECK(f(kAcceleration) == doctest::Approx(0.2 * kPi).epsilon(0.01));
  CHECK(std::string(style_feature_name(kAcceleration)) == "acceleration (m/s²)");
  CHECK_THROWS_WITH(style_feature_name(kStyleFeatureCount), "style features: no feature 9");
}

TEST_CASE("style features refuse a clip too short or a part that is not the clip's") {
  const std::vector<float> xyz(2 * 18, 0.0f);
  CHECK_THROWS_WITH(style_features({xyz.data(), 2, 6, 25}, kParts),
                    "style features: needs at least 3 frames of joint positions at a positive frame rate (got 2 frames, 6 joints, 25.000000 fps)");
  const std::vector<float> longer(10 * 18, 0.0f);
  CHECK_THROWS_WITH(style_features({longer.data(), 10, 6, 25}, BodyParts{0, {1}, {2, 9}, {4, 5}}),
                    "style features: joint 9 of the hands is not one of the clip's 6");
  CHECK_THROWS_WITH(style_features({longer.data(), 10, 6, 25}, BodyParts{0, {}, {2, 3}, {4, 5}}), "style features: the body's head has no joints");
}

TEST_CASE("style windows cut whole windows every hop") {
  const std::vector<float> xyz(250 * 18, 0.0f);
  const std::vector<JointPositions> w = style_windows({xyz.data(), 250, 6, 25}, 8.0, 1.0);
  REQUIRE(w.size() == 3);  // starts at 0, 1 and 2 s; the next would end past 10 s
  CHECK(w[2].xyz == xyz.data() + 3 * 50 * 6);
  CHECK(w[2].frames == 200);
  CHECK(style_windows({xyz.data(), 150, 6, 25}, 8.0, 1.0).empty());
}

TEST_CASE("the style judge tells slow wide sway from fast small steps") {
  const double fps = 25;
  std::vector<StyleExample> references;
  for (int k = 0; k < 3; ++k) {
    for (const StyleExample& e : clips_of("S", "sway" + std::to_string(k), sway(750, fps, k), fps)) references.push_back(e);
    for (const StyleExample& e : clips_of("F", "steps" + std::to_string(k), steps(750, fps, k), fps)) references.push_back(e);
  }
  const StyleJudge judge(references, 5);
  CHECK(judge.styles() == std::vector<std::string>{"F", "S"});
  const std::vector<float> new_sway = sway(250, fps, 1.5), new_steps = steps(250, fps, 1.5);
  const Eigen::VectorXd a = style_features({new_sway.data(), 250, 6, fps}, kParts);
  const Eigen::VectorXd b = style_features({new_steps.data(), 250, 6, fps}, kParts);
  CHECK(judge.judge(a).style == "S");
  CHECK(judge.judge(b).style == "F");
  CHECK(judge.judge(a).confidence == doctest::Approx(1.0));
  // The sway's feet move slower, its pose is wider.
  CHECK(a(kFootSpeed) < b(kFootSpeed));
  CHECK(a(kExtent) > b(kExtent));
}

TEST_CASE("the style judge's vote weighs every style alike, however many takes it has") {
  // Style A: ten takes of one clip each near 1.0; style B: one take of two clips at 1.2. Of the
  // five nearest to 1.19, three are A's and two B's: counted, A wins; weighted, each A clip
  // casts 1/10 and each B clip 1/2, and B wins.
  std::vector<StyleExample> references;
  for (int k = 0; k < 10; ++k) references.push_back({"A", "a" + std::to_string(k), Eigen::VectorXd::Constant(1, 1.0 + 0.01 * k)});
  for (int k = 0; k < 2; ++k) references.push_back({"B", "b", Eigen::VectorXd::Constant(1, 1.2)});
  const StyleJudge judge(references, 5);
  const StyleVerdict v = judge.judge(Eigen::VectorXd::Constant(1, 1.19));
  CHECK(v.style == "B");
  CHECK(v.confidence == doctest::Approx(1.0 / 1.3));
  CHECK_THROWS_WITH(StyleJudge(references, 0), "style judge: k must be at least 1, got 0");
  CHECK_THROWS_WITH(StyleJudge({}, 3), "style judge: needs at least one reference clip");
  CHECK_THROWS_WITH(judge.judge(Eigen::VectorXd::Zero(2)), "style judge: a clip has 2 features, the references 1");
}

TEST_CASE("leave-one-take-out cross-validation on synthetic styles, with a style of one take") {
  const double fps = 25;
  std::vector<StyleExample> clips;
  for (int k = 0; k < 3; ++k) {
    for (const StyleExample& e : clips_of("S", "sway" + std::to_string(k), sway(500, fps, k), fps)) clips.push_back(e);
    for (const StyleExample& e : clips_of("F", "steps" + std::to_string(k), steps(500, fps, k), fps)) clips.push_back(e);
  }
  // A third style danced in one take only: held out, no reference of it is left.
  for (const StyleExample& e : clips_of("X", "lone", sway(500, fps, 8), fps)) clips.push_back(e);
  const StyleCrossValidation cv = leave_one_take_out(clips, 3);
  CHECK(cv.styles == std::vector<std::string>{"F", "S", "X"});
  CHECK(cv.takes == 7);
  CHECK(cv.takes_correct == 6);
  CHECK(cv.clips == 7 * 7);  // 20-s takes: windows of 8 s starting every 2 s, up to 12 s
  CHECK(cv.clips_correct == 6 * 7);
  CHECK(cv.takes_without_reference == std::vector<std::string>{"lone"});
  REQUIRE(cv.per_style.size() == 3);
  CHECK(cv.per_style[1].takes_correct == 3);
  CHECK(cv.per_style[2].clips_correct == 0);
  CHECK(cv.per_style[2].judged_as == std::vector<int>{0, 7, 0});  // the lone sway is judged sway

  // The held-out form: the steps and sway of new takes against the first three of each.
  std::vector<StyleExample> references(clips.begin(), clips.begin() + 6 * 7), held_out;
  for (const StyleExample& e : clips_of("F", "new steps", steps(500, fps, 4), fps)) held_out.push_back(e);
  const StyleCrossValidation v = judge_held_out(references, held_out, 3);
  CHECK(v.takes == 1);
  CHECK(v.takes_correct == 1);
  CHECK(v.clips_correct == 7);
}

TEST_CASE("majority style: the most frequent label, ties to the first in order") {
  CHECK(majority_style({"W", "C", "W"}) == "W");
  CHECK(majority_style({"W", "C"}) == "C");
  CHECK(majority_style({}).empty());
}

TEST_CASE("style switch time: seconds after the join from which the second style holds") {
  std::vector<double> ends;
  for (int t = 1; t <= 20; ++t) ends.push_back(t);
  const auto labels = [](std::vector<std::pair<int, std::string>> runs) {
    std::vector<std::string> out;
    for (const auto& [count, style] : runs) out.insert(out.end(), std::size_t(count), style);
    return out;
  };
  // Windows ending at 1..20 s, the join at 10 s.
  CHECK(style_switch_seconds(ends, labels({{13, "W"}, {7, "C"}}), 10, "C") == std::optional<double>(4.0));
  // A flicker of C at 12 s that gives way again does not count: C holds from 15 s.
  CHECK(style_switch_seconds(ends, labels({{11, "W"}, {1, "C"}, {2, "W"}, {6, "C"}}), 10, "C") == std::optional<double>(5.0));
  // C from 14 s to 16 s, then W again to the end: never.
  CHECK_FALSE(style_switch_seconds(ends, labels({{13, "W"}, {3, "C"}, {4, "W"}}), 10, "C").has_value());
  // C from 11 s on with lone windows judged W among them: the switch stands at 1 s.
  CHECK(style_switch_seconds(ends, labels({{10, "W"}, {2, "C"}, {1, "W"}, {2, "C"}, {1, "W"}, {4, "C"}}), 10, "C") ==
        std::optional<double>(1.0));
  CHECK_FALSE(style_switch_seconds(ends, labels({{20, "W"}}), 10, "C").has_value());
  // Judged C before the join already: no switch, whatever follows.
  CHECK_FALSE(style_switch_seconds(ends, labels({{20, "C"}}), 10, "C").has_value());
  // Judged C in a few windows before the join, but W in most: it holds from the first after it.
  CHECK(style_switch_seconds(ends, labels({{3, "C"}, {7, "W"}, {10, "C"}}), 10, "C") == std::optional<double>(1.0));
  CHECK_THROWS_WITH(style_switch_seconds(ends, labels({{3, "C"}}), 10, "C"), "style switch: 20 window times for 3 labels");
}
