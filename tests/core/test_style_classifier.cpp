// The style classifier (dance/style_classifier.hpp) on synthetic music: two rhythms trained as two
// styles are told apart, silence and noise give calm finite probabilities, the steps allocate
// nothing, and its weights round-trip through JSON and a model file and are refused when wrong.
#include "audio/descriptor_config.hpp"
#include "dance/style_classifier.hpp"
#include "dance/style_training.hpp"
#include "model/model_file.hpp"
#include "util/error.hpp"

#include "allocation_counter.hpp"

#include <doctest/doctest.h>

#include <cmath>
#include <random>
#include <string>
#include <vector>

using namespace groovenet;
using namespace groovenet::dance;
namespace layout = groovenet::descriptor_index;

namespace {
constexpr double kFps = 25.0;

// Music of clicks: a beat every period_s, the first of every `meter` beats louder, at an RMS of
// 0.1 with quiet Bark bands between the clicks.
std::vector<float> click_song(double seconds, double period_s, int meter) {
  const std::size_t dimension = DescriptorConfig::size(), frames = std::size_t(seconds * kFps);
  std::vector<float> d(frames * dimension, 0.0f);
  for (std::size_t t = 0; t < frames; ++t) {
    d[t * dimension + layout::kRms] = 0.1f;
    for (std::size_t b = 0; b < layout::kBarkBands; ++b) d[t * dimension + layout::kBark + b] = 1e-4f;
  }
  int beat = 0;
  for (double at = 0.3; at < seconds; at += period_s, ++beat) {
    const auto t = std::size_t(std::lround(at * kFps));
    if (t >= frames) break;
    for (std::size_t b = 0; b < layout::kBarkBands; ++b) d[t * dimension + layout::kBark + b] = beat % meter == 0 ? 1.0f : 0.2f;
  }
  return d;
}

// Cha-cha: four beats at 0.5 s; waltz: three at 0.7 s; three songs of each at slightly other tempi.
StyleModel two_style_model() {
  std::vector<Eigen::MatrixXf> rows;
  std::vector<int> styles;
  StyleTrainingSettings settings;
  for (double change : {0.96, 1.0, 1.04}) {
    rows.push_back(style_feature_rows(click_song(40, 0.5 * change, 4), settings));
    styles.push_back(0);
    rows.push_back(style_feature_rows(click_song(40, 0.7 * change, 3), settings));
    styles.push_back(3);
  }
  return fit_style_model(rows, styles, settings);
}

void hear_all(StyleClassifier& classifier, const std::vector<float>& song) {
  for (std::size_t t = 0; t < song.size() / DescriptorConfig::size(); ++t) classifier.hear(song.data() + t * DescriptorConfig::size());
}

bool calm(const StyleClassifier& c) {
  double sum = 0;
  for (std::size_t s = 0; s < kStyleCount; ++s) {
    if (!std::isfinite(c.probabilities()[s]) || c.probabilities()[s] < 0) return false;
    sum += c.probabilities()[s];
  }
  return std::abs(sum - 1) < 1e-5 && std::isfinite(c.entropy());
}
}  // namespace

TEST_CASE("style classifier: two rhythms trained as two styles are told apart, on tempi it never heard") {
  const StyleModel model = two_style_model();
  StyleClassifier classifier(model, kFps, "test");
  struct Case {
    double period;
    int meter, style;
  };
  for (const Case& c : {Case{0.51, 4, 0}, Case{0.69, 3, 3}}) {
    CAPTURE(c.period);
    const int style = c.style;
    classifier.reset();
    const std::vector<float> song = click_song(30, c.period, c.meter);
    const std::size_t frames = song.size() / DescriptorConfig::size();
    std::size_t wrong = 0;
    for (std::size_t t = 0; t < frames; ++t) {
      classifier.hear(song.data() + t * DescriptorConfig::size());
      if (classifier.settled() && classifier.most_likely() != style) ++wrong;
    }
    CHECK(classifier.settled());
    CHECK(wrong == 0);
    CHECK(classifier.probabilities()[style] > 0.9f);
    CHECK(classifier.evidence() == doctest::Approx(1.0f));
    // The styles nobody trained it on are never named.
    CHECK(classifier.probabilities()[1] < 1e-6f);
    CHECK(classifier.probabilities()[2] < 1e-6f);
    CHECK(calm(classifier));
  }
}

