// libFuzzer target: the streaming descriptor extractor (core/audio/descriptor_extractor.*) fed
// arbitrary float32 samples: NaN, infinities, denormals, huge values. The first four bytes pick
// the sample rate, frame rate, low-pass and block size; the rest are the samples. Every frame
// it emits, while streaming and at finish(), must be finite. One extractor per setting is built
// once and reset() for each input (construction dominated the cost); reset() must then give
// the same frames as a fresh extractor, which the doctest suite checks.
#include "audio/descriptor_extractor.hpp"
#include "util/error.hpp"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <map>
#include <memory>
#include <tuple>
#include <vector>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace groovenet;
  if (size < 4) return 0;
  static const double rates[] = {8000, 16000, 22050, 44100, 48000, 96000};
  static const double fps[] = {25, 30, 60, 100};
  DescriptorConfig config;
  config.sample_rate = rates[data[0] % 6];
  config.fps = fps[data[1] % 4];
  config.lowpass_hz = (data[2] & 1) ? 0.0 : 5.0;
  const std::size_t block = 1 + std::size_t(data[3]) * 4;  // 1 .. 1021
  std::vector<float> samples((size - 4) / 4);
  if (!samples.empty()) std::memcpy(samples.data(), data + 4, samples.size() * 4);

  static std::map<std::tuple<double, double, double>, std::unique_ptr<DescriptorExtractor>> extractors;
  auto& slot = extractors[{config.sample_rate, config.fps, config.lowpass_hz}];
  if (!slot) slot = std::make_unique<DescriptorExtractor>(config, 1024);
  DescriptorExtractor& extractor = *slot;
  extractor.reset();
  const std::size_t dim = extractor.dimension();
  auto check = [&](std::size_t frames, const char* when) {
    for (std::size_t i = 0; i < frames * dim; ++i) {
      if (!std::isfinite(extractor.output()[i])) {
        std::fprintf(stderr, "non-finite descriptor %zu of frame %zu (%s)\n", i % dim, i / dim, when);
        std::abort();
      }
    }
  };
  for (std::size_t start = 0; start < samples.size(); start += block) {
    const std::size_t n = std::min(block, samples.size() - start);
    std::copy_n(samples.data() + start, n, extractor.input());
    check(extractor.push(n), "push");
  }
  check(extractor.finish(), "finish");
  return 0;
}
