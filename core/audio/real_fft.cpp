#include "audio/real_fft.hpp"

#include "audio/spectrum_sums.hpp"
#include "util/error.hpp"
#include "util/lane4.hpp"

#include <unsupported/Eigen/FFT>

#include <cmath>
#include <vector>

namespace groovenet {
namespace {
constexpr double kPi = 3.14159265358979323846;

// Radices of a size made of 2, 3 and 5 (4 first, then 2, 3, 5), or empty if another prime divides it.
std::vector<int> radices_of(std::size_t n) {
  std::vector<int> radices;
  while (n % 4 == 0) radices.push_back(4), n /= 4;
  while (n % 2 == 0) radices.push_back(2), n /= 2;
  while (n % 3 == 0) radices.push_back(3), n /= 3;
  while (n % 5 == 0) radices.push_back(5), n /= 5;
  if (n != 1) radices.clear();
  return radices;
}
}  // namespace

// The complex FFT of length M = size / 2 on split real and imaginary arrays, by the Stockham
// autosort algorithm (decimation in frequency, radices 4, 2, 3 and 5): each stage reads one
// buffer and writes the other, with unit-stride inner loops over the s transforms of the stage
// that the compiler vectorises (SSE2, AVX, WASM SIMD128). The real transform of length 2M
// follows from it by the usual split of even and odd samples. Eigen's kissfft serves sizes with
// other prime factors.
struct RealFft::Impl {
  struct Stage {
    int radix;
    std::size_t m;       // butterflies per stride: the stage's length over its radix
    std::size_t stride;  // s: transforms interleaved at this stage
    std::size_t twiddle_offset;
  };
  std::size_t half = 0;
  std::vector<Stage> stages;
  std::vector<float> twiddle_re, twiddle_im;  // per stage: m x (radix - 1)
  std::vector<float> first_re, first_im;      // a radix-4 first stage's twiddles by r, then j
  std::vector<float> split_re, split_im;      // M: e^{-2 pi i k / size}, for the real split
  std::vector<float> re[2], im[2];
  bool use_kiss = false;
  Eigen::FFT<float> kiss;

