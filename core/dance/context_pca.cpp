#include "dance/context_pca.hpp"

#include "util/error.hpp"

#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>

#include <algorithm>
#include <cmath>
#include <string>

namespace groovenet::dance {

ContextProjection fit_context_pca(const std::vector<TrainingSequence>& train, int reduced_rows, int components) {
  if (train.empty()) throw Error("context PCA: no training sequences");
  const Eigen::Index full = train.front().context.rows();
  if (reduced_rows < 0 || reduced_rows >= full) {
    throw Error("context PCA: " + std::to_string(reduced_rows) + " rows to reduce in a context of " + std::to_string(full));
  }
  if (components < 0 || components > reduced_rows) {
    throw Error("context PCA: " + std::to_string(components) + " components asked of " + std::to_string(reduced_rows) + " descriptors");
  }
  // Mean and covariance of the reduced rows over every training frame, in double (54k frames).
  Eigen::VectorXd sum = Eigen::VectorXd::Zero(reduced_rows);
  Eigen::MatrixXd outer = Eigen::MatrixXd::Zero(reduced_rows, reduced_rows);
  double frames = 0;
  for (std::size_t s = 0; s < train.size(); ++s) {
    const Eigen::MatrixXf& context = train[s].context;
    if (context.rows() != full) throw Error("context PCA: sequence " + std::to_string(s) + " has a context of " + std::to_string(context.rows()) + " rows, not " + std::to_string(full));
    if (context.cols() > 0 && (context.row(full - 1).array() != 1.0f).any()) {
      throw Error("context PCA: sequence " + std::to_string(s) + ": the last context row is not the constant 1");
    }
    const Eigen::MatrixXd x = context.topRows(reduced_rows).cast<double>();
    sum += x.rowwise().sum();
    outer.noalias() += x * x.transpose();
    frames += double(x.cols());
  }
  if (frames < 2) throw Error("context PCA: fewer than 2 training frames");
  const Eigen::VectorXd mean = sum / frames;
  const Eigen::MatrixXd covariance = outer / frames - mean * mean.transpose();
  const Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> solver(covariance);
  const Eigen::VectorXd values = solver.eigenvalues().cwiseMax(0.0);  // ascending
  const double total = values.sum();

  ContextProjection projection;
  projection.components = components;
  projection.reduced_rows = reduced_rows;
  const Eigen::Index kept = full - reduced_rows;  // clock rows and the constant unit
  projection.q = Eigen::MatrixXf::Zero(components + kept, full);
  double explained = 0;
  for (int c = 0; c < components; ++c) {
    const Eigen::Index e = reduced_rows - 1 - c;  // largest first
    explained += values(e);
    // Whitened: a component of (numerically) zero variance would be amplified without bound, so
    // it is scaled as if its variance were 1e-6 of the largest.
    const double scale = 1.0 / std::sqrt(std::max(values(e), 1e-6 * values(reduced_rows - 1) + 1e-12));
    const Eigen::VectorXd direction = solver.eigenvectors().col(e) * scale;
    projection.q.block(c, 0, 1, reduced_rows) = direction.transpose().cast<float>();
    projection.q(c, full - 1) = float(-direction.dot(mean));  // the mean, taken off through the constant unit
  }
  projection.q.bottomRightCorner(kept, kept).setIdentity();
  projection.explained_fraction = total > 0 ? explained / total : 1.0;
  return projection;
}

std::vector<TrainingSequence> project_contexts(const std::vector<TrainingSequence>& sequences, const ContextProjection& projection) {
  std::vector<TrainingSequence> out;
  out.reserve(sequences.size());
  for (const TrainingSequence& sequence : sequences) {
    if (sequence.context.rows() != projection.q.cols()) {
      throw Error("context projection: a context of " + std::to_string(sequence.context.rows()) + " rows, the projection takes " + std::to_string(projection.q.cols()));
    }
    TrainingSequence projected;
    projected.motion = sequence.motion;
    projected.labels = sequence.labels;
    projected.context = projection.q * sequence.context;
    out.push_back(std::move(projected));
  }
  return out;
}

namespace {
void check_context_rows(Eigen::Index rows, Eigen::Index expected, const std::string& what) {
  if (rows != expected) {
    throw Error("context projection: " + what + " has " + std::to_string(rows) + " context units, the projection " + std::to_string(expected));
  }
}

template <class Map>
FcrbmParams map_context_weights(const FcrbmParams& in, Map&& map) {
  FcrbmParams out = in;
  out.Wy = map(in.Wy);
  out.Ay = map(in.Ay);
  out.By = map(in.By);
  return out;
}
}  // namespace

FcrbmParams unfold_context_weights(const FcrbmParams& reduced, const ContextProjection& projection) {
  if (reduced.L.rows() > 0) throw Error("context projection: a label-mode model has no descriptor context");
  check_context_rows(reduced.Wy.rows(), projection.q.rows(), "the model");
  return map_context_weights(reduced, [&](const Eigen::MatrixXf& w) -> Eigen::MatrixXf { return projection.q.transpose() * w; });
}

FcrbmParams fold_context_weights(const FcrbmParams& full, const ContextProjection& projection) {
  if (full.L.rows() > 0) throw Error("context projection: a label-mode model has no descriptor context");
  check_context_rows(full.Wy.rows(), projection.q.cols(), "the full model");
  // Q has full row rank (whitened orthogonal directions and an identity block), so Q Q' is
  // invertible; solved in double, as the whitening makes its scales differ widely.
  const Eigen::MatrixXd q = projection.q.cast<double>();
  const Eigen::LLT<Eigen::MatrixXd> gram(q * q.transpose());
  return map_context_weights(full, [&](const Eigen::MatrixXf& w) -> Eigen::MatrixXf {
    return gram.solve(q * w.cast<double>()).cast<float>();
  });
}

Fcrbm unfold_context(const Fcrbm& reduced, const ContextProjection& projection) {
  Fcrbm full;
  full.params = unfold_context_weights(reduced.params, projection);
  full.dims = reduced.dims;
  full.dims.context = int(projection.q.cols());
  return full;
}

}  // namespace groovenet::dance
