// Oversampled analysis (DescriptorConfig::oversampling): windows every hop / m samples, the 5 Hz
// low-pass at m times the frame rate, one frame kept per hop. What it is for: a song's descriptors
// should not depend on where the hop grid falls on the music. Sampled once per hop, a transient
// moves one or two windows' descriptors, content far above half the frame rate that folds below
// the cut-off; the same song started half a hop later then gets other descriptors.
#include "allocation_counter.hpp"
#include "descriptor_streaming.hpp"
#include "audio/descriptor_extractor.hpp"
#include "test_signals.hpp"
#include "util/error.hpp"

#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>
#include <numeric>
#include <vector>

using namespace groovenet;

namespace {
constexpr std::size_t kDim = descriptor_index::kCount;

DescriptorConfig config_at(double sample_rate, std::size_t oversampling) {
  DescriptorConfig c;
  c.sample_rate = sample_rate;
  c.fps = 25.0;  // the models' rate
  c.oversampling = oversampling;
  return c;
}

// Bursts of noise and tone on an irregular rhythm over a quiet pad: transients that fall anywhere
// on the hop grid, as in music.
std::vector<float> rhythmic_signal(double rate, double seconds) {
  auto x = groovenet::testing::white_noise(0.01, std::size_t(rate * seconds), 5);
  const double onsets[] = {0.0, 0.23, 0.41, 0.5, 0.77, 0.86, 1.13};  // a 1.29-s pattern
  for (std::size_t i = 0; i < x.size(); ++i) {
    const double t = double(i) / rate;
    const double in_bar = std::fmod(t, 1.29);
    double since = 10;
    for (const double onset : onsets)
      if (in_bar >= onset) since = in_bar - onset;
    const double envelope = std::exp(-since / 0.03);
    x[i] += float(envelope * (0.4 * std::sin(2 * M_PI * 660.0 * t) + 0.3 * (double((i * 2654435761u) % 1000) / 500.0 - 1.0)));
  }
  return x;
}

std::vector<float> delayed(const std::vector<float>& x, std::size_t samples) {
  std::vector<float> y(samples, 0.0f);
  y.insert(y.end(), x.begin(), x.end());
  return y;
}

// The median over the descriptors that vary of the RMS difference between the frames of `later`
// (the signal delayed by half a hop) and the midpoints of `frames`' neighbouring frames, as a
// share of the descriptor's standard deviation. Frames near the edges are not compared.
double median_change_at_half_hop(const std::vector<float>& frames, const std::vector<float>& later) {
  const std::size_t n = std::min(frames.size(), later.size()) / kDim;
  std::vector<double> changes;
  for (std::size_t d = 0; d < kDim; ++d) {
    double mean = 0, square = 0, difference = 0;
    std::size_t count = 0;
    for (std::size_t k = 10; k + 10 < n; ++k, ++count) {
      const double value = frames[k * kDim + d];
      mean += value;
      square += value * value;
      const double midpoint = 0.5 * (double(frames[(k - 1) * kDim + d]) + value);
      difference += std::pow(double(later[k * kDim + d]) - midpoint, 2);
    }
    const double variance = square / double(count) - std::pow(mean / double(count), 2);
    if (variance > 1e-12 * (square / double(count)) && variance > 0) changes.push_back(std::sqrt(difference / double(count) / variance));
  }
  REQUIRE(changes.size() > 40);
  std::nth_element(changes.begin(), changes.begin() + long(changes.size() / 2), changes.end());
  return changes[changes.size() / 2];
}

double mean_of(const std::vector<float>& frames, std::size_t descriptor) {
  double sum = 0;
  const std::size_t n = frames.size() / kDim;
  for (std::size_t k = 5; k + 5 < n; ++k) sum += frames[k * kDim + descriptor];
  return sum / double(n - 10);
}
}  // namespace

TEST_CASE("oversampling: windows every hop / m samples, frames every hop, the filter's delay the same in seconds") {
  DescriptorConfig c = config_at(44100, 4);
  CHECK(c.analysis_hop_samples() == 441);
  CHECK(c.hop_samples() == 1764);  // round(44100 / 25), as without oversampling
  CHECK(c.analysis_fps() == 100.0);
  CHECK(c.delay_frames() == 5);  // descriptor frames: ceil(25 / 5)
  c = config_at(48000, 4);
  CHECK(c.analysis_hop_samples() == 480);
  CHECK(c.hop_samples() == 1920);
  // A rate the frame rate times m does not divide: frames stay on analysis windows.
  c = config_at(22050, 4);
  CHECK(c.analysis_hop_samples() == 221);
  CHECK(c.hop_samples() == 884);
  // The first frame comes out after the same samples as without oversampling: the filter spans
  // the same 0.2 s either side.
  for (const std::size_t m : {1u, 4u}) {
    CAPTURE(m);
    DescriptorExtractor extractor(config_at(48000, m), 128);
    CHECK(extractor.delay_frames() == 5);
    CHECK(extractor.latency_seconds() == doctest::Approx((1601.0 + 5 * 1920.0) / 48000.0));
    // 5 * 1920 + 1601 = 11201 samples, in the 88th block of 128
    CHECK(groovenet::testing::samples_until_first_frame(extractor, rhythmic_signal(48000, 0.5), 128) == 11264);
  }
}