  void complex_forward(const float* in, std::size_t& result);
};

namespace {
// Loads, stores and constants for the butterfly, one float or four (util/lane4.hpp) at a time.
template <class T>
struct Lanes;
template <>
struct Lanes<float> {
  static float splat(float c) { return c; }
  static float load(const float* p) { return *p; }
  static void store(float* p, float v) { *p = v; }
};
template <>
struct Lanes<Lane4> {
  static Lane4 splat(float c) { return splat4(c); }
  static Lane4 load(const float* p) { return load4(p); }
  static void store(float* p, Lane4 v) { store4(p, v); }
};

// The DFT of P points (a_r + i a_i) into o_r + i o_i, for one transform or four side by side:
// the same operations in the same order either way, so both give the same bits.
template <int P, class T>
inline void dft(const T* a_r, const T* a_i, T* o_r, T* o_i) {
  using L = Lanes<T>;
  if constexpr (P == 2) {
    o_r[0] = a_r[0] + a_r[1], o_i[0] = a_i[0] + a_i[1];
    o_r[1] = a_r[0] - a_r[1], o_i[1] = a_i[0] - a_i[1];
  } else if constexpr (P == 3) {
    const T c3 = L::splat(-0.5f), s3 = L::splat(0.86602540378443864676f);  // e^{-2 pi i / 3} = c3 - i s3
    const T tr = a_r[1] + a_r[2], ti = a_i[1] + a_i[2];
    const T ur = a_r[0] + c3 * tr, ui = a_i[0] + c3 * ti;
    const T vr = s3 * (a_i[1] - a_i[2]), vi = -s3 * (a_r[1] - a_r[2]);  // -i s3 (a1 - a2)
    o_r[0] = a_r[0] + tr, o_i[0] = a_i[0] + ti;
    o_r[1] = ur + vr, o_i[1] = ui + vi;
    o_r[2] = ur - vr, o_i[2] = ui - vi;
  } else if constexpr (P == 4) {
    const T t0r = a_r[0] + a_r[2], t0i = a_i[0] + a_i[2];
    const T t1r = a_r[0] - a_r[2], t1i = a_i[0] - a_i[2];
    const T t2r = a_r[1] + a_r[3], t2i = a_i[1] + a_i[3];
    const T t3r = a_i[1] - a_i[3], t3i = a_r[3] - a_r[1];  // -i (a1 - a3)
    o_r[0] = t0r + t2r, o_i[0] = t0i + t2i;
    o_r[2] = t0r - t2r, o_i[2] = t0i - t2i;
    o_r[1] = t1r + t3r, o_i[1] = t1i + t3i;
    o_r[3] = t1r - t3r, o_i[3] = t1i - t3i;
  } else {  // P == 5
    const T c51 = L::splat(0.30901699437494742410f), c52 = L::splat(-0.80901699437494742410f);  // cos(2 pi / 5), cos(4 pi / 5)
    const T s51 = L::splat(0.95105651629515357212f), s52 = L::splat(0.58778525229247312917f);   // sin(2 pi / 5), sin(4 pi / 5)
    const T t1r = a_r[1] + a_r[4], t1i = a_i[1] + a_i[4];
    const T t2r = a_r[2] + a_r[3], t2i = a_i[2] + a_i[3];
    const T t3r = a_r[1] - a_r[4], t3i = a_i[1] - a_i[4];
    const T t4r = a_r[2] - a_r[3], t4i = a_i[2] - a_i[3];
    const T u1r = a_r[0] + c51 * t1r + c52 * t2r, u1i = a_i[0] + c51 * t1i + c52 * t2i;
    const T u2r = a_r[0] + c52 * t1r + c51 * t2r, u2i = a_i[0] + c52 * t1i + c51 * t2i;
    const T v1r = s51 * t3i + s52 * t4i, v1i = -(s51 * t3r + s52 * t4r);  // -i (s51 t3 + s52 t4)
    const T v2r = s52 * t3i - s51 * t4i, v2i = -(s52 * t3r - s51 * t4r);  // -i (s52 t3 - s51 t4)
    o_r[0] = a_r[0] + t1r + t2r, o_i[0] = a_i[0] + t1i + t2i;
    o_r[1] = u1r + v1r, o_i[1] = u1i + v1i;
    o_r[4] = u1r - v1r, o_i[4] = u1i - v1i;
    o_r[2] = u2r + v2r, o_i[2] = u2i + v2i;
    o_r[3] = u2r - v2r, o_i[3] = u2i - v2i;
  }
}

// Butterfly j of a stage for transforms q .. q + lanes: reads x[in + r in_step + q], writes
// y[out + r s + q] = w^r DFT_P(a)_r.
template <int P, class T>
inline void butterfly(const float* __restrict xr, const float* __restrict xi, float* __restrict yr,
                      float* __restrict yi, std::size_t in, std::size_t in_step, std::size_t out, std::size_t s,
                      const float* wr, const float* wi) {
  using L = Lanes<T>;
  T a_r[P], a_i[P], o_r[P], o_i[P];
#pragma GCC unroll 5
  for (int r = 0; r < P; ++r) a_r[r] = L::load(xr + in + r * in_step), a_i[r] = L::load(xi + in + r * in_step);
  dft<P, T>(a_r, a_i, o_r, o_i);
  L::store(yr + out, o_r[0]), L::store(yi + out, o_i[0]);
#pragma GCC unroll 5
  for (int r = 1; r < P; ++r) {
    const T w_r = L::splat(wr[r]), w_i = L::splat(wi[r]);
    L::store(yr + out + r * s, o_r[r] * w_r - o_i[r] * w_i);
    L::store(yi + out + r * s, o_r[r] * w_i + o_i[r] * w_r);
  }
}

// One Stockham stage of radix P: for each of the m butterflies j and each of the s interleaved
// transforms q, a_r = x[s (j + r m) + q] -> y[s (P j + r) + q] = w^{j r} DFT_P(a)_r. The q loop
// runs four transforms at a time (the compiler left the radix-3 and radix-5 loops scalar when it
// had to find that itself), then the remainder one by one.
template <int P>
void stockham_stage(std::size_t m, std::size_t s, const float* __restrict twr, const float* __restrict twi,
                    const float* __restrict xr, const float* __restrict xi, float* __restrict yr,
                    float* __restrict yi) {
  for (std::size_t j = 0; j < m; ++j) {
    float wr[P], wi[P];
#pragma GCC unroll 5
    for (int r = 1; r < P; ++r) wr[r] = twr[j * (P - 1) + r - 1], wi[r] = twi[j * (P - 1) + r - 1];
    const std::size_t in = s * j, in_step = s * m, out = s * P * j;
    std::size_t q = 0;
    for (; q + 4 <= s; q += 4) butterfly<P, Lane4>(xr, xi, yr, yi, in + q, in_step, out + q, s, wr, wi);
    if (q < s && s >= 4) {
      // The last four transforms, overlapping ones just done: y is not x, so those are only
      // written again with the same values (strides of 2 mod 4, as in the FFT of 810 points,
      // would otherwise leave two of every six transforms scalar).
      butterfly<P, Lane4>(xr, xi, yr, yi, in + s - 4, in_step, out + s - 4, s, wr, wi);
    } else {
      for (; q < s; ++q) butterfly<P, float>(xr, xi, yr, yi, in + q, in_step, out + q, s, wr, wi);
    }
  }
}
// Lanes 0, 1 (half 0) or 2, 3 (half 1) of a and b, alternating: a0 b0 a1 b1 or a2 b2 a3 b3.
Lane4 interleave(Lane4 a, Lane4 b, int half) {
  return half == 0 ? __builtin_shufflevector(a, b, 0, 4, 1, 5) : __builtin_shufflevector(a, b, 2, 6, 3, 7);
}
// The first stage when it is radix 2 (stride 1, m butterflies of one transform each): four
// butterflies j .. j + 3 in the lanes, their outputs y[2 j + r] interleaved into place. The
// twiddles w^j lie at [j] already; the arithmetic per value is the scalar stage's.
void first_stage_radix2(std::size_t m, const float* __restrict twr, const float* __restrict twi,
                        const float* __restrict xr, const float* __restrict xi, float* __restrict yr,
                        float* __restrict yi) {
  std::size_t j = 0;
  for (; j + 4 <= m; j += 4) {
    Lane4 a_r[2], a_i[2], o_r[2], o_i[2];
    for (int r = 0; r < 2; ++r) a_r[r] = load4(xr + j + r * m), a_i[r] = load4(xi + j + r * m);
    dft<2, Lane4>(a_r, a_i, o_r, o_i);
    const Lane4 w_r = load4(twr + j), w_i = load4(twi + j);
    const Lane4 t_r = o_r[1] * w_r - o_i[1] * w_i, t_i = o_r[1] * w_i + o_i[1] * w_r;
    store4(yr + 2 * j, interleave(o_r[0], t_r, 0)), store4(yr + 2 * j + 4, interleave(o_r[0], t_r, 1));
    store4(yi + 2 * j, interleave(o_i[0], t_i, 0)), store4(yi + 2 * j + 4, interleave(o_i[0], t_i, 1));
  }
  for (; j < m; ++j) {
    float wr[2], wi[2];
    wr[1] = twr[j], wi[1] = twi[j];
    butterfly<2, float>(xr, xi, yr, yi, j, m, 2 * j, 1, wr, wi);
  }
}
// The first stage when it is radix 4 (stride 1): the q loop has one transform, so the four
// lanes run four butterflies j .. j + 3 instead. Their outputs y[4 j + r] are a 4 x 4 transpose
// of the lanes away from four contiguous stores. twr/twi are this stage's twiddles by r then j
// (w^{j r} at [(r - 1) m + j]), so that four j load at once; the arithmetic per value is the
// scalar stage's.
void transpose4(Lane4 (&v)[4]) {
  const Lane4 t0 = interleave(v[0], v[1], 0), t1 = interleave(v[0], v[1], 1);
  const Lane4 t2 = interleave(v[2], v[3], 0), t3 = interleave(v[2], v[3], 1);
  v[0] = __builtin_shufflevector(t0, t2, 0, 1, 4, 5), v[1] = __builtin_shufflevector(t0, t2, 2, 3, 6, 7);
  v[2] = __builtin_shufflevector(t1, t3, 0, 1, 4, 5), v[3] = __builtin_shufflevector(t1, t3, 2, 3, 6, 7);
}
void first_stage_radix4(std::size_t m, const float* __restrict by_r_re, const float* __restrict by_r_im,
                        const float* __restrict twr, const float* __restrict twi, const float* __restrict xr,
                        const float* __restrict xi, float* __restrict yr, float* __restrict yi) {
  std::size_t j = 0;
  for (; j + 4 <= m; j += 4) {
    Lane4 a_r[4], a_i[4], o_r[4], o_i[4];
    for (int r = 0; r < 4; ++r) a_r[r] = load4(xr + j + r * m), a_i[r] = load4(xi + j + r * m);
    dft<4, Lane4>(a_r, a_i, o_r, o_i);
    for (int r = 1; r < 4; ++r) {
      const Lane4 w_r = load4(by_r_re + (r - 1) * m + j), w_i = load4(by_r_im + (r - 1) * m + j);
      const Lane4 t_r = o_r[r] * w_r - o_i[r] * w_i, t_i = o_r[r] * w_i + o_i[r] * w_r;
      o_r[r] = t_r, o_i[r] = t_i;
    }
    transpose4(o_r);
    transpose4(o_i);
    for (int k = 0; k < 4; ++k) store4(yr + 4 * (j + k), o_r[k]), store4(yi + 4 * (j + k), o_i[k]);
  }
  for (; j < m; ++j) {
    float wr[4], wi[4];
    for (int r = 1; r < 4; ++r) wr[r] = twr[j * 3 + r - 1], wi[r] = twi[j * 3 + r - 1];
    butterfly<4, float>(xr, xi, yr, yi, j, m, 4 * j, 1, wr, wi);
  }
}
}  // namespace

// The complex FFT of z_k = in[2k] + i in[2k + 1]; `result` gets the buffer (0 or 1) it ends in.
void RealFft::Impl::complex_forward(const float* in, std::size_t& result) {
  for (std::size_t k = 0; k < half; ++k) re[0][k] = in[2 * k], im[0][k] = in[2 * k + 1];
  std::size_t from = 0;
  for (const Stage& st : stages) {
    const float *xr = re[from].data(), *xi = im[from].data();
    float *yr = re[1 - from].data(), *yi = im[1 - from].data();
    const float* twr = twiddle_re.data() + st.twiddle_offset;
    const float* twi = twiddle_im.data() + st.twiddle_offset;
    switch (st.stride == 1 && (st.radix == 4 || st.radix == 2) ? -st.radix : st.radix) {
      case -4: first_stage_radix4(st.m, first_re.data(), first_im.data(), twr, twi, xr, xi, yr, yi); break;
      case -2: first_stage_radix2(st.m, twr, twi, xr, xi, yr, yi); break;
      case 2: stockham_stage<2>(st.m, st.stride, twr, twi, xr, xi, yr, yi); break;
      case 3: stockham_stage<3>(st.m, st.stride, twr, twi, xr, xi, yr, yi); break;
      case 4: stockham_stage<4>(st.m, st.stride, twr, twi, xr, xi, yr, yi); break;
      default: stockham_stage<5>(st.m, st.stride, twr, twi, xr, xi, yr, yi); break;
    }
    from = 1 - from;
  }
  result = from;
}

RealFft::RealFft(std::size_t size) : size_(size), impl_(std::make_unique<Impl>()) {
  if (size < 4 || size % 2 != 0) throw Error("fft: size must be even and at least 4");
  Impl& f = *impl_;
  f.half = size / 2;
  const std::vector<int> radices = radices_of(f.half);
  f.use_kiss = radices.empty() && f.half > 1;
  if (f.use_kiss) {
    f.kiss.SetFlag(Eigen::FFT<float>::HalfSpectrum);
    f.kiss.SetFlag(Eigen::FFT<float>::Unscaled);
    // One transform builds the plan and sizes kissfft's work buffers now, not per frame.
    std::vector<float> reals(size, 0.0f);
    std::vector<std::complex<float>> bins(size / 2 + 1);
    forward(reals.data(), bins.data());
    return;
  }
  std::size_t length = f.half, stride = 1;
  for (int p : radices) {
    const std::size_t m = length / std::size_t(p);
    f.stages.push_back({p, m, stride, f.twiddle_re.size()});
    for (std::size_t j = 0; j < m; ++j)
      for (int r = 1; r < p; ++r) {
        const double angle = -2.0 * kPi * double(j) * double(r) / double(length);
        f.twiddle_re.push_back(float(std::cos(angle)));
        f.twiddle_im.push_back(float(std::sin(angle)));
      }
    length = m;
    stride *= std::size_t(p);
  }
  if (!f.stages.empty() && f.stages[0].radix == 4) {
    const std::size_t m = f.stages[0].m;
    f.first_re.resize(3 * m), f.first_im.resize(3 * m);
    for (std::size_t j = 0; j < m; ++j)
      for (int r = 1; r < 4; ++r) {
        f.first_re[std::size_t(r - 1) * m + j] = f.twiddle_re[j * 3 + std::size_t(r) - 1];
        f.first_im[std::size_t(r - 1) * m + j] = f.twiddle_im[j * 3 + std::size_t(r) - 1];
      }
  }
  f.split_re.resize(f.half);
  f.split_im.resize(f.half);
  for (std::size_t k = 0; k < f.half; ++k) {
    const double angle = -2.0 * kPi * double(k) / double(size);
    f.split_re[k] = float(std::cos(angle));
    f.split_im[k] = float(std::sin(angle));
  }
  for (int b = 0; b < 2; ++b) f.re[b].assign(f.half, 0.0f), f.im[b].assign(f.half, 0.0f);
}

RealFft::~RealFft() = default;

void RealFft::forward(const float* in, std::complex<float>* out) {
  Impl& f = *impl_;
  if (f.use_kiss) {
    f.kiss.fwd(out, in, Eigen::Index(size_));
    return;
  }
  std::size_t b = 0;
  f.complex_forward(in, b);
  const float* zr = f.re[b].data();
  const float* zi = f.im[b].data();
  const std::size_t m = f.half;
  // X_k = E_k + w^k O_k with E = (Z_k + conj Z_{M-k}) / 2, O = -i (Z_k - conj Z_{M-k}) / 2.
  out[0] = {zr[0] + zi[0], 0.0f};
  out[m] = {zr[0] - zi[0], 0.0f};
  for (std::size_t k = 1; k < m; ++k) {
    const float ar = zr[k], ai = zi[k], br = zr[m - k], bi = -zi[m - k];  // Z_k, conj Z_{M-k}
    const float er = 0.5f * (ar + br), ei = 0.5f * (ai + bi);
    const float or_ = 0.5f * (ai - bi), oi = -0.5f * (ar - br);
    const float wr = f.split_re[k], wi = f.split_im[k];
    out[k] = {er + or_ * wr - oi * wi, ei + or_ * wi + oi * wr};
  }
}

EvenRealTransform::EvenRealTransform(std::size_t half)
    : half_(half), fft_(half), sines_(half), cosines_(half), folded_(half), bins_(half / 2 + 1) {
  constexpr double kPi = 3.14159265358979323846;
  for (std::size_t j = 0; j < half; ++j) {
    sines_[j] = float(std::sin(kPi * double(j) / double(half)));
    cosines_[j] = float(std::cos(kPi * double(j) / double(half)));
  }
}

// With z_j = (x_j + x_{N-j}) / 2 - sin(pi j / N) (x_j - x_{N-j}) and Z its real FFT of length N:
// X_{2m} = 2 Re Z_m, and X_{2m+1} = X_{2m-1} - 2 Im Z_m from X_1, which is summed directly.
void EvenRealTransform::forward(const float* in, float* out) {
  const std::size_t n = half_;
  folded_[0] = 0.5f * (in[0] + in[n]);
  for (std::size_t j = 1; j < n; ++j) {
    const float a = in[j], b = in[n - j];
    folded_[j] = 0.5f * (a + b) - sines_[j] * (a - b);
  }
  // X_1 / 2, its sum in partial sums (spectrum_sums.hpp).
  double odd = 0.5 * (double(in[0]) - double(in[n])) + dot_double(in + 1, cosines_.data() + 1, n - 1);
  fft_.forward(folded_.data(), bins_.data());
  out[0] = 2.0f * bins_[0].real();
  out[1] = float(2.0 * odd);
  for (std::size_t m = 1; m <= n / 2; ++m) out[2 * m] = 2.0f * bins_[m].real();
  // X_{2m+1} for 2m + 1 <= n: the running difference moves on once per four terms, whose own
  // partial sums are formed beside it (a chain a quarter as long).
  const std::size_t last = (n - 1) / 2;
  std::size_t m = 1;
  for (; m + 3 <= last; m += 4) {
    const double i0 = bins_[m].imag(), i1 = i0 + double(bins_[m + 1].imag());
    const double i2 = i1 + double(bins_[m + 2].imag()), i3 = i2 + double(bins_[m + 3].imag());
    out[2 * m + 1] = float(2.0 * (odd - i0));
    out[2 * m + 3] = float(2.0 * (odd - i1));
    out[2 * m + 5] = float(2.0 * (odd - i2));
    out[2 * m + 7] = float(2.0 * (odd - i3));
    odd -= i3;
  }
  for (; m <= last; ++m) {
    odd -= double(bins_[m].imag());
    out[2 * m + 1] = float(2.0 * odd);
  }
}

}  // namespace groovenet
