#include "motion/rotation.hpp"

#include "util/error.hpp"

#include <algorithm>
#include <cmath>

namespace groovenet::motion {
namespace {
constexpr double kPi = 3.14159265358979323846;
// Largest |r| a continuous exp-map sequence may reach before it returns to |r| <= pi.
constexpr double kBranchLimit = 1.5 * kPi;

int index(Axis axis) { return static_cast<int>(axis); }

// Nearest value to `target` among angle + 2*pi*k.
double unwrap_near(double angle, double target) {
  return angle + 2 * kPi * std::round((target - angle) / (2 * kPi));
}
}  // namespace

EulerOrder parse_euler_order(const std::string& text) {
  if (text.size() != 3) throw Error("Euler order '" + text + "': expected three axes such as ZXY");
  EulerOrder order{};
  bool seen[3] = {false, false, false};
  for (int i = 0; i < 3; ++i) {
    const char c = static_cast<char>(text[i] & ~0x20);  // upper case
    if (c < 'X' || c > 'Z') throw Error("Euler order '" + text + "': '" + text[i] + "' is not an axis");
    const int a = c - 'X';
    if (seen[a]) throw Error("Euler order '" + text + "': axis repeated (only the six Tait-Bryan orders are supported)");
    seen[a] = true;
    order[i] = static_cast<Axis>(a);
  }
  return order;
}

std::string to_string(const EulerOrder& order) {
  std::string text;
  for (Axis axis : order) text += static_cast<char>('X' + index(axis));
  return text;
}

Eigen::Quaterniond axis_rotation(Axis axis, double angle) {
  return Eigen::Quaterniond(Eigen::AngleAxisd(angle, Eigen::Vector3d::Unit(index(axis))));
}

Eigen::Quaterniond euler_to_quaternion(const Eigen::Vector3d& angles, const EulerOrder& order) {
  return axis_rotation(order[0], angles[0]) * axis_rotation(order[1], angles[1]) *
         axis_rotation(order[2], angles[2]);
}

Eigen::Vector3d quaternion_to_euler(const Eigen::Quaterniond& q, const EulerOrder& order) {
  // R = R_i(a) R_j(b) R_k(c). For a cyclic order (XYZ, YZX, ZXY) R(i,k) = sin b,
  // R(j,k) = -sin a cos b, R(k,k) = cos a cos b, R(i,j) = -cos b sin c, R(i,i) = cos b cos c;
  // an anti-cyclic order flips the sign of the off-diagonal terms.
  const Eigen::Matrix3d R = q.normalized().toRotationMatrix();
  const int i = index(order[0]), j = index(order[1]), k = index(order[2]);
  const double s = ((j - i + 3) % 3 == 1) ? 1.0 : -1.0;
  const double sin_b = std::clamp(s * R(i, k), -1.0, 1.0);
  const double cos_b = std::hypot(R(i, i), R(i, j));
  Eigen::Vector3d angles;
  angles[1] = std::atan2(sin_b, cos_b);
  if (cos_b > 1e-9) {
    angles[0] = std::atan2(-s * R(j, k), R(k, k));
    angles[2] = std::atan2(-s * R(i, j), R(i, i));
  } else {
    // Gimbal lock: only a0 +- a2 is defined; put it all in a0. With c = 0, R = R_i(a) R_j(b),
    // whose column j is (0, cos a, sin a) in the (i, j, k) frame up to the parity sign.
    angles[0] = std::atan2(s * R(k, j), R(j, j));
    angles[2] = 0;
  }
  return angles;
}

Eigen::Vector3d quaternion_to_euler_near(const Eigen::Quaterniond& q, const EulerOrder& order,
                                         const Eigen::Vector3d& previous) {
  const Eigen::Vector3d first = quaternion_to_euler(q, order);
  const Eigen::Vector3d second(first[0] + kPi, kPi - first[1], first[2] + kPi);
  Eigen::Vector3d best;
  double best_distance = 0;
  bool have = false;
  for (const Eigen::Vector3d& candidate : {first, second}) {
    Eigen::Vector3d near;
    for (int a = 0; a < 3; ++a) near[a] = unwrap_near(candidate[a], previous[a]);
    const double distance = (near - previous).squaredNorm();
    if (!have || distance < best_distance) {
      best = near;
      best_distance = distance;
      have = true;
    }
  }
  return best;
}

Eigen::Quaterniond exp_map_to_quaternion(const Eigen::Vector3d& r) {
  const double theta = r.norm();
  // sin(theta/2)/theta, with its Taylor series near 0 where the quotient loses precision.
  const double scale = theta < 1e-6 ? 0.5 - theta * theta / 48.0 : std::sin(0.5 * theta) / theta;
  return Eigen::Quaterniond(std::cos(0.5 * theta), scale * r.x(), scale * r.y(), scale * r.z());
}

Eigen::Vector3d quaternion_to_exp_map(const Eigen::Quaterniond& q_in) {
  Eigen::Quaterniond q = q_in.normalized();
  if (q.w() < 0) q.coeffs() = -q.coeffs();  // same rotation, angle in [0, pi]
  const double sin_half = q.vec().norm();
  if (sin_half < 1e-12) return 2.0 * q.vec();
  const double theta = 2.0 * std::atan2(sin_half, q.w());
  return (theta / sin_half) * q.vec();
}

Eigen::Vector3d exp_map_closest_to(const Eigen::Quaterniond& q, const Eigen::Vector3d& previous) {
  const Eigen::Vector3d r = quaternion_to_exp_map(q);
  const double theta = r.norm();
  if (theta < 1e-12) {
    // Identity: the family is 2*pi*k along any axis; pick the one along previous's direction.
    const double p = previous.norm();
    if (p < kPi || 2 * kPi > kBranchLimit) return r;
    return previous * (2 * kPi * std::round(p / (2 * kPi)) / p);
  }
  const Eigen::Vector3d axis = r / theta;
  // Members: (theta + 2*pi*k) * axis. The nearest to previous along the axis line...
  const double along = previous.dot(axis);
  const double k = std::round((along - theta) / (2 * kPi));
  const Eigen::Vector3d nearest = (theta + 2 * kPi * k) * axis;
  // ...unless it has wandered towards the singular shell |r| = 2*pi (a near-identity rotation
  // written as a 2*pi turn, after a glitch or a long excursion past pi): then back to the
  // canonical map. The jump this makes is rare and better than a sequence stuck near 2*pi.
  if (nearest.norm() > kBranchLimit) return r;
  return nearest;
}

}  // namespace groovenet::motion
