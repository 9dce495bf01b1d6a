#include "dance/style_training.hpp"

#include "audio/descriptor_config.hpp"
#include "dance/beat_clock.hpp"
#include "dance/style_classifier.hpp"
#include "dance/style_features.hpp"
#include "util/error.hpp"

#include <Eigen/Dense>

#include <algorithm>
#include <cmath>

namespace groovenet::dance {
namespace {
constexpr float kAbsentBias = -30.0f;
constexpr int kNewtonSteps = 50;
}  // namespace

Eigen::MatrixXf style_feature_rows(const std::vector<float>& descriptors, const StyleTrainingSettings& settings) {
  const std::size_t dimension = DescriptorConfig::size();
  if (descriptors.size() % dimension) throw Error("style training: descriptor rows are not whole frames");
  const std::size_t frames = descriptors.size() / dimension;
  BeatClock clock(settings.fps, dimension);
  StyleFeatures features(settings.fps, settings.window_seconds);
  float clock_values[BeatClock::kOutputs];
  const auto settle = std::size_t(std::ceil(settings.settle_seconds * settings.fps));
  const auto stride = std::max<std::size_t>(1, std::size_t(std::lround(settings.sample_seconds * settings.fps)));
  std::vector<float> rows;
  for (std::size_t t = 0; t < frames; ++t) {
    clock.step(descriptors.data() + t * dimension, clock_values);
    features.step(descriptors.data() + t * dimension, clock_values);
    if (t + 1 >= settle && (t + 1 - settle) % stride == 0) rows.insert(rows.end(), features.values(), features.values() + StyleFeatures::size());
  }
  const auto n = Eigen::Index(StyleFeatures::size());
  return Eigen::Map<Eigen::Matrix<float, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>>(rows.data(), Eigen::Index(rows.size()) / n, n);
}

StyleModel fit_style_model(const std::vector<Eigen::MatrixXf>& rows, const std::vector<int>& styles, const StyleTrainingSettings& settings) {
  if (rows.size() != styles.size()) throw Error("style training: one style per song is needed");
  const auto f = Eigen::Index(StyleFeatures::size());
  std::array<int, kStyleCount> songs{};
  Eigen::Index total = 0;
  for (std::size_t i = 0; i < rows.size(); ++i) {
    if (styles[i] < 0 || styles[i] >= int(kStyleCount)) throw Error("style training: a song has no style");
    if (rows[i].cols() != f) throw Error("style training: feature rows of the wrong width");
    if (rows[i].rows() == 0) continue;
    ++songs[std::size_t(styles[i])];
    total += rows[i].rows();
  }
  if (total == 0) throw Error("style training: no song is long enough to settle");
  std::vector<int> present;
  for (int s = 0; s < int(kStyleCount); ++s)
    if (songs[std::size_t(s)]) present.push_back(s);
  const auto k = Eigen::Index(present.size());

  // Every present style weighs 1/k, shared equally by its songs and within a song by its rows.
  Eigen::MatrixXd x(total, f + 1);
  Eigen::VectorXd w(total);
  Eigen::VectorXi y(total);
  Eigen::Index r = 0;
  for (std::size_t i = 0; i < rows.size(); ++i) {
    const Eigen::Index n = rows[i].rows();
    if (!n) continue;
    const auto c = Eigen::Index(std::find(present.begin(), present.end(), styles[i]) - present.begin());
    x.block(r, 0, n, f) = rows[i].cast<double>();
    w.segment(r, n).setConstant(1.0 / (double(k) * songs[std::size_t(styles[i])] * double(n)));
    y.segment(r, n).setConstant(int(c));
    r += n;
  }
  const Eigen::RowVectorXd mean = (w.asDiagonal() * x.leftCols(f)).colwise().sum();
  Eigen::RowVectorXd deviation =
      (w.asDiagonal() * (x.leftCols(f).rowwise() - mean).array().square().matrix()).colwise().sum().array().sqrt();
  deviation = (deviation.array() > 1e-9).select(deviation, 1.0);
  x.leftCols(f) = ((x.leftCols(f).rowwise() - mean).array().rowwise() / deviation.array()).cwiseMax(-kStyleFeatureLimit).cwiseMin(kStyleFeatureLimit);
  x.col(f).setOnes();

  // Newton's method on the penalised weighted cross-entropy; the tiny penalty on the biases only
  // pins the softmax's free shift.
  const Eigen::Index p = f + 1;
  Eigen::VectorXd penalty = Eigen::VectorXd::Constant(p, settings.ridge);
  penalty[f] = 1e-6;
  Eigen::MatrixXd theta = Eigen::MatrixXd::Zero(k, p);
  auto probabilities = [&](const Eigen::MatrixXd& t) {
    Eigen::MatrixXd logits = x * t.transpose();
    logits = logits.colwise() - logits.rowwise().maxCoeff();
    Eigen::MatrixXd e = logits.array().exp();
    return Eigen::MatrixXd(e.array().colwise() / e.rowwise().sum().array());
  };
  auto loss = [&](const Eigen::MatrixXd& t) {
    const Eigen::MatrixXd q = probabilities(t);
    double l = 0;
    for (Eigen::Index i = 0; i < total; ++i) l -= w[i] * std::log(std::max(q(i, y[i]), 1e-300));
    for (Eigen::Index c = 0; c < k; ++c) l += 0.5 * (t.row(c).array().square() * penalty.transpose().array()).sum();
    return l;
  };
  double current = loss(theta);
  for (int step = 0; step < kNewtonSteps && k > 1; ++step) {
    const Eigen::MatrixXd q = probabilities(theta);
    Eigen::MatrixXd residual = q;
    for (Eigen::Index i = 0; i < total; ++i) residual(i, y[i]) -= 1.0;
    Eigen::VectorXd gradient(k * p), hessian_diag;
    Eigen::MatrixXd hessian = Eigen::MatrixXd::Zero(k * p, k * p);
    for (Eigen::Index a = 0; a < k; ++a) {
      gradient.segment(a * p, p) = x.transpose() * (w.array() * residual.col(a).array()).matrix() + penalty.cwiseProduct(theta.row(a).transpose());
      for (Eigen::Index b = a; b < k; ++b) {
        const Eigen::VectorXd s = w.array() * q.col(a).array() * ((a == b ? 1.0 : 0.0) - q.col(b).array());
        Eigen::MatrixXd block = x.transpose() * s.asDiagonal() * x;
        if (a == b) block.diagonal() += penalty;
        hessian.block(a * p, b * p, p, p) = block;
        if (a != b) hessian.block(b * p, a * p, p, p) = block.transpose();
      }
    }
    const Eigen::VectorXd direction = hessian.ldlt().solve(gradient);
    double size = 1.0, next = current;
    Eigen::MatrixXd candidate;
    for (int halving = 0; halving < 30; ++halving, size *= 0.5) {
      candidate = theta;
      for (Eigen::Index a = 0; a < k; ++a) candidate.row(a) -= size * direction.segment(a * p, p).transpose();
      next = loss(candidate);
      if (next <= current) break;
    }
    if (!(next <= current)) break;
    theta = candidate;
    const double gain = current - next;
    current = next;
    if (gain < 1e-10) break;
  }

  StyleModel model;
  model.fps = settings.fps;
  model.descriptor_layout = DescriptorConfig::names();
  model.window_seconds = settings.window_seconds;
  model.settle_seconds = settings.settle_seconds;
  model.features = StyleFeatures::names();
  model.mean.assign(mean.data(), mean.data() + f);
  model.std.assign(deviation.data(), deviation.data() + f);
  for (std::size_t s = 0; s < kStyleCount; ++s) {
    model.weights[s].assign(std::size_t(f), 0.0f);
    model.bias[s] = kAbsentBias;
  }
  for (Eigen::Index c = 0; c < k; ++c) {
    const auto s = std::size_t(present[std::size_t(c)]);
    for (Eigen::Index i = 0; i < f; ++i) model.weights[s][std::size_t(i)] = float(theta(c, i));
    model.bias[s] = float(theta(c, f));
  }
  return model;
}

}  // namespace groovenet::dance
