#include "dance/context_normaliser.hpp"

#include <doctest/doctest.h>

#include <cmath>
#include <vector>

using groovenet::dance::ContextNormaliser;

TEST_CASE("fixed context statistics z-score and clip each frame") {
  ContextNormaliser fixed(Eigen::Vector2f(1.0f, -2.0f), Eigen::Vector2f(2.0f, 0.5f), 0.0);
  CHECK_FALSE(fixed.running());
  const float raw[2] = {5.0f, -2.25f};
  float z[2];
  fixed.apply(raw, z, 5.0f);
  CHECK(z[0] == doctest::Approx(2.0f));
  CHECK(z[1] == doctest::Approx(-0.5f));
  const float far[2] = {100.0f, std::nanf("")};
  fixed.apply(far, z, 5.0f);
  CHECK(z[0] == 5.0f);  // clipped
  CHECK(z[1] == 0.0f);  // a NaN reads as the mean
}

TEST_CASE("running context statistics forget a song's level and keep its changes") {
  // Training statistics: mean 0, std 1. A song sits at 10 with a +-1 square wave on it.
  const double tau = 50;  // frames
  ContextNormaliser running(Eigen::VectorXf::Zero(1), Eigen::VectorXf::Ones(1), tau);
  CHECK(running.running());
  float z = 0;
  std::vector<float> late;
  for (int t = 0; t < 2000; ++t) {
    const float x = 10.0f + ((t / 10) % 2 ? 1.0f : -1.0f);
    running.apply(&x, &z, 5.0f);
    if (t == 0) CHECK(z == 5.0f);  // at first the song is far above the training mean
    if (t >= 1800) late.push_back(z);
  }
  // After many time constants the level is gone and the square wave reads as about +-1 std.
  double mean = 0, amplitude = 0;
  for (float v : late) mean += v, amplitude += std::abs(v);
  mean /= double(late.size());
  amplitude /= double(late.size());
  CHECK(mean == doctest::Approx(0.0).epsilon(0.15).scale(1.0));
  CHECK(amplitude == doctest::Approx(1.0).epsilon(0.15));
  // reset() starts the next song from the training statistics again.
  running.reset();
  const float x = 10.0f;
  running.apply(&x, &z, 5.0f);
  CHECK(z == 5.0f);
}

TEST_CASE("a silent passage cannot make the first sound after it explode") {
  ContextNormaliser running(Eigen::VectorXf::Zero(1), Eigen::VectorXf::Ones(1), 25);
  float z = 0;
  const float silence = 0.0f, sound = 1.0f;
  for (int t = 0; t < 5000; ++t) running.apply(&silence, &z, 100.0f);
  running.apply(&sound, &z, 100.0f);
  CHECK(z <= 4.0f + 1e-4f);  // the deviation floor is a quarter of the training std
}
