// Regression tests for what the libFuzzer targets (tests/fuzz/) found: each input that crashed,
// hung or gave a non-finite result, reduced to its essence. Bad input must give a clear error
// naming the input and the problem, or a finite result; never a crash or a hang.
#include "audio/descriptor_extractor.hpp"
#include "audio/peak_detection.hpp"
#include "dance/motion_block.hpp"
#include "dataset/tang.hpp"
#include "model/dancer.hpp"
#include "model/model_file.hpp"
#include "util/error.hpp"

#include <doctest/doctest.h>

#include <cmath>
#include <limits>
#include <string>
#include <vector>

using namespace groovenet;

namespace {
constexpr float kNan = std::numeric_limits<float>::quiet_NaN();
constexpr float kInf = std::numeric_limits<float>::infinity();

bool all_finite(const std::vector<float>& v) {
  for (float x : v)
    if (!std::isfinite(x)) return false;
  return true;
}
}  // namespace

TEST_CASE("fuzz: peak detection terminates on a spectrum holding NaN") {
  // fuzz_descriptors timed out here: a NaN compares false both ways and the scan never moved on.
  PeakDetection::Settings settings;
  settings.range = 4000;
  settings.max_peaks = 10;
  settings.max_position = 4000;
  PeakDetection detector(settings, 16);
  std::vector<float> spectrum = {0, 1, kNan, 3, 1, 0, kNan, kNan, 2, 5, 1, 0, 0, 1, 0, 0};
  const std::size_t peaks = detector.detect(spectrum.data(), spectrum.size());
  CHECK(peaks <= 10);
}

TEST_CASE("fuzz: descriptor frames stay finite for NaN, infinite, denormal and huge samples") {
  DescriptorConfig config;
  config.sample_rate = 8000;
  config.fps = 25;
  const float specials[] = {kNan, kInf, -kInf, std::numeric_limits<float>::denorm_min(), -std::numeric_limits<float>::max(),
                            std::numeric_limits<float>::max(), 1e30f, 0.0f, 1.0f};
  std::vector<float> samples(4000);
  for (std::size_t i = 0; i < samples.size(); ++i)
    samples[i] = i % 50 < 9 ? specials[i % 50] : 0.5f * float(std::sin(2 * M_PI * 440.0 * double(i) / 8000.0));
  SUBCASE("streamed one sample at a time") {
    DescriptorExtractor extractor(config, 1);
    std::vector<float> frames;
    extractor.push(samples.data(), samples.size(), frames);
    extractor.finish(frames);
    CHECK(frames.size() == (samples.size() / config.hop_samples() + 1) * DescriptorConfig::size());
    CHECK(all_finite(frames));
  }
  SUBCASE("offline") {
    CHECK(all_finite(extract_descriptors(samples.data(), samples.size(), config)));
  }
  SUBCASE("only denormals, only huge values") {
    std::vector<float> tiny(4000, std::numeric_limits<float>::denorm_min()), huge(4000, 3e38f);
    CHECK(all_finite(extract_descriptors(tiny.data(), tiny.size(), config)));
    CHECK(all_finite(extract_descriptors(huge.data(), huge.size(), config)));
  }
}

TEST_CASE("fuzz: a model file with absurd weights is refused with the tensor and the value") {
  // fuzz_model_file: Ap, Av and Bp of order 1e37 loaded, and the Performer then danced NaN.
  ModelFile file;
  file.model = Fcrbm::initialised(FcrbmDims{3, 4, 4, 4, 4, 2, 2, 0}, 1);
  file.metadata.descriptor_layout = {"a", "b"};
  file.model.params.Ap(5, 1) = 1.5e37f;
  const std::vector<std::uint8_t> bytes = encode_model_file(file);
  std::string message;
  try {
    decode_model_file(bytes.data(), bytes.size(), "big.gnm");
  } catch (const Error& error) {
    message = error.what();
  }
  CHECK(message.rfind("big.gnm: tensor 'Ap' holds ", 0) == 0);
  CHECK(message.find("at [5,1], beyond +-1e6: not a trained model") != std::string::npos);
  file.model.params.Ap(5, 1) = 1e6f;  // the bound itself loads
  const std::vector<std::uint8_t> edge = encode_model_file(file);
  CHECK_NOTHROW(decode_model_file(edge.data(), edge.size(), "edge.gnm"));
}

