#pragma once
// Real FFT of one fixed size, through Eigen's FFT module (kissfft backend, header-only, the same
// code natively and in WASM). Plans and work buffers are made in the constructor, so forward()
// and inverse() do not allocate.
#include <complex>
#include <cstddef>
#include <memory>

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
  // in: size()/2 + 1 bins; out: size() reals, unscaled (size() times the true inverse).
  void inverse(const std::complex<float>* in, float* out);

 private:
  struct Impl;
  std::size_t size_;
  std::unique_ptr<Impl> impl_;
};

}  // namespace groovenet
