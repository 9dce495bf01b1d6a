#include "metrics/kinetic_features.hpp"
#include "metrics/motion_quality.hpp"

#include <doctest/doctest.h>

#include <cmath>
#include <limits>
#include <vector>

using namespace groovenet::metrics;

TEST_CASE("kinetic features of a joint gliding at constant velocity") {
  // 0.6 m/s along x and 0.2 m/s up: kinetic energies v^2, no acceleration.
  const double fps = 30;
  std::vector<float> xyz;
  for (int t = 0; t < 90; ++t) xyz.insert(xyz.end(), {float(0.6 * t / fps), float(1.0 + 0.2 * t / fps), 0.0f});
  const Eigen::VectorXd f = kinetic_features({xyz.data(), 90, 1, fps});
  REQUIRE(f.size() == 3);
  CHECK(f(0) == doctest::Approx(0.36).epsilon(1e-4));
  CHECK(f(1) == doctest::Approx(0.04).epsilon(1e-4));
  CHECK(f(2) == doctest::Approx(0.0).epsilon(1e-3));
}

TEST_CASE("frechet distance and diversity on known sets") {
  Eigen::MatrixXd a(4, 2);
  a << 0, 0, 1, 0, 0, 1, 1, 1;
  Eigen::MatrixXd b = a;
  b.col(0).array() += 3.0;  // same covariance, mean moved by 3
  CHECK(frechet_distance(a, a) == doctest::Approx(0.0).epsilon(1e-9));
  CHECK(frechet_distance(a, b) == doctest::Approx(9.0).epsilon(1e-9));
  Eigen::MatrixXd scaled = 2.0 * a;  // covariance 4x, mean doubled
  // |mu gap|^2 = 0.5, Tr(Sa + Sb - 2 sqrt(Sa Sb)) = Tr(Sa)(1 + 4 - 4) = 2/3
  CHECK(frechet_distance(a, scaled) == doctest::Approx(0.5 + 2.0 / 3.0).epsilon(1e-9));
  Eigen::MatrixXd triangle(3, 2);
  triangle << 0, 0, 3, 0, 0, 4;
  CHECK(diversity(triangle) == doctest::Approx((3.0 + 4.0 + 5.0) / 3.0));
  CHECK_THROWS_WITH(frechet_distance(a.topRows(1), b), "frechet distance: needs two sets of at least 2 rows with the same columns (got 1x2 and 4x2)");
}

TEST_CASE("feature normaliser uses the real set's statistics") {
  Eigen::MatrixXd real(3, 2);
  real << 1, 5, 2, 5, 3, 5;  // second feature constant: left unscaled
  const FeatureNormaliser normaliser(real);
  const Eigen::MatrixXd z = normaliser.apply(real);
  CHECK(z(0, 0) == doctest::Approx(-1.0));
  CHECK(z(2, 0) == doctest::Approx(1.0));
  CHECK(z(1, 1) == doctest::Approx(0.0));
}

TEST_CASE("foot skating: a sliding planted foot skates at its speed, a lifted one not at all") {
  const double fps = 25;
  std::vector<float> planted, lifted;
  for (int t = 0; t < 50; ++t) {
    planted.insert(planted.end(), {float(0.5 * t / fps), 0.0f, 0.0f});
    lifted.insert(lifted.end(), {float(0.5 * t / fps), t == 0 ? 0.0f : 0.3f, 0.0f});
  }
  CHECK(foot_skating({planted.data(), 50, 1, fps}, {0}) == doctest::Approx(0.5));
  // Only the first step starts on the floor, at mean height 0.15 m: no contact at all.
  CHECK(foot_skating({lifted.data(), 50, 1, fps}, {0}) == doctest::Approx(0.0));
}

TEST_CASE("jerk of x = t^3 is 6 m/s^3") {
  const double fps = 50;
  std::vector<float> xyz;
  for (int t = 0; t < 100; ++t) {
    const double s = t / fps;
    xyz.insert(xyz.end(), {float(s * s * s), 0.0f, 0.0f});
  }
  CHECK(mean_jerk({xyz.data(), 100, 1, fps}) == doctest::Approx(6.0).epsilon(0.02));
}

TEST_CASE("stability: NaN, out of range and freezing are each caught") {
  const double fps = 25;
  // Two joints: a root and a hand swinging around it.
  auto clip = [&](int frames, double amplitude) {
    std::vector<float> xyz;
    for (int t = 0; t < frames; ++t) {
      const double a = amplitude * std::sin(2 * 3.14159265358979 * t / 25.0);
      xyz.insert(xyz.end(), {0.0f, 1.0f, 0.0f, float(0.5 + a), 1.0f, 0.0f});
    }
    return xyz;
  };
  const auto real = clip(250, 0.2);
  const StabilityReference reference = stability_reference({{real.data(), 250, 2, fps}});
  CHECK(reference.median_energy > 0);
  CHECK(stability({real.data(), 250, 2, fps}, reference).stable());

  auto frozen = clip(250, 0.2);
  for (std::size_t i = 3 * 2 * 100; i < frozen.size(); ++i) frozen[i] = frozen[i % 6];  // still from frame 100
  const StabilityReport freeze = stability({frozen.data(), 250, 2, fps}, reference);
  CHECK(freeze.longest_freeze_s == doctest::Approx(150.0 / fps).epsilon(0.02));
  CHECK_FALSE(freeze.stable());

  auto far = clip(250, 0.2);
  for (std::size_t t = 0; t < 250; ++t) far[6 * t + 4] = 3.0f;  // hand 2 m above the root
  CHECK(stability({far.data(), 250, 2, fps}, reference).out_of_range_fraction == doctest::Approx(0.5));

  auto broken = clip(250, 0.2);
  broken[17] = std::numeric_limits<float>::quiet_NaN();
  CHECK_FALSE(stability({broken.data(), 250, 2, fps}, reference).finite);
}
