#include "model/autoregressive_init.hpp"

#include "util/error.hpp"

#include <Eigen/Cholesky>
#include <Eigen/SVD>

#include <algorithm>
#include <cmath>

namespace groovenet {
namespace {
// M = U S V' (D x P) into past factors first .. first + rank - 1, split evenly: Av = U sqrt(S),
// Ap = V sqrt(S), each gated by context row `gate` alone.
void write_past_factors(FcrbmParams& p, const Eigen::MatrixXd& m, int first, int rank, Eigen::Index gate) {
  const Eigen::JacobiSVD<Eigen::MatrixXd> svd(m, Eigen::ComputeThinU | Eigen::ComputeThinV);
  for (int r = 0; r < rank; ++r) {
    const int f = first + r;
    const double root = std::sqrt(svd.singularValues()[r]);
    p.Av.col(f) = (svd.matrixU().col(r) * root).cast<float>();
    p.Ap.col(f) = (svd.matrixV().col(r) * root).cast<float>();
    p.Ay.col(f).setZero();
    p.Ay(gate, f) = 1.0f;
  }
}

// C = U S V' (D x R) through hidden unit 0, held on by a large bias: with h_0 = 1 the visible mean
// gains Wv ((Wh' h) .* (Wy' y)) = sum over the first rank factors of Wv_f (Wy_f' y) = C y, where
// column r of C belongs to context row rows[r]. Returns the rank used.
int write_context_term(FcrbmParams& p, const Eigen::MatrixXd& c, const std::vector<Eigen::Index>& rows, int max_factors) {
  const Eigen::JacobiSVD<Eigen::MatrixXd> svd(c, Eigen::ComputeThinU | Eigen::ComputeThinV);
  const int rank = int(std::min<Eigen::Index>(std::min(c.rows(), c.cols()), max_factors));
  p.Wh.row(0).setZero();
  for (int f = 0; f < rank; ++f) {
    const double root = std::sqrt(svd.singularValues()[f]);
    p.Wv.col(f) = (svd.matrixU().col(f) * root).cast<float>();
    p.Wy.col(f).setZero();
    for (std::size_t r = 0; r < rows.size(); ++r) p.Wy(rows[r], f) = float(svd.matrixV()(Eigen::Index(r), f) * root);
    p.Wh.col(f).setZero();
    p.Wh(0, f) = 1.0f;
  }
  p.b(0, 0) = kAlwaysOnBias;
  return rank;
}
}  // namespace

AutoregressiveFit initialise_autoregressive(Fcrbm& model, const std::vector<TrainingSequence>& sequences,
                                            int constant_context, const AutoregressiveOptions& options) {
  const FcrbmDims& dims = model.dims;
  if (dims.label_mode()) throw Error("autoregressive initialisation: a label-mode model has no constant context unit");
  if (constant_context < 0 || constant_context >= dims.context)
    throw Error("autoregressive initialisation: context unit " + std::to_string(constant_context) + " is not one of " +
                std::to_string(dims.context));
  const Eigen::Index D = dims.visible, P = dims.past(), N = dims.order;
  // The music's direct term uses every context unit but the constant one (the intercept is a).
  const Eigen::Index K = options.context_term ? dims.context - 1 : 0;
  auto context_row = [&](Eigen::Index k) { return k < constant_context ? k : k + 1; };

  // Features [past; context; 1] of every frame that has a full past.
  const Eigen::Index width = P + K + 1;
  Eigen::VectorXd x(width);
  auto features = [&](const TrainingSequence& sequence, Eigen::Index t) {
    // Block n holds frame t - N + n (fcrbm.hpp), the newest last.
    for (Eigen::Index n = 0; n < N; ++n) x.segment(n * D, D) = sequence.motion.col(t - N + n).cast<double>();
    for (Eigen::Index k = 0; k < K; ++k) x[P + k] = double(sequence.context(context_row(k), t));
    x[P + K] = 1.0;
  };
  Eigen::MatrixXd xtx = Eigen::MatrixXd::Zero(width, width), xty = Eigen::MatrixXd::Zero(width, D);
  double frames = 0;
  for (const TrainingSequence& sequence : sequences) {
    for (Eigen::Index t = N; t < sequence.motion.cols(); ++t) {
      features(sequence, t);
      xtx.selfadjointView<Eigen::Lower>().rankUpdate(x);
      xty.noalias() += x * sequence.motion.col(t).cast<double>().transpose();
      frames += 1;
    }
  }
  if (frames == 0) throw Error("autoregressive initialisation: no frame has a full past");
  xtx = xtx.selfadjointView<Eigen::Lower>();
  // Ridge per frame, scaled to the data: z-scored inputs have unit variance, so a past ridge of
  // s^2 is what noise of std s on the past inputs would do to the fit (Taylor's past noise).
  xtx.diagonal().head(P).array() += options.past_ridge * frames;
  xtx.diagonal().segment(P, K).array() += options.context_ridge * frames;
  const Eigen::MatrixXd w = xtx.ldlt().solve(xty);  // width x D

  double squared = 0;
  for (const TrainingSequence& sequence : sequences) {
    for (Eigen::Index t = N; t < sequence.motion.cols(); ++t) {
      features(sequence, t);
      squared += (w.transpose() * x - sequence.motion.col(t).cast<double>()).squaredNorm();
    }
  }

  FcrbmParams& p = model.params;
  // Past weights into the past->visible factors, gated by the constant unit.
  const int rank = int(std::min<Eigen::Index>(std::min<Eigen::Index>(D, P), dims.factors_a));
  write_past_factors(p, w.topRows(P).transpose(), 0, rank, constant_context);
  p.a = w.row(P + K).transpose().cast<float>();
  // Context weights through the always-on hidden unit.
  int context_rank = 0;
  if (K > 0) {
    std::vector<Eigen::Index> rows;
    for (Eigen::Index k = 0; k < K; ++k) rows.push_back(context_row(k));
    context_rank = write_context_term(p, w.middleRows(P, K).transpose(), rows, dims.factors);
  }
  return {squared / (frames * double(D)), rank, context_rank};
}

}  // namespace groovenet
