#pragma once
// Z-score normalisation of feature frames: (x - mean) / std per dimension. The statistics are
// fitted on the training data and saved with the model (to_json/from_json), so generation
// un-normalises with exactly the numbers training used.
#include <Eigen/Core>
#include <nlohmann/json_fwd.hpp>

namespace groovenet::motion {

class Normaliser {
 public:
  Normaliser() = default;
  Normaliser(Eigen::VectorXd mean, Eigen::VectorXd std_dev);  // std_dev must be positive

  // Rows are frames. Dimensions with a standard deviation below min_std get std 1 (they carry no
  // information after constant dimensions were dropped, and dividing would blow up noise).
  static Normaliser fit(const Eigen::Ref<const Eigen::MatrixXd>& frames, double min_std = 1e-8);

  std::size_t dimension() const { return std::size_t(mean_.size()); }
  const Eigen::VectorXd& mean() const { return mean_; }
  const Eigen::VectorXd& std_dev() const { return std_; }

  // In place, one frame of dimension() values; no allocation.
  void normalise(double* frame) const;
  void denormalise(double* frame) const;
  // Every row of a frame matrix.
  void normalise_rows(Eigen::Ref<Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>> frames) const;
  void denormalise_rows(Eigen::Ref<Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>> frames) const;

 private:
  Eigen::VectorXd mean_, std_;
};

void to_json(nlohmann::json& json, const Normaliser& normaliser);
void from_json(const nlohmann::json& json, Normaliser& normaliser);

}  // namespace groovenet::motion
