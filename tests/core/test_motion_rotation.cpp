#include "motion/rotation.hpp"
#include "util/error.hpp"

#include <doctest/doctest.h>

#include <cmath>
#include <random>

using namespace groovenet::motion;

namespace {
constexpr double kPi = 3.14159265358979323846;

// Uniform in [lo, hi) from raw mt19937 bits, identical natively and in WASM.
double uniform(std::mt19937& rng, double lo, double hi) { return lo + (hi - lo) * (rng() / 4294967296.0); }

double rotation_distance(const Eigen::Quaterniond& a, const Eigen::Quaterniond& b) {
  return a.angularDistance(b);
}
}  // namespace

TEST_CASE("rotation: Euler orders parse and print") {
  CHECK(to_string(parse_euler_order("ZXY")) == "ZXY");
  CHECK(to_string(parse_euler_order("xyz")) == "XYZ");
  CHECK_THROWS_WITH(parse_euler_order("XXY"), doctest::Contains("axis repeated"));
  CHECK_THROWS_WITH(parse_euler_order("XY"), doctest::Contains("three axes"));
}

TEST_CASE("rotation: known Euler angles give known rotations") {
  // ZXY with (90, 0, 0) degrees: a quarter turn about Z maps X to Y.
  const Eigen::Quaterniond q = euler_to_quaternion({kPi / 2, 0, 0}, parse_euler_order("ZXY"));
  const Eigen::Vector3d x = q * Eigen::Vector3d::UnitX();
  CHECK(x.x() == doctest::Approx(0).epsilon(1e-12));
  CHECK(x.y() == doctest::Approx(1));
  // XYZ (90, 90, 0): R = Rx(90) Ry(90); Ry maps Z to X, then Rx leaves X: Z -> X.
  const Eigen::Quaterniond r = euler_to_quaternion({kPi / 2, kPi / 2, 0}, parse_euler_order("XYZ"));
  const Eigen::Vector3d z = r * Eigen::Vector3d::UnitZ();
  CHECK(z.x() == doctest::Approx(1));
  CHECK(std::abs(z.y()) < 1e-12);
  CHECK(std::abs(z.z()) < 1e-12);
  // Order matters: with XYZ (90, 90, 0) the X axis goes to Rx(Ry X) = Rx(-Z) = Y.
  const Eigen::Vector3d xr = r * Eigen::Vector3d::UnitX();
  CHECK(xr.y() == doctest::Approx(1));
}

TEST_CASE("rotation: Euler -> quaternion -> Euler is exact in all six orders") {
  std::mt19937 rng(7);
  for (const char* name : {"XYZ", "XZY", "YXZ", "YZX", "ZXY", "ZYX"}) {
    const EulerOrder order = parse_euler_order(name);
    for (int trial = 0; trial < 200; ++trial) {
      const Eigen::Vector3d angles(uniform(rng, -kPi, kPi), uniform(rng, -1.5, 1.5), uniform(rng, -kPi, kPi));
      const Eigen::Vector3d back = quaternion_to_euler(euler_to_quaternion(angles, order), order);
      CAPTURE(name);
      CHECK((back - angles).norm() < 1e-9);
    }
    // Gimbal lock: the rotation survives even though the angles are not unique.
    const Eigen::Vector3d locked(0.3, kPi / 2, 0.2);
    const Eigen::Quaterniond q = euler_to_quaternion(locked, order);
    CHECK(rotation_distance(euler_to_quaternion(quaternion_to_euler(q, order), order), q) < 1e-6);
  }
}

TEST_CASE("rotation: Euler near a previous frame unwraps 360-degree jumps") {
  const EulerOrder order = parse_euler_order("ZXY");
  const Eigen::Vector3d previous(kPi - 0.01, 0.2, -0.3);
  const Eigen::Vector3d next_angles(-kPi + 0.01, 0.2, -0.3);  // 0.02 rad further on, wrapped
  const Eigen::Vector3d near = quaternion_to_euler_near(euler_to_quaternion(next_angles, order), order, previous);
  CHECK(near[0] == doctest::Approx(kPi + 0.01));
  CHECK(near[1] == doctest::Approx(0.2));
}

