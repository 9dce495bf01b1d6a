#include "audio/rms.hpp"
#include "audio/rms_meter.hpp"
#include "util/error.hpp"

#include <doctest/doctest.h>

#include <cmath>
#include <vector>

namespace {
constexpr double kPi = 3.14159265358979323846;
}

TEST_CASE("rms: known values") {
  const std::vector<float> constant(64, -0.5f);
  CHECK(groovenet::rms(constant.data(), constant.size()) == doctest::Approx(0.5f));
  const std::vector<float> square = {1, -1, 1, -1, 3, -3, 3, -3};
  CHECK(groovenet::rms(square.data(), square.size()) == doctest::Approx(std::sqrt(5.0)));
  CHECK(groovenet::rms(nullptr, 0) == 0.0f);
}

TEST_CASE("rms meter: a 440 Hz sine of amplitude 0.8 at 48 kHz has RMS 0.8/sqrt(2) in every frame") {
  // 66.7 ms window and 1/60 s hop at 48 kHz, as the paper's descriptors use.
  groovenet::RmsMeter meter(3200, 800, 128);
  std::vector<float> frames;
  std::size_t t = 0;
  for (int block = 0; block < 375; ++block) {  // one second in 128-sample quanta
    for (std::size_t i = 0; i < 128; ++i, ++t) {
      meter.input()[i] = float(0.8 * std::sin(2 * kPi * 440.0 * double(t) / 48000.0));
    }
    const std::size_t produced = meter.push(128);
    for (std::size_t k = 0; k < produced; ++k) frames.push_back(meter.output()[k]);
  }
  // frames that fit in 48000 samples: k*800 + 3200 <= 48000  ->  57
  REQUIRE(frames.size() == 57);
  // A 3200-sample window holds 29.33 periods: the partial period moves RMS by < 0.5%.
  for (float value : frames) CHECK(value == doctest::Approx(0.8 / std::sqrt(2.0)).epsilon(0.005));
}

TEST_CASE("rms meter: pushing more than its capacity is an error, not an overflow") {
  groovenet::RmsMeter meter(256, 128, 128);
  CHECK_THROWS_WITH(meter.push(129), "rms meter: pushed 129 samples, capacity is 128");
}
