#include "metrics/motion_quality.hpp"

#include "util/median.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace groovenet::metrics {

double foot_skating(const JointPositions& positions, const std::vector<std::size_t>& foot_joints, double contact_height_m) {
  positions.require(2, "foot skating");
  if (foot_joints.empty()) throw Error("foot skating: no foot joints given");
  double floor = std::numeric_limits<double>::infinity();
  for (std::size_t t = 0; t < positions.frames; ++t)
    for (std::size_t foot : foot_joints) floor = std::min(floor, positions.at(t, foot).y());
  double sum = 0;
  for (std::size_t t = 0; t + 1 < positions.frames; ++t) {
    for (std::size_t foot : foot_joints) {
      const Eigen::Vector3d a = positions.at(t, foot), b = positions.at(t + 1, foot);
      const double height = 0.5 * (a.y() + b.y()) - floor;
      if (height >= contact_height_m) continue;
      const double weight = std::clamp(2.0 - std::pow(2.0, height / contact_height_m), 0.0, 1.0);
      const double speed = std::hypot(b.x() - a.x(), b.z() - a.z()) * positions.fps;
      sum += weight * speed;
    }
  }
  return sum / double((positions.frames - 1) * foot_joints.size());
}

double mean_jerk(const JointPositions& positions) {
  positions.require(4, "jerk");
  const double fps3 = positions.fps * positions.fps * positions.fps;
  double sum = 0;
  for (std::size_t t = 0; t + 3 < positions.frames; ++t) {
    for (std::size_t j = 0; j < positions.joints; ++j) {
      const Eigen::Vector3d third = positions.at(t + 3, j) - 3 * positions.at(t + 2, j) + 3 * positions.at(t + 1, j) - positions.at(t, j);
      sum += third.norm() * fps3;
    }
  }
  return sum / double((positions.frames - 3) * positions.joints);
}

std::vector<double> motion_energy(const JointPositions& positions) {
  positions.require(2, "motion energy");
  std::vector<double> energy(positions.frames - 1, 0.0);
  for (std::size_t t = 0; t + 1 < positions.frames; ++t) {
    for (std::size_t j = 0; j < positions.joints; ++j) energy[t] += (positions.at(t + 1, j) - positions.at(t, j)).norm();
    energy[t] *= positions.fps / double(positions.joints);
  }
  return energy;
}

StabilityReference stability_reference(const std::vector<JointPositions>& real_clips, std::size_t root_joint) {
  StabilityReference reference;
  reference.root_joint = root_joint;
  std::vector<double> energies;
  for (int axis = 0; axis < 3; ++axis) {
    reference.min_relative[axis] = std::numeric_limits<double>::infinity();
    reference.max_relative[axis] = -std::numeric_limits<double>::infinity();
  }
  for (const JointPositions& clip : real_clips) {
    const std::vector<double> energy = motion_energy(clip);
    energies.insert(energies.end(), energy.begin(), energy.end());
    for (std::size_t t = 0; t < clip.frames; ++t) {
      const Eigen::Vector3d root = clip.at(t, root_joint);
      for (std::size_t j = 0; j < clip.joints; ++j) {
        const Eigen::Vector3d relative = clip.at(t, j) - root;
        for (int axis = 0; axis < 3; ++axis) {
          reference.min_relative[axis] = std::min(reference.min_relative[axis], relative[axis]);
          reference.max_relative[axis] = std::max(reference.max_relative[axis], relative[axis]);
        }
      }
    }
  }
  if (energies.empty()) throw Error("stability reference: no real clips");
  reference.median_energy = upper_median(std::move(energies));
  return reference;
}

StabilityReport stability(const JointPositions& positions, const StabilityReference& reference) {
  StabilityReport report;
  const std::size_t values = 3 * positions.frames * positions.joints;
  for (std::size_t i = 0; i < values; ++i) {
    if (!std::isfinite(positions.xyz[i])) {
      report.finite = false;
      return report;
    }
  }
  std::size_t outside = 0;
  for (std::size_t t = 0; t < positions.frames; ++t) {
    const Eigen::Vector3d root = positions.at(t, reference.root_joint);
    for (std::size_t j = 0; j < positions.joints; ++j) {
      const Eigen::Vector3d relative = positions.at(t, j) - root;
      for (int axis = 0; axis < 3; ++axis) {
        if (relative[axis] < reference.min_relative[axis] - reference.margin_m ||
            relative[axis] > reference.max_relative[axis] + reference.margin_m) {
          ++outside;
          break;
        }
      }
    }
  }
  report.out_of_range_fraction = double(outside) / double(positions.frames * positions.joints);
  if (positions.frames >= 2) {
    const double threshold = reference.freeze_fraction * reference.median_energy;
    std::size_t run = 0, longest = 0;
    for (double e : motion_energy(positions)) {
      run = e < threshold ? run + 1 : 0;
      longest = std::max(longest, run);
    }
    report.longest_freeze_s = double(longest) / positions.fps;
  }
  return report;
}

}  // namespace groovenet::metrics
