// Benchmark kernel with the shapes of one FCRBM generation step in the paper's configuration
// (D = 52 visible, H = 500 hidden, F = 500 factors, order N = 30, 30 Gibbs iterations, 84-d
// context). It exists to choose the WASM SIMD path (bench/README.md): the same source is built
// natively and with each GROOVENET_WASM_SIMD setting and run side by side by
// scripts/bench-wasm-simd. It is not the model: core/ has that.
#include <Eigen/Core>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <random>
#include <vector>

namespace {
using Matrix = Eigen::Matrix<float, Eigen::Dynamic, Eigen::Dynamic>;
using Vector = Eigen::VectorXf;

constexpr int kVisible = 52, kHidden = 500, kFactors = 500, kOrder = 30, kContext = 84, kGibbs = 30;

Matrix random_matrix(std::mt19937& rng, int rows, int cols) {
  // Uniform in [-0.01, 0.01] from raw mt19937 bits, identical natively and in WASM.
  Matrix m(rows, cols);
  for (int j = 0; j < cols; ++j)
    for (int i = 0; i < rows; ++i) m(i, j) = (float(rng() >> 8) / float(1 << 24) - 0.5f) * 0.02f;
  return m;
}

struct Kernel {
  Matrix wv, wh, wy, ap, ay, av, bp, by, bh;
  Vector a, b, past, context, v, h, factor, gate, dyn_a, dyn_b;

  explicit Kernel(std::mt19937& rng)
      : wv(random_matrix(rng, kVisible, kFactors)), wh(random_matrix(rng, kHidden, kFactors)),
        wy(random_matrix(rng, kContext, kFactors)), ap(random_matrix(rng, kOrder * kVisible, kFactors)),
        ay(random_matrix(rng, kContext, kFactors)), av(random_matrix(rng, kVisible, kFactors)),
        bp(random_matrix(rng, kOrder * kVisible, kFactors)), by(random_matrix(rng, kContext, kFactors)),
        bh(random_matrix(rng, kHidden, kFactors)), a(Vector::Zero(kVisible)), b(Vector::Zero(kHidden)),
        past(random_matrix(rng, kOrder * kVisible, 1)), context(random_matrix(rng, kContext, 1)),
        v(kVisible), h(kHidden), factor(kFactors), gate(kFactors), dyn_a(kVisible), dyn_b(kHidden) {}

  float step() {
    // Dynamic biases from the past, gated by the context.
    dyn_a.noalias() = a + av * ((ap.transpose() * past).cwiseProduct(ay.transpose() * context));
    dyn_b.noalias() = b + bh * ((bp.transpose() * past).cwiseProduct(by.transpose() * context));
    gate.noalias() = wy.transpose() * context;
    v = past.tail(kVisible);
    for (int it = 0; it < kGibbs; ++it) {
      factor.noalias() = (wv.transpose() * v).cwiseProduct(gate);
      h.noalias() = dyn_b + wh * factor;
      h = (1.0f + (-h.array()).exp()).inverse().matrix();
      factor.noalias() = (wh.transpose() * h).cwiseProduct(gate);
      v.noalias() = dyn_a + wv * factor;
    }
    past.head(past.size() - kVisible) = past.tail(past.size() - kVisible).eval();
    past.tail(kVisible) = v;
    return v.sum();
  }
};
}  // namespace

int main(int argc, char** argv) {
  const int frames = argc > 1 ? std::atoi(argv[1]) : 300;
  const int rounds = argc > 2 ? std::atoi(argv[2]) : 7;
  std::mt19937 rng(1234);
  Kernel kernel(rng);
  float checksum = 0;
  for (int i = 0; i < 20; ++i) checksum += kernel.step();  // warm-up
  std::vector<double> per_frame_ms;
  for (int r = 0; r < rounds; ++r) {
    const auto start = std::chrono::steady_clock::now();
    for (int i = 0; i < frames; ++i) checksum += kernel.step();
    const std::chrono::duration<double, std::milli> elapsed = std::chrono::steady_clock::now() - start;
    per_frame_ms.push_back(elapsed.count() / frames);
  }
  std::sort(per_frame_ms.begin(), per_frame_ms.end());
  std::printf("factored kernel (D=%d H=%d F=%d N=%d, %d Gibbs): median %.4f ms/frame, min %.4f, max %.4f"
              " over %d rounds of %d frames (checksum %.6g)\n",
              kVisible, kHidden, kFactors, kOrder, kGibbs, per_frame_ms[per_frame_ms.size() / 2],
              per_frame_ms.front(), per_frame_ms.back(), rounds, frames, double(checksum));
  return 0;
}
