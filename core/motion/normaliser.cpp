#include "motion/normaliser.hpp"

#include "util/error.hpp"

#include <nlohmann/json.hpp>

#include <cmath>
#include <vector>

namespace groovenet::motion {

Normaliser::Normaliser(Eigen::VectorXd mean, Eigen::VectorXd std_dev) : mean_(std::move(mean)), std_(std::move(std_dev)) {
  if (mean_.size() != std_.size()) {
    throw Error("normaliser: mean has " + std::to_string(mean_.size()) + " values, std has " + std::to_string(std_.size()));
  }
  for (Eigen::Index k = 0; k < std_.size(); ++k) {
    if (!std::isfinite(mean_[k]) || !(std_[k] > 0) || !std::isfinite(std_[k])) {
      throw Error("normaliser: dimension " + std::to_string(k) + " has mean " + std::to_string(mean_[k]) + " and std " +
                  std::to_string(std_[k]) + " (std must be positive and finite)");
    }
  }
}

Normaliser Normaliser::fit(const Eigen::Ref<const Eigen::MatrixXd>& frames, double min_std) {
  if (frames.rows() == 0) throw Error("normaliser: no frames to fit");
  if (!frames.allFinite()) throw Error("normaliser: frames contain NaN or infinite values");
  const Eigen::VectorXd mean = frames.colwise().mean().transpose();
  Eigen::VectorXd std_dev = ((frames.rowwise() - mean.transpose()).colwise().squaredNorm() / double(frames.rows()))
                                .cwiseSqrt()
                                .transpose();
  for (Eigen::Index k = 0; k < std_dev.size(); ++k) {
    if (std_dev[k] < min_std) std_dev[k] = 1.0;
  }
  return Normaliser(mean, std_dev);
}

void Normaliser::normalise(double* frame) const {
  for (Eigen::Index k = 0; k < mean_.size(); ++k) frame[k] = (frame[k] - mean_[k]) / std_[k];
}

void Normaliser::denormalise(double* frame) const {
  for (Eigen::Index k = 0; k < mean_.size(); ++k) frame[k] = frame[k] * std_[k] + mean_[k];
}

void Normaliser::normalise_rows(Eigen::Ref<Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>> frames) const {
  if (std::size_t(frames.cols()) != dimension()) throw Error("normaliser: frames have " + std::to_string(frames.cols()) + " dimensions, expected " + std::to_string(dimension()));
  for (Eigen::Index f = 0; f < frames.rows(); ++f) normalise(frames.row(f).data());
}

void Normaliser::denormalise_rows(Eigen::Ref<Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>> frames) const {
  if (std::size_t(frames.cols()) != dimension()) throw Error("normaliser: frames have " + std::to_string(frames.cols()) + " dimensions, expected " + std::to_string(dimension()));
  for (Eigen::Index f = 0; f < frames.rows(); ++f) denormalise(frames.row(f).data());
}

void to_json(nlohmann::json& json, const Normaliser& normaliser) {
  json = {{"mean", std::vector<double>(normaliser.mean().data(), normaliser.mean().data() + normaliser.mean().size())},
          {"std", std::vector<double>(normaliser.std_dev().data(), normaliser.std_dev().data() + normaliser.std_dev().size())}};
}

void from_json(const nlohmann::json& json, Normaliser& normaliser) {
  std::vector<double> mean, std_dev;
  try {
    mean = json.at("mean").get<std::vector<double>>();
    std_dev = json.at("std").get<std::vector<double>>();
  } catch (const nlohmann::json::exception& error) {
    throw Error(std::string("normaliser JSON: ") + error.what());
  }
  normaliser = Normaliser(Eigen::Map<Eigen::VectorXd>(mean.data(), Eigen::Index(mean.size())),
                          Eigen::Map<Eigen::VectorXd>(std_dev.data(), Eigen::Index(std_dev.size())));
}

}  // namespace groovenet::motion