TEST_CASE("fuzz: a dancer whose weights overflow still gives finite poses") {
  Fcrbm model = Fcrbm::initialised(FcrbmDims{3, 4, 4, 4, 4, 2, 2, 0}, 1);
  model.params.Ap.setConstant(1e6f);
  model.params.Ay.setConstant(1e6f);
  model.params.Av.setConstant(1e6f);
  model.params.Wv.setConstant(1e6f);
  model.params.Wy.setConstant(1e6f);
  model.params.Wh.setConstant(1e6f);
  DancerOptions options;
  options.pose_limit = 5;
  options.gibbs_iterations = 3;
  Dancer dancer(model, options);
  const std::vector<float> history(6, 5.0f), context = {5.0f, 5.0f};
  dancer.seed_history(history.data(), 2);
  for (int t = 0; t < 5; ++t) {
    const float* pose = dancer.step(context.data());
    for (int i = 0; i < 3; ++i) CHECK(std::isfinite(pose[i]));
  }
}

namespace {
// A Tang take of one frame with every point at `point` and the center at `center` (JSON text).
std::string one_frame_take(const std::string& point, const std::string& center) {
  std::string points;
  for (int k = 0; k < 23; ++k) points += std::string(k ? "," : "") + "[" + point + "]";
  return R"({"length": 1, "skeletons": [[)" + points + R"(]], "center": [[)" + center + "]]}";
}
std::string tang_error(const std::string& skeletons, const std::string& config = R"({"start_position": 0, "end_position": 10})") {
  try {
    dataset::parse_tang_take(skeletons, config, "DANCE_X_1");
  } catch (const Error& error) {
    return error.what();
  }
  return "no error";
}
}  // namespace

TEST_CASE("fuzz: Tang numbers too large for a double are a clear error, not an uncaught exception") {
  // fuzz_tang: '62.9909264e9134194' made nlohmann::json throw out_of_range, which escaped.
  CHECK(tang_error(one_frame_take("1, 62.9909264e9134194, 3", "0, 0, 0")).rfind("DANCE_X_1/skeletons.json: ", 0) == 0);
  CHECK(tang_error(one_frame_take("1, 2, 3", "0, 0, 0"), R"({"start_position": 1e999, "end_position": 10})")
            .rfind("DANCE_X_1/config.json: ", 0) == 0);
}

TEST_CASE("fuzz: a Tang point whose sum with the center overflows is refused") {
  CHECK(tang_error(one_frame_take("1e308, 0, 0", "1e308, 0, 0")) ==
        "DANCE_X_1/skeletons.json: skeletons[0][0] plus center[0] is not finite");
  CHECK(tang_error(one_frame_take("1, 2, 3", "0, 0, 0"), R"({"start_position": 0, "end_position": 99999999999})") ==
        "DANCE_X_1/config.json: field 'end_position' is 99999999999, outside 0..100000000");
}

TEST_CASE("fuzz: reset() gives the frames of a fresh extractor (fuzz_descriptors reuses one)") {
  DescriptorConfig config;
  config.sample_rate = 8000;
  config.fps = 25;
  std::vector<float> first(3000), second(3000);
  for (std::size_t i = 0; i < first.size(); ++i) {
    first[i] = i % 7 == 0 ? kNan : 0.3f * float(std::sin(0.05 * double(i)));
    second[i] = 0.5f * float(std::sin(2 * M_PI * 220.0 * double(i) / 8000.0));
  }
  DescriptorExtractor reused(config, 100), fresh(config, 100);
  std::vector<float> ignored, again, expected;
  reused.push(first.data(), first.size(), ignored);
  reused.finish(ignored);
  reused.reset();
  reused.push(second.data(), second.size(), again);
  reused.finish(again);
  fresh.push(second.data(), second.size(), expected);
  fresh.finish(expected);
  CHECK(again == expected);
}
