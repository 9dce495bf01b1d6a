#include "audio/real_fft.hpp"

#include "util/error.hpp"

#include <unsupported/Eigen/FFT>

#include <vector>

namespace groovenet {

struct RealFft::Impl {
  Eigen::FFT<float> fft;
};

RealFft::RealFft(std::size_t size) : size_(size), impl_(std::make_unique<Impl>()) {
  if (size < 4 || size % 2 != 0) throw Error("fft: size must be even and at least 4");
  impl_->fft.SetFlag(Eigen::FFT<float>::HalfSpectrum);
  impl_->fft.SetFlag(Eigen::FFT<float>::Unscaled);
  // One transform each way builds the plan and sizes kissfft's work buffers now, not per frame.
  std::vector<float> reals(size, 0.0f);
  std::vector<std::complex<float>> bins(size / 2 + 1);
  forward(reals.data(), bins.data());
  inverse(bins.data(), reals.data());
}

RealFft::~RealFft() = default;

void RealFft::forward(const float* in, std::complex<float>* out) {
  impl_->fft.fwd(out, in, Eigen::Index(size_));
}

void RealFft::inverse(const std::complex<float>* in, float* out) {
  impl_->fft.inv(out, in, Eigen::Index(size_));
}

}  // namespace groovenet
