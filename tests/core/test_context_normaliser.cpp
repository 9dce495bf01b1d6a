#include "dance/context_normaliser.hpp"

#include <doctest/doctest.h>

#include <cmath>
#include <vector>

using groovenet::dance::ContextNormaliser;

TEST_CASE("fixed context statistics z-score and clip each frame") {
  ContextNormaliser fixed(Eigen::Vector2f(1.0f, -2.0f), Eigen::Vector2f(2.0f, 0.5f));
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
