#include "audio/framer.hpp"
#include "util/error.hpp"

#include <doctest/doctest.h>

#include <cmath>
#include <vector>

using groovenet::Framer;

namespace {
std::vector<float> ramp(std::size_t n) {
  std::vector<float> x(n);
  for (std::size_t i = 0; i < n; ++i) x[i] = float(i);
  return x;
}

// Pushes the signal in blocks of block_size and records the first sample of every frame, and
// checks every frame is the contiguous run it should be.
std::vector<float> frame_starts(const std::vector<float>& x, std::size_t window, std::size_t hop,
                                std::size_t block_size) {
  Framer framer(window, hop);
  std::vector<float> starts;
  for (std::size_t i = 0; i < x.size(); i += block_size) {
    const std::size_t n = std::min(block_size, x.size() - i);
    framer.push(x.data() + i, n, [&](const float* frame) {
      for (std::size_t j = 1; j < window; ++j) REQUIRE(frame[j] == frame[0] + float(j));
      starts.push_back(frame[0]);
    });
  }
  return starts;
}
}  // namespace

TEST_CASE("framer: frame k starts at sample k*hop, whatever the block size") {
  const auto x = ramp(10000);
  for (std::size_t block : {1u, 7u, 128u, 1000u, 10000u}) {
    CAPTURE(block);
    const auto starts = frame_starts(x, 1103, 735, block);
    // frames that fit: k*735 + 1103 <= 10000  ->  k <= 12.1
    REQUIRE(starts.size() == 13);
    for (std::size_t k = 0; k < starts.size(); ++k) CHECK(starts[k] == float(k * 735));
  }
}

TEST_CASE("framer: a hop longer than the window skips samples between frames") {
  const auto starts = frame_starts(ramp(100), 10, 25, 3);
  REQUIRE(starts.size() == 4);  // starts 0, 25, 50, 75 (75 + 10 <= 100)
  CHECK(starts[3] == 75.0f);
}

TEST_CASE("framer: rejects an empty window or hop") {
  CHECK_THROWS_AS(Framer(0, 10), groovenet::Error);
  CHECK_THROWS_WITH(Framer(10, 0), "framer: window and hop must be positive (window 10, hop 0)");
}
