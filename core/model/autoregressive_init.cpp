#include "model/autoregressive_init.hpp"

#include "util/error.hpp"

#include <Eigen/Cholesky>
#include <Eigen/SVD>

#include <algorithm>
#include <cmath>

namespace groovenet {

AutoregressiveFit initialise_autoregressive(Fcrbm& model, const std::vector<TrainingSequence>& sequences,
                                            int constant_context, double ridge) {
  const FcrbmDims& dims = model.dims;
  if (dims.label_mode()) throw Error("autoregressive initialisation: a label-mode model has no constant context unit");
  if (constant_context < 0 || constant_context >= dims.context)
    throw Error("autoregressive initialisation: context unit " + std::to_string(constant_context) + " is not one of " +
                std::to_string(dims.context));
  const Eigen::Index D = dims.visible, P = dims.past(), N = dims.order;

  // Normal equations of [past; 1] -> frame over every frame that has a full past.
  Eigen::MatrixXd xtx = Eigen::MatrixXd::Zero(P + 1, P + 1), xty = Eigen::MatrixXd::Zero(P + 1, D);
  Eigen::VectorXd x(P + 1);
  double frames = 0;
  for (const TrainingSequence& sequence : sequences) {
    for (Eigen::Index t = N; t < sequence.motion.cols(); ++t) {
      // Block n holds frame t - N + n (fcrbm.hpp), the newest last.
      for (Eigen::Index n = 0; n < N; ++n) x.segment(n * D, D) = sequence.motion.col(t - N + n).cast<double>();
      x[P] = 1.0;
      xtx.selfadjointView<Eigen::Lower>().rankUpdate(x);
      xty.noalias() += x * sequence.motion.col(t).cast<double>().transpose();
      frames += 1;
    }
  }
  if (frames == 0) throw Error("autoregressive initialisation: no frame has a full past");
  xtx = xtx.selfadjointView<Eigen::Lower>();
  // Ridge on the past weights only, scaled to the data: z-scored inputs have unit variance.
  xtx.diagonal().head(P).array() += ridge * frames;
  const Eigen::MatrixXd w = xtx.ldlt().solve(xty);  // (P + 1) x D

  // Training error of the linear predictor.
  double squared = 0;
  for (const TrainingSequence& sequence : sequences) {
    for (Eigen::Index t = N; t < sequence.motion.cols(); ++t) {
      for (Eigen::Index n = 0; n < N; ++n) x.segment(n * D, D) = sequence.motion.col(t - N + n).cast<double>();
      x[P] = 1.0;
      squared += (w.transpose() * x - sequence.motion.col(t).cast<double>()).squaredNorm();
    }
  }

  // M = U S V' (D x P), split evenly: Av = U sqrt(S), Ap = V sqrt(S), gate 1 on the constant unit.
  const Eigen::MatrixXd m = w.topRows(P).transpose();
  const Eigen::JacobiSVD<Eigen::MatrixXd> svd(m, Eigen::ComputeThinU | Eigen::ComputeThinV);
  const int rank = int(std::min<Eigen::Index>(std::min<Eigen::Index>(D, P), dims.factors_a));
  FcrbmParams& p = model.params;
  for (int f = 0; f < rank; ++f) {
    const double root = std::sqrt(svd.singularValues()[f]);
    p.Av.col(f) = (svd.matrixU().col(f) * root).cast<float>();
    p.Ap.col(f) = (svd.matrixV().col(f) * root).cast<float>();
    p.Ay.col(f).setZero();
    p.Ay(constant_context, f) = 1.0f;
  }
  p.a = w.row(P).transpose().cast<float>();
  return {squared / (frames * double(D)), rank};
}

}  // namespace groovenet
