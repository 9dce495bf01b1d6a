#pragma once
// The per-frame loops of FrameAnalyzer over its float arrays (window, spectrum, power spectrum):
// sums, each split into independent partial sums so that the adds overlap and run several at a
// time (util/lane4.hpp, util/lane2d.hpp) instead of as one serial chain, and the two
// element-wise passes that feed them (magnitudes, squares). The sums differ from serial ones in
// the last bits only (the double ones are at least as accurate); the element-wise passes give
// the same bits as scalar code.
#include <complex>
#include <cstddef>

namespace groovenet {

// sum x_i, in double.
double sum_double(const float* x, std::size_t n);
// sum x_i^2, each square and the sum in double.
double sum_squares_double(const float* x, std::size_t n);
// sum x_i y_i, each product and the sum in double.
double dot_double(const float* x, const float* y, std::size_t n);
// sum (x_i - y_i)^2, in double.
double squared_distance_double(const float* x, const float* y, std::size_t n);
// sum x_i, in float.
float sum_float(const float* x, std::size_t n);
// sum x_i y_i, in float.
float dot_float(const float* x, const float* y, std::size_t n);
// The first k with sum_{i <= k} x_i^2 (double) >= cutoff, or n if there is none. The running
// sum moves on by blocks; only the block that may hold the crossing is summed value by value.
std::size_t first_cumulative_crossing(const float* x, std::size_t n, double cutoff);
// magnitude_k = |bins_k| (the square root of the sum of squares), returns the largest.
float magnitudes(const std::complex<float>* bins, float* magnitude, std::size_t n);
// out_i = x_i^2 (float), for the power spectrum that several descriptors share.
void squares(const float* x, float* out, std::size_t n);
// The first-pass sums of a magnitude spectrum's shape: sum x_k, sum k x_k, sum x_k^2 (double).
struct ShapeSums {
  double norm = 0.0;
  double weighted = 0.0;
  double energy = 0.0;
};
ShapeSums shape_sums(const float* x, std::size_t n);
// Central moments about c of the distribution x_k at positions k * scale: sum v^2 x, sum v^3 x,
// sum v^4 x with v = k * scale - c (double).
struct Moments {
  double m2 = 0.0;
  double m3 = 0.0;
  double m4 = 0.0;
};
Moments central_moments(const float* x, std::size_t n, double scale, double c);

}  // namespace groovenet
