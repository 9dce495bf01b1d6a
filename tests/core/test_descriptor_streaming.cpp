// Streaming and offline descriptor frames are the same frames; the 5 Hz FIR is linear phase with
// the group delay it reports; pushing does not allocate.
#include "allocation_counter.hpp"
#include "descriptor_streaming.hpp"
#include "audio/descriptor_extractor.hpp"
#include "audio/lowpass_fir.hpp"
#include "test_signals.hpp"
#include "util/error.hpp"

#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>
#include <complex>
#include <vector>

using namespace groovenet;
using groovenet::testing::samples_until_first_frame;
using groovenet::testing::streamed;

namespace {
// A signal that changes over time: a tone gliding in pitch over noise that fades in.
std::vector<float> changing_signal(double rate, double seconds) {
  auto x = groovenet::testing::white_noise(0.1, std::size_t(rate * seconds), 11);
  double phase = 0;
  for (std::size_t i = 0; i < x.size(); ++i) {
    const double t = double(i) / rate;
    phase += 2 * M_PI * (200.0 + 300.0 * t) / rate;
    x[i] = float(x[i] * t / seconds + 0.4 * std::sin(phase) * (0.5 + 0.5 * std::sin(2 * M_PI * 2 * t)));
  }
  return x;
}

// Largest |a - b| / max(1, |b|) over all values.
double worst_difference(const std::vector<float>& a, const std::vector<float>& b) {
  REQUIRE(a.size() == b.size());
  double worst = 0;
  for (std::size_t i = 0; i < a.size(); ++i) {
    worst = std::max(worst, std::fabs(double(a[i]) - b[i]) / std::max(1.0, std::fabs(double(b[i]))));
  }
  return worst;
}
}  // namespace

TEST_CASE("descriptor streaming: blocks of any size give the offline frames") {
  DescriptorConfig c;
  c.sample_rate = 48000;
  const auto x = changing_signal(48000, 2.0);
  const auto offline = extract_descriptors(x.data(), x.size(), c);
  REQUIRE(offline.size() == (x.size() / 800 + 1) * DescriptorConfig::size());
  for (std::size_t block : {128u, 1u, 1000u, 4096u}) {
    CAPTURE(block);
    CHECK(worst_difference(streamed(x, c, block), offline) <= 1e-5);
  }
}

TEST_CASE("descriptor streaming: frame k comes out once raw frame k + d is complete") {
  DescriptorConfig c;
  c.sample_rate = 48000;  // hop 800, window 3202, d = 12
  DescriptorExtractor extractor(c, 128);
  CHECK(extractor.delay_frames() == 12);
  CHECK(extractor.latency_seconds() == doctest::Approx((1601.0 + 12 * 800.0) / 48000.0));
  // Raw frame j is complete after j*800 + 1601 samples; filtered frame 0 needs raw frame 12:
  // 11201 samples, i.e. within the 88th block of 128 (11264 samples).
  CHECK(samples_until_first_frame(extractor, changing_signal(48000, 0.5), 128) == 11264);
}

TEST_CASE("descriptor streaming: pushing and finishing allocate nothing") {
  DescriptorConfig c;
  const auto x = changing_signal(48000, 1.0);
  DescriptorExtractor extractor(c, 128);
  const std::size_t before = groovenet::testing::allocation_count();
  std::size_t frames = 0;
  for (std::size_t start = 0; start + 128 <= x.size(); start += 128) {
    std::copy_n(x.data() + start, 128, extractor.input());
    frames += extractor.push(128);
  }
  frames += extractor.finish();
  CHECK(groovenet::testing::allocation_count() == before);
  CHECK(frames == (x.size() / 128 * 128) / 800 + 1);
}

TEST_CASE("descriptor streaming: a push beyond the capacity is refused by message") {
  DescriptorExtractor extractor(DescriptorConfig{}, 128);
  CHECK_THROWS_WITH(extractor.push(129), "descriptor extractor: push of 129 samples exceeds the capacity of 128");
}

TEST_CASE("lowpass FIR: symmetric taps, unit DC gain, 5 Hz pass, 15 Hz stop") {
  LowpassFir fir(1, 12, 5.0, 60.0);
  const auto& h = fir.taps();
  REQUIRE(h.size() == 25);
  double sum = 0;
  for (std::size_t i = 0; i < h.size(); ++i) {
    CHECK(h[i] == doctest::Approx(h[h.size() - 1 - i]));  // linear phase
    sum += h[i];
  }
  CHECK(sum == doctest::Approx(1.0).epsilon(1e-6));
  auto gain = [&](double hz) {
    std::complex<double> g = 0;
    for (std::size_t i = 0; i < h.size(); ++i) g += double(h[i]) * std::polar(1.0, -2 * M_PI * hz / 60.0 * double(i));
    return std::abs(g);
  };
  CHECK(gain(1.0) > 0.97);
  CHECK(gain(5.0) == doctest::Approx(0.5).epsilon(0.1));  // the cut-off: half amplitude
  CHECK(gain(15.0) < 0.01);
  CHECK(gain(30.0) < 0.01);
}

TEST_CASE("lowpass FIR: streamed output is the centred convolution with edge frames repeated") {
  const std::size_t d = 3, n = 10;
  LowpassFir fir(2, d, 5.0, 30.0);
  std::vector<float> x(n * 2);
  for (std::size_t k = 0; k < n; ++k) {
    x[2 * k] = float(k * k);
    x[2 * k + 1] = float(std::sin(double(k)));
  }
  std::vector<float> y;
  float out[2];
  for (std::size_t k = 0; k < n; ++k) {
    if (fir.push(&x[2 * k], out)) y.insert(y.end(), out, out + 2);
  }
  CHECK(y.size() == (n - d) * 2);
  while (fir.finish(out)) y.insert(y.end(), out, out + 2);
  REQUIRE(y.size() == n * 2);
  for (std::size_t m = 0; m < n; ++m) {
    for (std::size_t i = 0; i < 2; ++i) {
      double expected = 0;
      for (std::size_t j = 0; j <= 2 * d; ++j) {
        const long k = std::clamp(long(m) + long(j) - long(d), 0L, long(n) - 1);
        expected += double(fir.taps()[j]) * x[std::size_t(k) * 2 + i];
      }
      CHECK(y[m * 2 + i] == doctest::Approx(expected).epsilon(1e-5));
    }
  }
}

TEST_CASE("lowpass FIR: a stream shorter than the delay still gives one frame per input") {
  LowpassFir fir(1, 12, 5.0, 60.0);
  float out = 0;
  const float a = 2.0f, b = 4.0f;
  CHECK_FALSE(fir.push(&a, &out));
  CHECK_FALSE(fir.push(&b, &out));
  std::vector<float> y;
  while (fir.finish(&out)) y.push_back(out);
  REQUIRE(y.size() == 2);
  CHECK(y[0] > 2.0f);
  CHECK(y[0] < y[1]);
  CHECK(y[1] < 4.0f);
}
