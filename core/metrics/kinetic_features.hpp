#pragma once
// FID_k and Div_k on "kinetic" features (AIST++ features/kinetic.py, as used by FACT and
// Bailando): for every joint, the average horizontal kinetic energy, the average vertical kinetic
// energy and the average energy expenditure, from velocities and accelerations averaged over a
// sliding window of +-2 frames. AIST++ divides by a 1/60 s frame time; here the frame time is
// 1/fps of the clip. Its acceleration helper has an operator-precedence slip (x[t] - x[t-1]/dt);
// this follows the evident intent, (v[t+1] - v[t]) / dt.
#include "metrics/joint_positions.hpp"

#include <Eigen/Core>

#include <vector>

namespace groovenet::metrics {

// 3 * joints features, joint by joint: [kinetic horizontal, kinetic vertical, expenditure].
Eigen::VectorXd kinetic_features(const JointPositions& positions, int sliding_window = 2);

// Rows are clips, columns features. The statistics used to normalise both sets come from `real`
// (references.md); a feature with zero spread in the real set is left unscaled.
struct FeatureNormaliser {
  Eigen::RowVectorXd mean, deviation;
  explicit FeatureNormaliser(const Eigen::MatrixXd& real);
  Eigen::MatrixXd apply(const Eigen::MatrixXd& features) const;
};

// Frechet distance between Gaussians fitted to two sets of feature rows:
// |mu_a - mu_b|^2 + Tr(S_a + S_b - 2 (S_a^1/2 S_b S_a^1/2)^1/2). Needs at least 2 rows each.
double frechet_distance(const Eigen::MatrixXd& a, const Eigen::MatrixXd& b);

// Mean pairwise Euclidean distance between rows.
double diversity(const Eigen::MatrixXd& features);

}  // namespace groovenet::metrics
