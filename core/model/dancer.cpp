#include "model/dancer.hpp"

#include "model/dancer_kernels.hpp"
#include "util/error.hpp"

#include <algorithm>
#include <cmath>

namespace groovenet {
namespace {
void check_history(const FcrbmDims& dims, const float* frames, int frame_count) {
  if (frames == nullptr) throw Error("dancer: no history given");
  if (frame_count != dims.order)
    throw Error("dancer: history has " + std::to_string(frame_count) + " frames, the model's order is " +
                std::to_string(dims.order));
}
void check_options(const DancerOptions& options) {
  if (options.gibbs_iterations < 0) throw Error("dancer: gibbs_iterations must be >= 0");
  if (!(options.pose_limit >= 0)) throw Error("dancer: pose_limit must be >= 0");
}
void check_label(const FcrbmDims& dims, int label) {
  if (!dims.label_mode()) throw Error("dancer: the model has a real-valued context, not labels");
  if (label < 0 || label >= dims.labels)
    throw Error("dancer: label " + std::to_string(label) + " is outside [0, " + std::to_string(dims.labels) + ")");
}
// v <- v_{t-1} + noise, the same draws in Dancer and ReferenceDancer.
void start_from_previous(Rng& rng, const Eigen::VectorXf& past, int d, float noise, Eigen::VectorXf& v) {
  v = past.tail(d);
  for (int i = 0; i < d; ++i) v[i] += noise * rng.normal();
}
// Draws all uniforms first, then compares in one vectorised, branch-free pass (a per-unit
// branch on a random outcome mispredicts half the time). `uniforms` is scratch of size H.
void sample_binary(Rng& rng, const Eigen::VectorXf& probabilities, Eigen::VectorXf& uniforms, Eigen::VectorXf& h) {
  rng.fill_uniform(uniforms.data(), std::size_t(uniforms.size()));
  h = (uniforms.array() < probabilities.array()).cast<float>().matrix();
}
void sigmoid(Eigen::VectorXf& x) { x = (1.0f + (-x.array()).exp()).inverse().matrix(); }
void push_history(Eigen::VectorXf& past, const Eigen::VectorXf& v) {
  const Eigen::Index d = v.size();
  std::copy(past.data() + d, past.data() + past.size(), past.data());  // overlapping, forward: safe
  past.tail(d) = v;
}
}  // namespace

Dancer::Dancer(const Fcrbm& model, DancerOptions options)
    : dims_(model.dims), options_(options), rng_(options.seed), kernels_(&dancer_kernels::selected()) {
  static_assert(kBasisTile == dancer_kernels::kTile, "the Dancer lays out the tiles the kernels read");
  model.validate("dancer model");
  check_options(options);
  const FcrbmParams& p = model.params;
  const int d = dims_.visible, h = dims_.hidden, k = dims_.context, fa = dims_.factors_a, fb = dims_.factors_b;
  a_ = p.a.col(0);
  b_ = p.b.col(0);
  av_ = p.Av;
  bh_ = p.Bh;
  past_factors_.resize(dims_.past(), fa + fb);
  past_factors_ << p.Ap, p.Bp;
  context_factors_.resize(k, fa + fb);
  context_factors_ << p.Ay, p.By;
  // M_k = Wh diag(Wy(k,:)) Wv' for all k in one product: Wh * Z, Z(:, k*D + i) = Wy(k,:)' .* Wv(i,:)'.
  Eigen::MatrixXf z(dims_.factors, std::size_t(k) * d);
  for (int kk = 0; kk < k; ++kk)
    for (int i = 0; i < d; ++i) z.col(kk * d + i) = p.Wy.row(kk).transpose().cwiseProduct(p.Wv.row(i).transpose());
  Eigen::MatrixXf basis(Eigen::Index(h) * d, k);
  Eigen::Map<Eigen::MatrixXf>(basis.data(), h, Eigen::Index(k) * d).noalias() = p.Wh * z;
  const Eigen::Index entries = basis.rows();
  const Eigen::Index tiles = (entries + kBasisTile - 1) / kBasisTile;
  basis_tiles_.assign(std::size_t(tiles) * k * kBasisTile, 0.0f);  // the last tile's tail stays 0
  for (Eigen::Index t = 0; t < tiles; ++t)
    for (int kk = 0; kk < k; ++kk)
      for (int i = 0; i < kBasisTile && t * kBasisTile + i < entries; ++i)
        basis_tiles_[(std::size_t(t) * k + kk) * kBasisTile + i] = basis(t * kBasisTile + i, kk);
  labels_ = p.L;

  past_ = Eigen::VectorXf::Zero(dims_.past());
  context_ = Eigen::VectorXf::Zero(k);
  last_context_ = Eigen::VectorXf::Zero(k);
  projected_.resize(fa + fb);
  gated_.resize(fa + fb);
  m_flat_.resize(Eigen::Index(tiles) * kBasisTile);  // padded to whole tiles
  a_hat_.resize(d);
  b_hat_.resize(h);
  v_.resize(d);
  x_.resize(h);
  h_.resize(h);
  uniforms_.resize(h);
  pose_.resize(d);
}

void Dancer::seed_history(const float* frames, int frame_count) {
  check_history(dims_, frames, frame_count);
  std::copy(frames, frames + dims_.past(), past_.data());
  rng_.seed(options_.seed);
  have_last_context_ = false;
}

void Dancer::prepare_frame() {
  const int d = dims_.visible, h = dims_.hidden, k = dims_.context, fa = dims_.factors_a, fb = dims_.factors_b;
  const dancer_kernels::Table& kern = *kernels_;
  // Dynamic biases: one pass over the past for both interactions.
  projected_.setZero();
  kern.add_transposed_product(past_factors_.data(), dims_.past(), fa + fb, past_.data(), projected_.data());
  gated_.setZero();
  kern.add_transposed_product(context_factors_.data(), k, fa + fb, context_.data(), gated_.data());
  gated_.array() *= projected_.array();
  a_hat_ = a_;
  kern.add_product(av_.data(), d, fa, gated_.data(), a_hat_.data());
  b_hat_ = b_;
  kern.add_product(bh_.data(), h, fb, gated_.data() + fa, b_hat_.data());
  // M is recomputed only when the context changed.
  if (!have_last_context_ || last_context_ != context_) {
    kern.tiled_combination(basis_tiles_.data(), context_.data(), k, m_flat_.size() / kBasisTile, m_flat_.data());
    last_context_ = context_;
    have_last_context_ = true;
  }
}

const float* Dancer::generate() {
  const int d = dims_.visible, h = dims_.hidden;
  prepare_frame();
  const dancer_kernels::Table& kern = *kernels_;
  const float* m = m_flat_.data();  // H x D
  start_from_previous(rng_, past_, d, options_.init_noise, v_);
  for (int it = 0; it < options_.gibbs_iterations; ++it) {
    x_ = b_hat_;
    kern.add_product(m, h, d, v_.data(), x_.data());
    sigmoid(x_);
    sample_binary(rng_, x_, uniforms_, h_);
    v_ = a_hat_;
    kern.add_transposed_product(m, h, d, h_.data(), v_.data());
  }
  x_ = b_hat_;
  kern.add_product(m, h, d, v_.data(), x_.data());
  sigmoid(x_);
  pose_ = a_hat_;
  kern.add_transposed_product(m, h, d, x_.data(), pose_.data());
  // A pose that overflowed must not poison the history forever: the mean pose (0) stands in.
  if (!pose_.allFinite()) pose_ = pose_.unaryExpr([](float x) { return std::isfinite(x) ? x : 0.0f; });
  if (options_.pose_limit > 0) pose_ = pose_.cwiseMax(-options_.pose_limit).cwiseMin(options_.pose_limit);
  push_history(past_, pose_);
  return pose_.data();
}

const float* Dancer::step(const float* context) {
  if (dims_.label_mode()) throw Error("dancer: the model is driven by labels: call step_label");
  if (context != context_.data()) std::copy(context, context + dims_.context, context_.data());
  return generate();
}

const float* Dancer::step_label(int label) {
  check_label(dims_, label);
  context_ = labels_.row(label).transpose();
  return generate();
}

ReferenceDancer::ReferenceDancer(const Fcrbm& model, DancerOptions options)
    : model_(model), options_(options), rng_(options.seed) {
  model.validate("dancer model");
  check_options(options);
  past_ = Eigen::VectorXf::Zero(model.dims.past());
  context_ = Eigen::VectorXf::Zero(model.dims.context);
}

void ReferenceDancer::seed_history(const float* frames, int frame_count) {
  check_history(model_.dims, frames, frame_count);
  std::copy(frames, frames + model_.dims.past(), past_.data());
  rng_.seed(options_.seed);
}

const float* ReferenceDancer::step(const float* context) {
  const FcrbmParams& p = model_.params;
  const int d = model_.dims.visible;
  std::copy(context, context + model_.dims.context, context_.data());
  gy_ = p.Wy.transpose() * context_;
  a_hat_ = p.a.col(0) + p.Av * ((p.Ap.transpose() * past_).cwiseProduct(p.Ay.transpose() * context_));
  b_hat_ = p.b.col(0) + p.Bh * ((p.Bp.transpose() * past_).cwiseProduct(p.By.transpose() * context_));
  start_from_previous(rng_, past_, d, options_.init_noise, v_);
  h_.resize(model_.dims.hidden);
  uniforms_.resize(model_.dims.hidden);
  for (int it = 0; it <= options_.gibbs_iterations; ++it) {
    factor_ = (p.Wv.transpose() * v_).cwiseProduct(gy_);
    x_ = b_hat_ + p.Wh * factor_;
    sigmoid(x_);
    const bool last = it == options_.gibbs_iterations;
    if (!last) sample_binary(rng_, x_, uniforms_, h_);
    factor_ = (p.Wh.transpose() * (last ? x_ : h_)).cwiseProduct(gy_);
    v_ = a_hat_ + p.Wv * factor_;
  }
  push_history(past_, v_);
  return v_.data();
}

const float* ReferenceDancer::step_label(int label) {
  check_label(model_.dims, label);
  const Eigen::VectorXf features = model_.params.L.row(label).transpose();
  return step(features.data());
}

}  // namespace groovenet
