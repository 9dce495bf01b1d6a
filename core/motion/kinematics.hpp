#pragma once
// Forward kinematics: channel values of one frame -> each joint's local and global transform.
// Nothing here allocates: callers own the output arrays (sized joint_count()), so a generator can
// pose its avatar every frame.
#include "motion/skeleton.hpp"

#include <Eigen/Geometry>

#include <vector>

namespace groovenet::motion {

// A joint's rotation and translation relative to its parent, from one frame's channel values
// (angles in degrees, as BVH stores them).
Eigen::Quaterniond local_rotation(const Skeleton& skeleton, std::size_t joint, const double* frame);
Eigen::Vector3d local_translation(const Skeleton& skeleton, std::size_t joint, const double* frame);

// Writes one joint's rotation into its rotation channels (degrees), choosing angles near the
// values already in `frame` so sequences stay free of 360-degree jumps.
void set_local_rotation(const Skeleton& skeleton, std::size_t joint, const Eigen::Quaterniond& rotation,
                        double* frame);
void set_local_translation(const Skeleton& skeleton, std::size_t joint, const Eigen::Vector3d& translation,
                           double* frame);

// Global positions (3 x joint_count, in the file's unit) and optionally global rotations.
void forward_kinematics(const Skeleton& skeleton, const double* frame, Eigen::Ref<Eigen::Matrix3Xd> positions,
                        Eigen::Quaterniond* global_rotations = nullptr);

// All frames of a clip: a (3 * joint_count) x frame_count matrix, one column per frame.
Eigen::MatrixXd joint_positions(const Motion& motion);

}  // namespace groovenet::motion
