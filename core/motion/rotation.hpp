#pragma once
// Rotation conversions used by BVH files and by the paper's motion representation:
// Euler angles in any of the six Tait-Bryan orders <-> unit quaternion <-> exponential map.
//
// Conventions (those of BVH): an order lists the axes as the channels appear, e.g. ZXY, and the
// rotation is R = R_first(a0) * R_second(a1) * R_third(a2), column vectors, angles in radians.
// Exponential maps follow Grassia (1998): r = theta * axis. Every rotation has a whole family
// of exp maps r_k = (theta + 2*pi*k) * axis; the canonical one has |r| <= pi, and
// exp_map_closest_to() picks the member nearest a previous frame's value so that a sequence
// stays continuous where the rotation passes through pi.
#include <Eigen/Geometry>

#include <array>
#include <string>

namespace groovenet::motion {

enum class Axis { x = 0, y = 1, z = 2 };
using EulerOrder = std::array<Axis, 3>;

// "ZXY" <-> {z, x, y}; throws groovenet::Error for anything that is not a permutation of XYZ.
EulerOrder parse_euler_order(const std::string& text);
std::string to_string(const EulerOrder& order);

Eigen::Quaterniond axis_rotation(Axis axis, double angle);
Eigen::Quaterniond euler_to_quaternion(const Eigen::Vector3d& angles, const EulerOrder& order);

// Angles (in the listed order) with the middle angle in [-pi/2, pi/2]. At gimbal lock the last
// angle is set to 0.
Eigen::Vector3d quaternion_to_euler(const Eigen::Quaterniond& q, const EulerOrder& order);

// Same decomposition, then each angle moved by a multiple of 2*pi (and the equivalent solution
// (a0 + pi, pi - a1, a2 + pi) considered) to lie as close as possible to `previous`: a
// sequence of frames written this way has no 360-degree jumps.
Eigen::Vector3d quaternion_to_euler_near(const Eigen::Quaterniond& q, const EulerOrder& order,
                                         const Eigen::Vector3d& previous);

Eigen::Quaterniond exp_map_to_quaternion(const Eigen::Vector3d& r);
// The canonical exp map, |r| <= pi.
Eigen::Vector3d quaternion_to_exp_map(const Eigen::Quaterniond& q);
// Grassia's reparameterisation for sequences: the member of q's exp-map family nearest previous,
// as long as its length stays below 1.5*pi (away from the singular shell at 2*pi); beyond that,
// the canonical map.
Eigen::Vector3d exp_map_closest_to(const Eigen::Quaterniond& q, const Eigen::Vector3d& previous);

}  // namespace groovenet::motion