TEST_CASE("style classifier: before it settles it leans to uniform, and says so") {
  StyleClassifier classifier(two_style_model(), kFps, "test");
  const std::vector<float> song = click_song(10, 0.7, 3);
  classifier.hear(song.data());
  CHECK_FALSE(classifier.settled());
  CHECK(classifier.evidence() < 0.01f);
  CHECK(classifier.confidence() < 0.26f);
  CHECK(classifier.entropy() == doctest::Approx(std::log(4.0)).epsilon(0.01));
  hear_all(classifier, song);
  CHECK(classifier.settled());
  CHECK(classifier.confidence() > 0.9f);
  classifier.reset();
  CHECK_FALSE(classifier.settled());
  CHECK(classifier.probabilities()[3] == doctest::Approx(0.25f));
}

TEST_CASE("style tally: a song's verdict is the mean after settling; silence and a short song are told apart") {
  StyleClassifier classifier(two_style_model(), kFps, "test");
  const std::vector<float> song = click_song(20, 0.69, 3);
  const std::size_t frames = song.size() / DescriptorConfig::size();
  StyleTally tally;
  double waltz = 0;
  std::size_t settled = 0;
  for (std::size_t t = 0; t < frames; ++t) {
    classifier.hear(song.data() + t * DescriptorConfig::size());
    tally.add(classifier);
    if (classifier.settled()) {
      waltz += classifier.probabilities()[3];
      ++settled;
    }
  }
  CHECK(tally.heard_music());
  CHECK(tally.settled_frames() == settled);
  CHECK(settled > 0);
  CHECK(tally.most_likely() == 3);
  CHECK(tally.mean()[3] == doctest::Approx(waltz / double(settled)));

  StyleTally short_song;
  classifier.reset();
  for (std::size_t t = 0; t < 25; ++t) {
    classifier.hear(song.data() + t * DescriptorConfig::size());
    short_song.add(classifier);
  }
  CHECK(short_song.heard_music());
  CHECK(short_song.settled_frames() == 0);
  CHECK(short_song.most_likely() == -1);

  StyleTally quiet;
  classifier.reset();
  const std::vector<float> silence(DescriptorConfig::size(), 0.0f);
  for (int t = 0; t < 500; ++t) {
    classifier.hear(silence.data());
    quiet.add(classifier);
  }
  CHECK_FALSE(quiet.heard_music());
}

TEST_CASE("style classifier: silence gives uniform probabilities, noise finite ones, and no step allocates") {
  StyleClassifier classifier(two_style_model(), kFps, "test");
  const std::size_t dimension = DescriptorConfig::size();
  std::vector<float> silence(dimension, 0.0f);
  const std::size_t before = groovenet::testing::allocation_count();
  for (int t = 0; t < 500; ++t) classifier.hear(silence.data());
  CHECK(groovenet::testing::allocation_count() == before);
  CHECK(classifier.settled());
  CHECK(classifier.evidence() == 0.0f);
  for (std::size_t s = 0; s < kStyleCount; ++s) CHECK(classifier.probabilities()[s] == doctest::Approx(0.25f));
  CHECK(calm(classifier));

  // Loud noise on every descriptor, non-finite values among it: finite probabilities throughout.
  classifier.reset();
  std::mt19937 rng(3);
  std::uniform_real_distribution<float> uniform(0.0f, 1.0f);
  std::vector<float> noise(dimension);
  float clock[BeatClock::kOutputs] = {1.0f, 0.5f, 0.0f, 1.0f};
  bool always_calm = true;
  for (int t = 0; t < 500; ++t) {
    for (float& x : noise) x = uniform(rng);
    noise[layout::kRms] = 0.1f + 0.1f * uniform(rng);
    if (t % 50 == 7) noise[layout::kCentroid] = std::nanf("");
    clock[0] = uniform(rng);
    const std::size_t at = groovenet::testing::allocation_count();
    classifier.hear(noise.data(), clock);
    classifier.hear(noise.data());
    always_calm = always_calm && calm(classifier) && groovenet::testing::allocation_count() == at;
  }
  CHECK(always_calm);
}

