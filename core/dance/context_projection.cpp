#include "dance/context_projection.hpp"

#include "util/error.hpp"

#include <Eigen/Cholesky>

#include <algorithm>
#include <cmath>
#include <string>

namespace groovenet::dance {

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
  // Q has full row rank, so Q Q' is invertible; solved in double for a Q of unequal scales.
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
