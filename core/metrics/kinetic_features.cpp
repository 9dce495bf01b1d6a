#include "metrics/kinetic_features.hpp"

#include "util/error.hpp"

#include <Eigen/Eigenvalues>

#include <cmath>

namespace groovenet::metrics {
namespace {
// Velocity at frame i averaged over displacements i+j-1 -> i+j for j in [-w, w] that exist.
Eigen::Vector3d window_velocity(const JointPositions& p, std::size_t i, std::size_t joint, int w) {
  Eigen::Vector3d sum = Eigen::Vector3d::Zero();
  int count = 0;
  for (int j = -w; j <= w; ++j) {
    const long a = long(i) + j - 1, b = long(i) + j;
    if (a < 0 || b >= long(p.frames)) continue;
    sum += p.at(std::size_t(b), joint) - p.at(std::size_t(a), joint);
    ++count;
  }
  return count ? Eigen::Vector3d(sum * p.fps / count) : Eigen::Vector3d::Zero();
}

double window_acceleration(const JointPositions& p, std::size_t i, std::size_t joint, int w) {
  Eigen::Vector3d sum = Eigen::Vector3d::Zero();
  int count = 0;
  for (int j = -w; j <= w; ++j) {
    const long a = long(i) + j - 1, b = long(i) + j, c = long(i) + j + 1;
    if (a < 0 || c >= long(p.frames)) continue;
    const Eigen::Vector3d v1 = (p.at(std::size_t(b), joint) - p.at(std::size_t(a), joint)) * p.fps;
    const Eigen::Vector3d v2 = (p.at(std::size_t(c), joint) - p.at(std::size_t(b), joint)) * p.fps;
    sum += (v2 - v1) * p.fps;
    ++count;
  }
  return count ? (sum / count).norm() : 0.0;
}

Eigen::MatrixXd covariance(const Eigen::MatrixXd& x) {
  const Eigen::MatrixXd centred = x.rowwise() - x.colwise().mean();
  return centred.transpose() * centred / double(x.rows() - 1);
}

// Square root of a symmetric positive semi-definite matrix (negative round-off clipped to 0).
Eigen::MatrixXd psd_sqrt(const Eigen::MatrixXd& m) {
  Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> solver(0.5 * (m + m.transpose()));
  const Eigen::VectorXd roots = solver.eigenvalues().cwiseMax(0.0).cwiseSqrt();
  return solver.eigenvectors() * roots.asDiagonal() * solver.eigenvectors().transpose();
}
}  // namespace

Eigen::VectorXd kinetic_features(const JointPositions& positions, int sliding_window) {
  positions.require(3, "kinetic features");
  Eigen::VectorXd features(3 * positions.joints);
  const double steps = double(positions.frames - 1);
  for (std::size_t joint = 0; joint < positions.joints; ++joint) {
    double horizontal = 0, vertical = 0, expenditure = 0;
    for (std::size_t i = 1; i < positions.frames; ++i) {
      const Eigen::Vector3d v = window_velocity(positions, i, joint, sliding_window);
      horizontal += v.x() * v.x() + v.z() * v.z();  // y is up
      vertical += v.y() * v.y();
      expenditure += window_acceleration(positions, i, joint, sliding_window);
    }
    features.segment<3>(3 * joint) << horizontal / steps, vertical / steps, expenditure / steps;
  }
  return features;
}

FeatureNormaliser::FeatureNormaliser(const Eigen::MatrixXd& real) {
  if (real.rows() < 2) throw Error("feature normaliser: needs at least 2 real clips, got " + std::to_string(real.rows()));
  mean = real.colwise().mean();
  const Eigen::MatrixXd centred = real.rowwise() - mean;
  deviation = (centred.array().square().colwise().sum() / double(real.rows() - 1)).sqrt();
  for (Eigen::Index i = 0; i < deviation.size(); ++i) {
    if (deviation(i) <= 1e-12) deviation(i) = 1.0;
  }
}

Eigen::MatrixXd FeatureNormaliser::apply(const Eigen::MatrixXd& features) const {
  return (features.rowwise() - mean).array().rowwise() / deviation.array();
}

double frechet_distance(const Eigen::MatrixXd& a, const Eigen::MatrixXd& b) {
  if (a.rows() < 2 || b.rows() < 2 || a.cols() != b.cols()) {
    throw Error("frechet distance: needs two sets of at least 2 rows with the same columns (got " + std::to_string(a.rows()) + "x" +
                std::to_string(a.cols()) + " and " + std::to_string(b.rows()) + "x" + std::to_string(b.cols()) + ")");
  }
  const Eigen::RowVectorXd mean_gap = a.colwise().mean() - b.colwise().mean();
  const Eigen::MatrixXd sa = covariance(a), sb = covariance(b);
  const Eigen::MatrixXd root_a = psd_sqrt(sa);
  const double cross = psd_sqrt(root_a * sb * root_a).trace();
  return std::max(0.0, mean_gap.squaredNorm() + sa.trace() + sb.trace() - 2 * cross);
}

double diversity(const Eigen::MatrixXd& features) {
  const Eigen::Index n = features.rows();
  if (n < 2) return 0.0;
  double sum = 0;
  for (Eigen::Index i = 0; i < n; ++i)
    for (Eigen::Index j = i + 1; j < n; ++j) sum += (features.row(i) - features.row(j)).norm();
  return sum / (double(n) * double(n - 1) / 2);
}

}  // namespace groovenet::metrics
