#pragma once
// Real FFT of one fixed size, the same code natively and in WASM: a Stockham FFT of radices 2, 3,
// 4 and 5 (real_fft.cpp) for sizes made of those primes (fast_fft_size() gives only such sizes),
// Eigen's kissfft for any other even size. Plans and work buffers are made in the constructor,
// so forward() does not allocate.
#include <complex>
#include <cstddef>
#include <memory>
#include <vector>

namespace groovenet {

class RealFft {
 public:
  explicit RealFft(std::size_t size);  // size: even
  ~RealFft();
  RealFft(const RealFft&) = delete;
  RealFft& operator=(const RealFft&) = delete;

  std::size_t size() const { return size_; }
  // in: size() reals; out: size()/2 + 1 bins (the half spectrum), unscaled.
  void forward(const float* in, std::complex<float>* out);

 private:
  struct Impl;
  std::size_t size_;
  std::unique_ptr<Impl> impl_;
};

// The transform of a real, even sequence of length 2N (x_0 .. x_N, then x_{N-1} .. x_1): real,
// and even again, so only X_0 .. X_N are given:
//   X_k = x_0 + (-1)^k x_N + 2 sum_{j=1}^{N-1} x_j cos(pi j k / N),
// which is what RealFft(2N).forward returns (imaginary parts 0) for the mirrored sequence, at
// half its cost: one real FFT of length N (the DCT-I algorithm of Numerical Recipes' cosft1).
// YIN through the FFT and the spectrum's autocorrelation are transforms of this kind.
class EvenRealTransform {
 public:
  explicit EvenRealTransform(std::size_t half);  // N: even, at least 4
  std::size_t half() const { return half_; }
  // in: N + 1 values x_0 .. x_N; out: N + 1 values X_0 .. X_N (may not alias in).
  void forward(const float* in, float* out);

 private:
  std::size_t half_;
  RealFft fft_;
  std::vector<float> sines_;    // sin(pi j / N), j < N
  std::vector<float> cosines_;  // cos(pi j / N), j < N
  std::vector<float> folded_;
  std::vector<std::complex<float>> bins_;
};

}  // namespace groovenet
