#pragma once
// Physical plausibility of a motion: foot skating, jerk and stability (NaN, range, freezing).
#include "metrics/joint_positions.hpp"

#include <vector>

namespace groovenet::metrics {

// Foot skating (references.md): a foot is in contact while its height is below a threshold H
// above the lowest foot height of the clip, weighted by 2 - 2^(h / H) (1 on the floor, 0 at H);
// the figure is the weighted horizontal foot speed (m/s), averaged over frames and feet.
double foot_skating(const JointPositions& positions, const std::vector<std::size_t>& foot_joints, double contact_height_m = 0.025);

// Mean magnitude of the third derivative of joint positions (m/s^3), over frames and joints.
double mean_jerk(const JointPositions& positions);

// Motion energy per frame: mean joint speed (m/s) from t to t + 1.
std::vector<double> motion_energy(const JointPositions& positions);

struct StabilityReport {
  bool finite = true;
  double out_of_range_fraction = 0;  // joints outside the reference bounds (with margin), per joint-frame
  double longest_freeze_s = 0;       // longest run with energy under freeze_fraction * reference median
  bool stable(double max_freeze_s = 2.0, double max_out_of_range = 0.01) const {
    return finite && longest_freeze_s <= max_freeze_s && out_of_range_fraction <= max_out_of_range;
  }
};

struct StabilityReference {
  double median_energy = 0;          // median motion energy of real data (m/s)
  double freeze_fraction = 0.10;
  // Bounds of joint positions relative to the root (x, y, z), from real data, and a margin.
  double min_relative[3] = {0, 0, 0}, max_relative[3] = {0, 0, 0};
  double margin_m = 0.10;
  std::size_t root_joint = 0;
};

// Builds the reference from real clips.
StabilityReference stability_reference(const std::vector<JointPositions>& real_clips, std::size_t root_joint = 0);

StabilityReport stability(const JointPositions& positions, const StabilityReference& reference);

}  // namespace groovenet::metrics
