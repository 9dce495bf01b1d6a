#include "metrics/beat_alignment.hpp"
#include "metrics/periodicity.hpp"
#include "metrics/time_scaling.hpp"

#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>
#include <vector>

using namespace groovenet;
using namespace groovenet::metrics;

namespace {
constexpr double kPi = 3.14159265358979323846;

// Two joints: a still root, and a hand that swings along x with a period of period_s seconds.
std::vector<float> swinging_hand(std::size_t frames, double fps, double period_s) {
  std::vector<float> xyz(frames * 6, 0.0f);
  for (std::size_t t = 0; t < frames; ++t) xyz[t * 6 + 3] = float(0.3 * std::sin(2 * kPi * double(t) / fps / period_s));
  return xyz;
}
}  // namespace

TEST_CASE("time scaling: frame t is the motion at time t * factor, interpolated between frames") {
  // One joint whose x is 10 * frame, y is 1 and z is -frame: linear, so interpolation is exact.
  std::vector<float> xyz;
  for (int t = 0; t < 5; ++t) xyz.insert(xyz.end(), {10.0f * float(t), 1.0f, -float(t)});
  const JointPositions motion{xyz.data(), 5, 1, 25.0};

  const std::vector<float> faster = time_scaled_positions(motion, 1.5);  // times 0, 1.5, 3
  REQUIRE(faster.size() == 9);
  CHECK(faster[0] == doctest::Approx(0.0));
  CHECK(faster[3] == doctest::Approx(15.0));
  CHECK(faster[4] == doctest::Approx(1.0));
  CHECK(faster[5] == doctest::Approx(-1.5));
  CHECK(faster[6] == doctest::Approx(30.0));

  const std::vector<float> slower = time_scaled_positions(motion, 0.5);  // times 0, 0.5, ..., 4
  REQUIRE(slower.size() == 27);
  CHECK(slower[3 * 3] == doctest::Approx(15.0));
  CHECK(slower[3 * 8] == doctest::Approx(40.0));  // the last frame is kept

  const std::vector<float> same = time_scaled_positions(motion, 1.0);
  CHECK(same == xyz);

  // A curve: the cubic is exact on a parabola between interior frames, where a straight line
  // between frames 1 and 2 would give 2.5 at time 1.5.
  std::vector<float> parabola;
  for (int t = 0; t < 5; ++t) parabola.insert(parabola.end(), {float(t * t), 0.0f, 0.0f});
  const std::vector<float> curve = time_scaled_positions(JointPositions{parabola.data(), 5, 1, 25.0}, 1.5);
  CHECK(curve[3] == doctest::Approx(2.25));
}

TEST_CASE("time scaling keeps a fast swing's amplitude, which interpolating linearly would lower") {
  // A period of 0.3 s is 7.5 frames at 25 fps, as fast as the dances' shortest periods.
  const double fps = 25;
  const std::vector<float> xyz = swinging_hand(500, fps, 0.3);
  const std::vector<float> slower = time_scaled_positions(JointPositions{xyz.data(), 500, 2, fps}, 0.9);
  double peak = 0;
  for (std::size_t t = 0; t < slower.size() / 6; ++t) peak = std::max(peak, std::abs(double(slower[t * 6 + 3])));
  CHECK(peak == doctest::Approx(0.3).epsilon(0.02));
  // The linear interpolation of the same frames at the same times: its peak is well under 0.3.
  double linear_peak = 0;
  for (std::size_t t = 0; t < slower.size() / 6; ++t) {
    const double time = double(t) * 0.9;
    const std::size_t i = std::min<std::size_t>(std::size_t(time), 498);
    const double w = time - double(i);
    linear_peak = std::max(linear_peak, std::abs((1 - w) * xyz[i * 6 + 3] + w * xyz[(i + 1) * 6 + 3]));
  }
  CHECK(linear_peak < 0.29);
}

TEST_CASE("time scaling: a swing played 10% faster has its period divided by 1.1") {
  const double fps = 25;
  const std::vector<float> xyz = swinging_hand(3000, fps, 0.96);
  const JointPositions motion{xyz.data(), 3000, 2, fps};
  const double unchanged = dominant_period(kinematic_envelope(motion), fps, 0.25, 3.0).period_s;
  CHECK(unchanged == doctest::Approx(0.48).epsilon(0.01));  // the speed peaks twice per swing

  for (const double factor : {1.1, 0.9}) {
    CAPTURE(factor);
    const std::vector<float> scaled = time_scaled_positions(motion, factor);
    CHECK(scaled.size() / 6 == std::size_t(std::floor(2999 / factor)) + 1);
    const JointPositions view{scaled.data(), scaled.size() / 6, 2, fps};
    CHECK(dominant_period(kinematic_envelope(view), fps, 0.25, 3.0).period_s == doctest::Approx(unchanged / factor).epsilon(0.01));
  }
}

TEST_CASE("time scaling refuses a factor out of range and a motion of one frame") {
  const std::vector<float> xyz(6, 0.0f);
  CHECK_THROWS_AS(time_scaled_positions(JointPositions{xyz.data(), 2, 1, 25.0}, 0.05), Error);
  CHECK_THROWS_AS(time_scaled_positions(JointPositions{xyz.data(), 2, 1, 25.0}, std::nan("")), Error);
  CHECK_THROWS_AS(time_scaled_positions(JointPositions{xyz.data(), 1, 2, 25.0}, 1.1), Error);
}

TEST_CASE("time scaling any frames: descriptor rows read at the changed times, the caller named in its errors") {
  // Two values per frame: 2t and 5 - t, linear, so the cubic is exact.
  std::vector<float> rows;
  for (int t = 0; t < 7; ++t) rows.insert(rows.end(), {2.0f * float(t), 5.0f - float(t)});
  const std::vector<float> faster = time_scaled_frames(rows.data(), 7, 2, 1.25);  // times 0, 1.25, ..., 5
  REQUIRE(faster.size() == 5 * 2);
  CHECK(faster[2] == doctest::Approx(2.5));
  CHECK(faster[3] == doctest::Approx(3.75));
  CHECK(faster[8] == doctest::Approx(10.0));
  CHECK(faster[9] == doctest::Approx(0.0));
  CHECK_THROWS_WITH(time_scaled_frames(rows.data(), 1, 2, 1.1, "exact tempo change"), "exact tempo change: needs at least 2 frames, got 1");
  CHECK_THROWS_WITH(time_scaled_frames(rows.data(), 7, 2, 20.0, "exact tempo change"),
                    "exact tempo change: factor 20.000000 is outside [1/16, 16]");
}