TEST_CASE("oversampling: outside 1..16 is refused naming the field") {
  DescriptorConfig c = config_at(48000, 0);
  CHECK_THROWS_WITH(c.validate(), "descriptor config: oversampling = 0 is outside 1..16");
  c.oversampling = 17;
  CHECK_THROWS_WITH(c.validate(), "descriptor config: oversampling = 17 is outside 1..16");
  CHECK_THROWS_WITH(DescriptorExtractor(c, 128), "descriptor config: oversampling = 17 is outside 1..16");
  c = config_at(4000, 16);
  c.fps = 1000;
  c.lowpass_hz = 0;
  CHECK_THROWS_WITH(c.validate(), "descriptor config: fps = 1000 gives an analysis hop of zero samples at that oversampling");
}

TEST_CASE("oversampling: streamed in blocks of any size, the offline frames, one per hop, allocating nothing") {
  const DescriptorConfig c = config_at(48000, 4);
  const auto x = rhythmic_signal(48000, 3.0);
  const auto offline = extract_descriptors(x.data(), x.size(), c);
  REQUIRE(offline.size() == (x.size() / 1920 + 1) * kDim);
  for (const std::size_t block : {128u, 1u, 5000u}) {
    CAPTURE(block);
    DescriptorExtractor extractor(c, block);
    std::vector<float> frames;
    frames.reserve(offline.size());
    const std::size_t before = groovenet::testing::allocation_count();
    const std::size_t emitted = groovenet::testing::stream_through(extractor, x, block, frames);
    CHECK(groovenet::testing::allocation_count() == before);
    CHECK(emitted == extractor.frames_emitted());
    REQUIRE(frames.size() == offline.size());
    double worst = 0;
    for (std::size_t i = 0; i < frames.size(); ++i)
      worst = std::max(worst, std::fabs(double(frames[i]) - offline[i]) / std::max(1.0, std::fabs(double(offline[i]))));
    CHECK(worst <= 1e-5);
  }
}

TEST_CASE("oversampling: a song started half a hop later keeps its descriptors") {
  // With one window per hop the later start moves these descriptors by over half their spread
  // (on a Tang song, 0.14: about as far as Rubber Band's ±10% tempo change); with four, little
  // more than what a straight line between two frames misses of the 5 Hz band.
  const auto x = rhythmic_signal(44100, 20.0);
  double change[2] = {};
  for (const std::size_t m : {1u, 4u}) {
    const DescriptorConfig c = config_at(44100, m);
    const auto frames = extract_descriptors(x.data(), x.size(), c);
    const auto later = delayed(x, c.hop_samples() / 2);
    change[m == 4] = median_change_at_half_hop(frames, extract_descriptors(later.data(), later.size(), c));
  }
  INFO("half-hop change: one window per hop ", change[0], ", four ", change[1]);
  CHECK(change[0] > 0.4);              // 0.63 here
  CHECK(change[1] < 0.25 * change[0]);  // 0.10
}

TEST_CASE("oversampling: the spectral flux still compares windows a descriptor hop apart") {
  // A tone gliding steadily: its spectrum moves the same distance every hop, so the flux (the
  // distance to the spectrum one hop back) is the same with four windows per hop; against the
  // window just before, it would be a fraction of it.
  std::vector<float> x(std::size_t(44100 * 4.0));
  double phase = 0;
  for (std::size_t i = 0; i < x.size(); ++i) {
    phase += 2 * M_PI * (300.0 + 400.0 * double(i) / 44100.0) / 44100.0;
    x[i] = float(0.5 * std::sin(phase));
  }
  const auto one = extract_descriptors(x.data(), x.size(), config_at(44100, 1));
  const auto four = extract_descriptors(x.data(), x.size(), config_at(44100, 4));
  const double flux_one = mean_of(one, descriptor_index::kFlux), flux_four = mean_of(four, descriptor_index::kFlux);
  CHECK(flux_one > 0.0);
  CHECK(flux_four == doctest::Approx(flux_one).epsilon(0.05));
  // The other descriptors of a steady glide do not depend on the grid either.
  CHECK(mean_of(four, descriptor_index::kCentroid) == doctest::Approx(mean_of(one, descriptor_index::kCentroid)).epsilon(0.01));
  CHECK(mean_of(four, descriptor_index::kPitch) == doctest::Approx(mean_of(one, descriptor_index::kPitch)).epsilon(0.01));
}