TEST_CASE("style model: the weights round-trip through JSON and a model file's style section") {
  const StyleModel model = two_style_model();
  const nlohmann::json json = style_model_to_json(model);
  CHECK(json.at("version") == 1);
  CHECK(json.at("styles") == nlohmann::json({"cha-cha", "rumba", "tango", "waltz"}));
  const StyleModel back = style_model_from_json(nlohmann::json::parse(json.dump()), "style.json");
  CHECK(back.features == model.features);
  CHECK(back.mean == model.mean);
  CHECK(back.std == model.std);
  CHECK(back.weights == model.weights);
  CHECK(back.bias == model.bias);
  CHECK(back.settle_seconds == model.settle_seconds);

  ModelFile file;
  file.model = Fcrbm::initialised({2, 4, 4, 4, 4, 2, 3, 0}, 1, 0.01f);
  file.metadata.fps = kFps;
  file.metadata.descriptor_layout = {"a", "b", "constant_one"};
  CHECK_FALSE(style_model_of(file, "m.gnm"));
  store_style_model(model, file);
  const std::vector<std::uint8_t> bytes = encode_model_file(file);
  const ModelFile decoded = decode_model_file(bytes.data(), bytes.size(), "m.gnm");
  const std::optional<StyleModel> stored = style_model_of(decoded, "m.gnm");
  REQUIRE(stored);
  CHECK(stored->weights == model.weights);
}

TEST_CASE("style model: bad weights are refused, naming the file and the problem") {
  const nlohmann::json good = style_model_to_json(two_style_model());
  auto refusal = [&](const std::string& pointer, const nlohmann::json& value) {
    nlohmann::json bad = good;
    if (value.is_null()) {
      bad.erase(pointer.substr(1));
    } else {
      bad[nlohmann::json::json_pointer(pointer)] = value;
    }
    try {
      style_model_from_json(bad, "style.json");
    } catch (const Error& e) {
      return std::string(e.what());
    }
    return std::string("accepted");
  };
  CHECK(refusal("/version", 2) == "style.json: style.version is 2; this build reads version 1");
  CHECK(refusal("/weights", nullptr) == "style.json: style.weights is missing");
  CHECK(refusal("/std/3", 0.0) == "style.json: style.std[3] must be positive");
  CHECK(refusal("/std/3", "x") == "style.json: style.std holds a non-number: \"x\"");
  CHECK(refusal("/bias", nlohmann::json::array({0, 1})) == "style.json: style.bias must hold one number per style");
  CHECK(refusal("/weights/1", nlohmann::json::array({1.0})).find("style.weights[1] has 1 values, expected") != std::string::npos);
  CHECK(refusal("/styles/0", "salsa") == "style.json: style.styles must be [\"cha-cha\", \"rumba\", \"tango\", \"waltz\"], in that order");
  CHECK(refusal("/tempo", 3) == "style.json: style.tempo is not a style classifier field");
  CHECK_THROWS_WITH(style_model_from_json(nlohmann::json::array(), "style.json"), "style.json: style must be an object");

  StyleModel model = style_model_from_json(good, "style.json");
  CHECK_THROWS_WITH(StyleClassifier(model, 60.0, "style.json"),
                    "style.json: the style classifier was trained at 25 fps, the music is analysed at 60");
  model.features.back() = "something_else";
  CHECK_THROWS_WITH(StyleClassifier(model, kFps, "style.json"), doctest::Contains("trained on other features than this build computes"));
}