TEST_CASE("rotation: exp map <-> quaternion, known values and round trips") {
  // A quarter turn about Y is the exp map (0, pi/2, 0).
  const Eigen::Vector3d r = quaternion_to_exp_map(Eigen::Quaterniond(Eigen::AngleAxisd(kPi / 2, Eigen::Vector3d::UnitY())));
  CHECK(r.x() == doctest::Approx(0));
  CHECK(r.y() == doctest::Approx(kPi / 2));
  CHECK(r.z() == doctest::Approx(0));
  // The quaternion's sign does not matter, and |r| <= pi.
  const Eigen::Quaterniond big(Eigen::AngleAxisd(3.0, Eigen::Vector3d(1, 2, 2).normalized()));
  Eigen::Quaterniond negated = big;
  negated.coeffs() = -negated.coeffs();
  CHECK((quaternion_to_exp_map(big) - quaternion_to_exp_map(negated)).norm() < 1e-12);
  CHECK(quaternion_to_exp_map(big).norm() == doctest::Approx(3.0));
  // Tiny rotations keep their precision.
  const Eigen::Vector3d tiny(1e-9, -2e-9, 3e-9);
  CHECK((quaternion_to_exp_map(exp_map_to_quaternion(tiny)) - tiny).norm() < 1e-20);
  std::mt19937 rng(11);
  for (int trial = 0; trial < 500; ++trial) {
    const Eigen::Vector3d v(uniform(rng, -1.8, 1.8), uniform(rng, -1.8, 1.8), uniform(rng, -1.8, 1.8));
    if (v.norm() >= kPi) continue;
    CHECK((quaternion_to_exp_map(exp_map_to_quaternion(v)) - v).norm() < 1e-12);
  }
}

TEST_CASE("rotation: Grassia's reparameterisation keeps a sequence through pi continuous") {
  // Rotate steadily about one axis from 170 to 190 degrees: the canonical map flips from
  // +pi to -pi, the sequence version keeps going past pi.
  const Eigen::Vector3d axis = Eigen::Vector3d(0.2, 1, -0.4).normalized();
  Eigen::Vector3d previous = quaternion_to_exp_map(Eigen::Quaterniond(Eigen::AngleAxisd(170 * kPi / 180, axis)));
  double largest_step = 0;
  bool canonical_jumped = false;
  Eigen::Vector3d canonical_previous = previous;
  for (int degrees = 171; degrees <= 190; ++degrees) {
    const Eigen::Quaterniond q(Eigen::AngleAxisd(degrees * kPi / 180, axis));
    const Eigen::Vector3d r = exp_map_closest_to(q, previous);
    largest_step = std::max(largest_step, (r - previous).norm());
    const Eigen::Vector3d canonical = quaternion_to_exp_map(q);
    if ((canonical - canonical_previous).norm() > 1) canonical_jumped = true;
    CHECK(exp_map_to_quaternion(r).angularDistance(q) < 1e-12);
    previous = r;
    canonical_previous = canonical;
  }
  CHECK(canonical_jumped);
  CHECK(largest_step == doctest::Approx(kPi / 180).epsilon(1e-9));
  CHECK(previous.norm() == doctest::Approx(190 * kPi / 180));
}

TEST_CASE("rotation: a sequence never settles near the singular 2*pi shell") {
  // Previous frame at 1.6*pi about X; the rotation it stands for is -0.4*pi about X. The nearest
  // member (1.6*pi) is past the 1.5*pi limit, so the canonical map comes back.
  const Eigen::Vector3d previous(1.6 * kPi, 0, 0);
  const Eigen::Vector3d r = exp_map_closest_to(exp_map_to_quaternion(previous), previous);
  CHECK(r.x() == doctest::Approx(-0.4 * kPi));
  // At 1.4*pi the sequence keeps its branch.
  const Eigen::Vector3d kept(1.4 * kPi, 0, 0);
  CHECK(exp_map_closest_to(exp_map_to_quaternion(kept), kept).x() == doctest::Approx(1.4 * kPi));
}
