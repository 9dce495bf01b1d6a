// EvenRealTransform against RealFft of the mirrored sequence (what YIN and the pitch salience
// computed before it), and RealFft against a direct DFT.
#include "audio/real_fft.hpp"

#include <doctest/doctest.h>

#include <cmath>
#include <complex>
#include <vector>

using namespace groovenet;

TEST_CASE("EvenRealTransform equals the real FFT of the mirrored sequence") {
  for (std::size_t half : {4u, 6u, 10u, 1000u, 1500u, 1620u}) {
    std::vector<float> x(half + 1), mirrored(2 * half);
    for (std::size_t j = 0; j <= half; ++j) x[j] = float(std::sin(0.37 * double(j)) + 0.5 * std::cos(1.3 * double(j * j % 17)));
    for (std::size_t j = 0; j < 2 * half; ++j) mirrored[j] = x[j <= half ? j : 2 * half - j];
    RealFft fft(2 * half);
    std::vector<std::complex<float>> bins(half + 1);
    fft.forward(mirrored.data(), bins.data());
    EvenRealTransform even(half);
    std::vector<float> out(half + 1);
    even.forward(x.data(), out.data());
    double worst = 0, scale = 0;
    for (std::size_t k = 0; k <= half; ++k) {
      worst = std::max(worst, std::abs(double(out[k]) - double(bins[k].real())));
      scale = std::max(scale, std::abs(double(bins[k].real())));
    }
    INFO("half " << half << ": worst " << worst << " of " << scale);
    CHECK(worst <= 2e-6 * scale * std::log2(double(half)));
  }
}

TEST_CASE("RealFft forward equals a direct DFT") {
  // Stockham radices 2, 3, 4, 5 (the sizes fast_fft_size gives, 3240 at 48 kHz and 3000 at
  // 44.1 kHz among them), and kissfft for sizes with another prime (14: 7; 44: 11).
  for (std::size_t n : {4u, 8u, 12u, 14u, 20u, 44u, 60u, 96u, 2000u, 3000u, 3240u}) {
    std::vector<float> x(n);
    for (std::size_t j = 0; j < n; ++j) x[j] = float(std::sin(0.9 * double(j)) + 0.1 * double(j % 7));
    RealFft fft(n);
    std::vector<std::complex<float>> bins(n / 2 + 1);
    fft.forward(x.data(), bins.data());
    double worst = 0;
    for (std::size_t k = 0; k <= n / 2; ++k) {
      std::complex<double> sum = 0;
      for (std::size_t j = 0; j < n; ++j)
        sum += double(x[j]) * std::polar(1.0, -2.0 * 3.14159265358979323846 * double(j * k % n) / double(n));
      worst = std::max(worst, std::abs(std::complex<double>(bins[k]) - sum));
    }
    INFO("n " << n << ": worst " << worst);
    CHECK(worst < 2e-6 * double(n));
  }
}
