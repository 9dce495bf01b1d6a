#pragma once
// Real-time generation: a Dancer holds a motion history and turns one context frame (a
// descriptor frame, or a label) into the next pose. Per step (Taylor's generation):
//   v <- v_{t-1} + init_noise * N(0,1);
//   repeat gibbs_iterations: h ~ Bernoulli(sigmoid(b_hat + Wh((Wv'v) .* gy))); v <- E[v | h];
//   final mean-field pass: v_t = E[v | sigmoid(b_hat + ...)].
//
// The algebra is reorganised, not the model: for one frame the gate gy = Wy'y is constant, so
// the visible->hidden map is one H x D matrix M = Wh diag(gy) Wv' (rank <= D), used as M v and
// M'h inside the Gibbs loop (2*H*D multiply-adds per iteration instead of 2*F*(H+D)). M is
// linear in y: M = sum_k y_k M_k, and the K matrices M_k are computed once in the constructor,
// so a frame pays K*H*D for M, and nothing when the context is unchanged (labels).
// Buffers are allocated in the constructor; step() allocates nothing.
#include "model/fcrbm.hpp"
#include "model/rng.hpp"

#include <Eigen/Core>

#include <cstdint>
#include <vector>

namespace groovenet {
namespace dancer_kernels {
struct Table;
}

struct DancerOptions {
  int gibbs_iterations = 30;
  float init_noise = 0.05f;
  std::uint32_t seed = 1;
  // Each generated value is clipped to [-pose_limit, pose_limit] (z-scored units) before it joins
  // the history, so that one wild frame cannot feed a runaway; 0 turns the clip off. Real poses
  // lie well inside 5 standard deviations.
  float pose_limit = 0.0f;
};

class Dancer {
 public:
  Dancer(const Fcrbm& model, DancerOptions options = {});

  // Sets the history from `order` frames, column-major D x N, oldest first; reseeds the Rng.
  void seed_history(const float* frames, int frame_count);
  // Restarts the random draws from `seed` (seed_history restarts them from options().seed).
  void reseed(std::uint32_t seed) { rng_.seed(seed); }
  // Real-valued context: K values. Returns the new pose (D values), valid until the next step.
  const float* step(const float* context);
  // Label mode.
  const float* step_label(int label);

  float* context_input() { return context_.data(); }  // for callers that write in place
  const float* pose() const { return pose_.data(); }
  const float* history() const { return past_.data(); }
  const FcrbmDims& dims() const { return dims_; }
  const DancerOptions& options() const { return options_; }

 private:
  void prepare_frame();  // from past_ and context_: M, a_hat, b_hat
  const float* generate();

  FcrbmDims dims_;
  DancerOptions options_;
  Rng rng_;
  Eigen::VectorXf a_, b_;
  Eigen::MatrixXf av_, bh_;             // D x FA, H x FB
  Eigen::MatrixXf past_factors_;        // ND x (FA + FB): [Ap Bp]
  Eigen::MatrixXf context_factors_;     // K x (FA + FB): [Ay By]
  // The K matrices M_k (each H x D, column-major), interleaved in tiles so that M = sum_k y_k M_k
  // is one contiguous stream: tile t holds entries [t*kBasisTile, (t+1)*kBasisTile) of every M_k,
  // k after k (K * kBasisTile floats). The product streams 4*K*H*D bytes (8.7 MB in the paper's
  // configuration) per frame and is bound by memory bandwidth; the tiled form keeps kBasisTile
  // accumulators in registers and reads each byte once, in order (bench/README.md: faster than
  // Eigen's row-major product with its short rows and horizontal sums, natively and in WASM).
  static constexpr int kBasisTile = 32;  // dancer_kernels::kTile
  std::vector<float> basis_tiles_;
  // The loops over the basis, the factors and M (dancer_kernels.hpp: AVX2 + FMA where the CPU has
  // them).
  const dancer_kernels::Table* kernels_;
  Eigen::MatrixXf labels_;              // labels x K (label mode)
  // Per-frame state.
  Eigen::VectorXf past_, context_, last_context_, projected_, gated_, m_flat_;
  Eigen::VectorXf a_hat_, b_hat_, v_, x_, h_, uniforms_, pose_;
  bool have_last_context_ = false;
};

// The same generation in the model's factored form, with the same random draws: the reference
// that tests compare the Dancer against and that `groovenet bench` times as the naive step.
class ReferenceDancer {
 public:
  ReferenceDancer(const Fcrbm& model, DancerOptions options = {});
  void seed_history(const float* frames, int frame_count);
  const float* step(const float* context);
  const float* step_label(int label);

 private:
  const Fcrbm& model_;
  DancerOptions options_;
  Rng rng_;
  Eigen::VectorXf past_, context_, gy_, a_hat_, b_hat_, factor_, v_, x_, h_, uniforms_;
};

}  // namespace groovenet
