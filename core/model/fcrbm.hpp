#pragma once
// The Factored Conditional RBM of Taylor & Hinton (ICML 2009), as used by GrooveNet
// (../shared/notes/references.md has the equations). Gaussian visible units (unit variance, the
// data is z-scored), binary hidden units, three factored interactions each gated by the context:
//   visible-hidden (Wv, Wh, Wy), past->visible (Ap, Ay, Av), past->hidden (Bp, By, Bh).
// The context is either real-valued (audio descriptors) or, in label mode, a one-hot label mapped
// to `context` features by the learned matrix L (labels x context).
//
// Frames are matrix *columns* throughout: a batch of B visible frames is D x B, its pasts are
// (N*D) x B with block n (rows n*D .. n*D+D-1) holding frame t-N+n (the newest is the last block).
#include <Eigen/Core>

#include <cstdint>
#include <string>

namespace groovenet {

struct FcrbmDims {
  int visible = 52;     // D
  int hidden = 500;     // H
  int factors = 500;    // F, visible-hidden interaction
  int factors_a = 500;  // past->visible interaction
  int factors_b = 500;  // past->hidden interaction
  int order = 30;       // N, frames of history
  int context = 84;     // K: descriptor dimension, or label-feature dimension in label mode
  int labels = 0;       // 0: real-valued context; > 0: one-hot labels of that many classes

  int past() const { return order * visible; }
  bool label_mode() const { return labels > 0; }
  // Throws groovenet::Error naming the first size that is not positive.
  void validate() const;
  bool operator==(const FcrbmDims& other) const;
};

// Which learning rate and whether weight decay apply (Taylor's settings differ per group).
enum class TensorGroup { bias, factor, a_factor, b_factor, label };

template <class Scalar>
struct FcrbmParamsT {
  using Matrix = Eigen::Matrix<Scalar, Eigen::Dynamic, Eigen::Dynamic>;
  Matrix a, b;             // visible bias D x 1, hidden bias H x 1
  Matrix Wv, Wh, Wy;       // D x F, H x F, K x F
  Matrix Ap, Ay, Av;       // ND x FA, K x FA, D x FA
  Matrix Bp, By, Bh;       // ND x FB, K x FB, H x FB
  Matrix L;                // labels x K (label mode), else 0 x 0

  // Visits every tensor with (name, matrix, group, is_vector) in the fixed file order.
  template <class Visitor>
  void for_each(Visitor&& visit) {
    visit("a", a, TensorGroup::bias, true);
    visit("b", b, TensorGroup::bias, true);
    visit("Wv", Wv, TensorGroup::factor, false);
    visit("Wh", Wh, TensorGroup::factor, false);
    visit("Wy", Wy, TensorGroup::factor, false);
    visit("Ap", Ap, TensorGroup::a_factor, false);
    visit("Ay", Ay, TensorGroup::a_factor, false);
    visit("Av", Av, TensorGroup::a_factor, false);
    visit("Bp", Bp, TensorGroup::b_factor, false);
    visit("By", By, TensorGroup::b_factor, false);
    visit("Bh", Bh, TensorGroup::b_factor, false);
    if (L.rows() > 0) visit("L", L, TensorGroup::label, false);
  }
  template <class Visitor>
  void for_each(Visitor&& visit) const {
    const_cast<FcrbmParamsT*>(this)->for_each(
        [&](const char* name, Matrix& m, TensorGroup g, bool v) { visit(name, static_cast<const Matrix&>(m), g, v); });
  }

  // All tensors zero with the shapes of `dims`.
  static FcrbmParamsT zeros(const FcrbmDims& dims);

  template <class Other>
  FcrbmParamsT<Other> cast() const {
    FcrbmParamsT<Other> out;
    out.a = a.template cast<Other>(); out.b = b.template cast<Other>();
    out.Wv = Wv.template cast<Other>(); out.Wh = Wh.template cast<Other>(); out.Wy = Wy.template cast<Other>();
    out.Ap = Ap.template cast<Other>(); out.Ay = Ay.template cast<Other>(); out.Av = Av.template cast<Other>();
    out.Bp = Bp.template cast<Other>(); out.By = By.template cast<Other>(); out.Bh = Bh.template cast<Other>();
    out.L = L.template cast<Other>();
    return out;
  }
  std::size_t parameter_count() const;
};

using FcrbmParams = FcrbmParamsT<float>;

struct Fcrbm {
  FcrbmDims dims;
  FcrbmParams params;

  // Taylor's initialisation: weights 0.01 * N(0, 1), biases 0, from our own deterministic Rng.
  static Fcrbm initialised(const FcrbmDims& dims, std::uint32_t seed, float scale = 0.01f);
  // Throws groovenet::Error if a tensor's shape does not match dims ("tensor 'Wh' has shape ...").
  void validate(const std::string& source = "model") const;
};

std::string shape_string(Eigen::Index rows, Eigen::Index cols, bool is_vector);

}  // namespace groovenet
