#pragma once
// The FCRBM's conditionals, free energy and its exact gradient for a batch of frames (columns),
// as templates so that the gradient test can run them in double precision while training runs
// them in float. With s = sigmoid(x), x the hidden input, r = v - a_hat:
//   F(v | p, y) = 1/2 |v - a_hat|^2 - sum_j softplus(x_j)
// and CD's update is -dF/dtheta at the data minus -dF/dtheta at the reconstruction.
#include "model/fcrbm.hpp"

#include <Eigen/Core>

namespace groovenet {

// Everything that depends on the past and the context only (constant during a Gibbs chain).
template <class Scalar>
struct FcrbmConditioning {
  using Matrix = Eigen::Matrix<Scalar, Eigen::Dynamic, Eigen::Dynamic>;
  Matrix gy, gya, gyb;  // context gates: Wy'Y (F x B), Ay'Y (FA x B), By'Y (FB x B)
  Matrix pa, pb;        // past projections: Ap'P (FA x B), Bp'P (FB x B)
  Matrix a_hat, b_hat;  // dynamic biases D x B, H x B
};

template <class Scalar, class PastMatrix, class ContextMatrix>
void condition(const FcrbmParamsT<Scalar>& p, const PastMatrix& past, const ContextMatrix& context,
               FcrbmConditioning<Scalar>& c) {
  c.gy.noalias() = p.Wy.transpose() * context;
  c.gya.noalias() = p.Ay.transpose() * context;
  c.gyb.noalias() = p.By.transpose() * context;
  c.pa.noalias() = p.Ap.transpose() * past;
  c.pb.noalias() = p.Bp.transpose() * past;
  c.a_hat.noalias() = p.Av * c.pa.cwiseProduct(c.gya);
  c.a_hat.colwise() += p.a.col(0);
  c.b_hat.noalias() = p.Bh * c.pb.cwiseProduct(c.gyb);
  c.b_hat.colwise() += p.b.col(0);
}

// x = b_hat + Wh ((Wv'V) .* gy)
template <class Scalar, class VisibleMatrix, class Out>
void hidden_input(const FcrbmParamsT<Scalar>& p, const FcrbmConditioning<Scalar>& c, const VisibleMatrix& v, Out& x) {
  x.noalias() = p.Wh * (p.Wv.transpose() * v).cwiseProduct(c.gy);
  x += c.b_hat;
}

// E[v | h] = a_hat + Wv ((Wh'H) .* gy)
template <class Scalar, class HiddenMatrix, class Out>
void visible_mean(const FcrbmParamsT<Scalar>& p, const FcrbmConditioning<Scalar>& c, const HiddenMatrix& h, Out& v) {
  v.noalias() = p.Wv * (p.Wh.transpose() * h).cwiseProduct(c.gy);
  v += c.a_hat;
}

template <class Matrix>
void sigmoid_in_place(Matrix& x) {
  x = (typename Matrix::Scalar(1) + (-x.array()).exp()).inverse().matrix();
}

// Per-column free energy F(v | p, y).
template <class Scalar, class VisibleMatrix>
Eigen::Matrix<Scalar, 1, Eigen::Dynamic> free_energy(const FcrbmParamsT<Scalar>& p, const FcrbmConditioning<Scalar>& c,
                                                     const VisibleMatrix& v) {
  using Matrix = Eigen::Matrix<Scalar, Eigen::Dynamic, Eigen::Dynamic>;
  Matrix x;
  hidden_input(p, c, v, x);
  // softplus(x) = max(x, 0) + log(1 + exp(-|x|)), stable for large |x|.
  const Matrix softplus = x.cwiseMax(Scalar(0)) + ((-x.cwiseAbs()).array().exp() + Scalar(1)).log().matrix();
  return Scalar(0.5) * (v - c.a_hat).colwise().squaredNorm() - softplus.colwise().sum();
}

// grad += sign * dF/dtheta summed over the batch, for visibles V with hidden probabilities S
// (S = sigmoid(hidden_input(V))). In label mode `labels[j]` is the class of column j and the
// gradient reaches L through the context features; pass nullptr otherwise.
template <class Scalar, class PastMatrix, class ContextMatrix, class VisibleMatrix, class HiddenMatrix>
void accumulate_free_energy_gradient(const FcrbmParamsT<Scalar>& p, const FcrbmConditioning<Scalar>& c,
                                     const PastMatrix& past, const ContextMatrix& context, const VisibleMatrix& v,
                                     const HiddenMatrix& s, const int* labels, Scalar sign, FcrbmParamsT<Scalar>& grad) {
  using Matrix = Eigen::Matrix<Scalar, Eigen::Dynamic, Eigen::Dynamic>;
  // Every dF/d(.) below carries a minus sign; fold it into `neg`.
  const Scalar neg = -sign;
  const Matrix r = v - c.a_hat;                       // D x B
  const Matrix fv = p.Wv.transpose() * v;             // F x B
  const Matrix u = p.Wh.transpose() * s;              // F x B
  const Matrix ua = p.Av.transpose() * r;             // FA x B
  const Matrix ub = p.Bh.transpose() * s;             // FB x B
  const Matrix u_gy = u.cwiseProduct(c.gy), u_fv = u.cwiseProduct(fv);
  const Matrix ua_gya = ua.cwiseProduct(c.gya), ua_pa = ua.cwiseProduct(c.pa);
  const Matrix ub_gyb = ub.cwiseProduct(c.gyb), ub_pb = ub.cwiseProduct(c.pb);

  grad.a.col(0) += neg * r.rowwise().sum();
  grad.b.col(0) += neg * s.rowwise().sum();
  grad.Wh.noalias() += neg * s * fv.cwiseProduct(c.gy).transpose();
  grad.Wv.noalias() += neg * v * u_gy.transpose();
  grad.Wy.noalias() += neg * context * u_fv.transpose();
  grad.Av.noalias() += neg * r * c.pa.cwiseProduct(c.gya).transpose();
  grad.Ap.noalias() += neg * past * ua_gya.transpose();
  grad.Ay.noalias() += neg * context * ua_pa.transpose();
  grad.Bh.noalias() += neg * s * c.pb.cwiseProduct(c.gyb).transpose();
  grad.Bp.noalias() += neg * past * ub_gyb.transpose();
  grad.By.noalias() += neg * context * ub_pb.transpose();
  if (labels != nullptr) {
    const Matrix dy = p.Wy * u_fv + p.Ay * ua_pa + p.By * ub_pb;  // -dF/dy, K x B
    for (Eigen::Index j = 0; j < dy.cols(); ++j) grad.L.row(labels[j]) += neg * dy.col(j).transpose();
  }
}

}  // namespace groovenet
