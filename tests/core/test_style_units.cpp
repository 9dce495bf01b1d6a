// Style units: where they sit in the context, the style section that declares them, and a model
// trained on two synthetic styles dancing the one it is told.
#include "audio/descriptor_config.hpp"
#include "dance/beat_clock.hpp"
#include "dance/model_descriptors.hpp"
#include "dance/music_context.hpp"
#include "dance/style_units.hpp"
#include "model/cd_trainer.hpp"
#include "model/dancer.hpp"
#include "model/synthetic_oscillators.hpp"
#include "training_helpers.hpp"
#include "util/error.hpp"

#include <doctest/doctest.h>

#include <cmath>
#include <string>
#include <vector>

using namespace groovenet;

namespace {
const int kStyles = int(dance::dance_styles().size());

// A music model's file with style units (and the beat clock if asked), of random weights;
// descriptors z-scored by mean k and std 2 (the style rows: mean 0, std 1, as training stores them).
ModelFile style_model(bool beat_clock, int visible = 2, int order = 3) {
  ModelFile file;
  dance::store_descriptor_layout(25, file, beat_clock, true);
  const int context = int(file.metadata.descriptor_layout.size());
  file.model = Fcrbm::initialised({visible, 16, 16, 16, 16, order, context, 0}, 3, 0.05f);
  for (int k = 0; k < context; ++k) {
    const bool raw = k >= context - 1 - kStyles;
    file.metadata.audio.mean.push_back(raw ? 0.0f : float(k));
    file.metadata.audio.std.push_back(raw ? 1.0f : 2.0f);
  }
  dance::store_style_section(dance::dance_styles(), file);
  return file;
}

std::string refusal(const ModelFile& file) {
  try {
    dance::MusicContext context(file, "style.gnm");
  } catch (const Error& e) {
    return e.what();
  }
  return "";
}
}  // namespace

TEST_CASE("style units: the style's probabilities reach the context raw, after the descriptors and the clock, before the constant") {
  for (const bool clock : {false, true}) {
    ModelFile file = style_model(clock);
    CHECK(dance::uses_style_units(file));
    CHECK(dance::uses_beat_clock(file) == clock);
    const std::vector<std::string>& layout = file.metadata.descriptor_layout;
    const std::size_t constant = layout.size() - 1;
    CHECK(layout[constant] == dance::kConstantContextName);
    CHECK(layout[constant - 4] == "style.cha-cha");
    CHECK(layout[constant - 1] == "style.waltz");
    dance::MusicContext music(file, "style.gnm");
    REQUIRE(music.descriptor_dimension() == DescriptorConfig::size());
    std::vector<float> descriptors(DescriptorConfig::size());
    for (std::size_t k = 0; k < descriptors.size(); ++k) descriptors[k] = float(k) + 1.0f;  // z = 0.5 each
    // Before any style is set, every style is alike.
    const float* context = music.hear(descriptors.data());
    for (int s = 0; s < kStyles; ++s) CHECK(context[constant - 4 + std::size_t(s)] == doctest::Approx(0.25));
    const float waltz_and_rumba[4] = {0.0f, 0.3f, 0.0f, 0.7f};
    music.set_style(waltz_and_rumba, 4);
    context = music.hear(descriptors.data());
    CHECK(context[0] == doctest::Approx(0.5));
    CHECK(context[DescriptorConfig::size() - 1] == doctest::Approx(0.5));
    for (int s = 0; s < kStyles; ++s) CHECK(context[constant - 4 + std::size_t(s)] == doctest::Approx(waltz_and_rumba[s]));
    CHECK(context[constant] == 1.0f);
    // The motion-only baseline keeps the style.
    context = music.silence();
    CHECK(context[0] == 0.0f);
    CHECK(context[constant - 1] == doctest::Approx(0.7));
    CHECK(context[constant] == 1.0f);
  }
}

TEST_CASE("style units: style probabilities that are not probabilities are refused") {
  dance::MusicContext music(style_model(false), "style.gnm");
  const float three[3] = {0.2f, 0.3f, 0.5f}, not_one[4] = {0.5f, 0.5f, 0.5f, 0.0f}, negative[4] = {1.2f, -0.2f, 0.0f, 0.0f};
  CHECK_THROWS_WITH_AS(music.set_style(three, 3), doctest::Contains("3 style probabilities, the model has 4 styles"), Error);
  CHECK_THROWS_WITH_AS(music.set_style(not_one, 4), doctest::Contains("sum to 1.5"), Error);
  CHECK_THROWS_WITH_AS(music.set_style(negative, 4), doctest::Contains("outside [0, 1]"), Error);
}

TEST_CASE("style units: a missing or malformed style section is refused, naming the problem") {
  ModelFile file = style_model(true);
  CHECK(refusal(file).empty());
  CHECK(dance::style_section_for(file, "style.gnm") == dance::dance_styles());

  ModelFile missing = file;
  missing.metadata.style = nullptr;
  CHECK(refusal(missing) == "style.gnm: the context has 4 style units but the header has no style section");

  ModelFile not_object = file;
  not_object.metadata.style = nlohmann::json::array({"waltz"});
  CHECK(refusal(not_object) == "style.gnm: style must be an object");

  ModelFile no_styles = file;
  no_styles.metadata.style = {{"names", dance::dance_styles()}};
  CHECK(refusal(no_styles) == "style.gnm: style.names is not a style setting");
  no_styles.metadata.style = nlohmann::json::object();
  CHECK(refusal(no_styles) == "style.gnm: style.styles is missing");

  ModelFile non_name = file;
  non_name.metadata.style = {{"styles", {"cha-cha", 2, "tango", "waltz"}}};
  CHECK(refusal(non_name) == "style.gnm: style.styles holds a non-name: 2");

  ModelFile twice = file;
  twice.metadata.style = {{"styles", {"cha-cha", "rumba", "rumba", "waltz"}}};
  CHECK(refusal(twice) == "style.gnm: style.styles names 'rumba' twice");

  ModelFile reordered = file;
  reordered.metadata.style = {{"styles", {"rumba", "cha-cha", "tango", "waltz"}}};
  CHECK(refusal(reordered) == "style.gnm: style.styles does not match the context's style units (cha-cha, rumba, tango, waltz)");

  // A section on a model whose context has no style units.
  ModelFile plain;
  dance::store_descriptor_layout(25, plain, true);
  plain.model = Fcrbm::initialised({2, 4, 4, 4, 4, 2, int(plain.metadata.descriptor_layout.size()), 0}, 1, 0.01f);
  plain.metadata.style = {{"styles", dance::dance_styles()}};
  CHECK(refusal(plain) == "style.gnm: style.styles does not match the context's style units (none)");
  plain.metadata.style = nullptr;
  CHECK(refusal(plain).empty());
}

TEST_CASE("style units: the model file keeps the style section") {
  ModelFile file = style_model(false);
  file.metadata.motion.mean = {0, 0};
  file.metadata.motion.std = {1, 1};
  const std::vector<std::uint8_t> bytes = encode_model_file(file);
  const ModelFile back = decode_model_file(bytes.data(), bytes.size(), "style.gnm");
  CHECK(back.metadata.style == file.metadata.style);
  CHECK(dance::style_section_for(back, "style.gnm") == dance::dance_styles());
}

TEST_CASE("style units: a take's style from its name, and training's smoothed one-hot") {
  CHECK(dance::required_style_of_take("DANCE_C_7") == 0);
  CHECK(dance::required_style_of_take("DANCE_R_1") == 1);
  CHECK(dance::required_style_of_take("DANCE_T_5") == 2);
  CHECK(dance::required_style_of_take("DANCE_W_28") == 3);
  CHECK(dance::style_of_take("race1-jt.ogg") == -1);
  CHECK(dance::style_of_take("DANCE_X_1") == -1);
  CHECK_THROWS_WITH_AS(dance::required_style_of_take("song"), doctest::Contains("song: the take's name gives no style"), Error);
  const std::vector<float> units = dance::smoothed_one_hot(3, 4, 0.2f);
  CHECK(units[0] == doctest::Approx(0.05));
  CHECK(units[3] == doctest::Approx(0.85));
  CHECK(dance::style_index("tango", dance::dance_styles()) == 2);
  CHECK_THROWS_WITH_AS(dance::style_index("salsa", dance::dance_styles()), doctest::Contains("cha-cha, rumba, tango, waltz"), Error);
}

TEST_CASE("style units: a model trained on two synthetic styles dances the style it is told") {
  // The oscillator's two speeds are two styles (cha-cha fast, waltz slow) told only by the style
  // units; every descriptor is at its mean.
  ModelFile file = style_model(false, 2, 4);
  const int context = file.model.dims.context;
  for (int k = 0; k < context; ++k) file.metadata.audio.mean[std::size_t(k)] = 0.0f, file.metadata.audio.std[std::size_t(k)] = 1.0f;
  file.model = Fcrbm::initialised({2, 32, 32, 32, 32, 4, context, 0}, 5, 0.1f);
  std::vector<TrainingSequence> sequences = synthetic::oscillator_sequences(false, 2, 8, 60);
  for (TrainingSequence& sequence : sequences) {
    Eigen::MatrixXf units = Eigen::MatrixXf::Zero(context, sequence.motion.cols());
    for (Eigen::Index t = 0; t < units.cols(); ++t) {
      const std::vector<float> style = dance::smoothed_one_hot(sequence.context(0, t) < 0 ? 0 : 3, kStyles, 0.1f);
      for (int s = 0; s < kStyles; ++s) units(context - 1 - kStyles + s, t) = style[std::size_t(s)];
      units(context - 1, t) = 1.0f;
    }
    sequence.context = units;
  }
  TrainingOptions o = test::fast_training_options();
  o.seed = 21;
  CdTrainer trainer(file.model, sequences, o);
  for (int e = 0; e < 60; ++e) trainer.run_epoch();

  const auto phase_step = [&](const std::vector<float>& style) {
    dance::MusicContext music(file, "style.gnm");
    music.set_style(style.data(), style.size());
    Dancer dancer(file.model);
    const Eigen::MatrixXf history = sequences[0].motion.middleCols(60 - 4, 4);
    dancer.seed_history(history.data(), 4);
    const std::vector<float> descriptors(DescriptorConfig::size(), 0.0f);
    Eigen::MatrixXf frames(2, 120);
    for (Eigen::Index t = 0; t < frames.cols(); ++t) frames.col(t) = Eigen::Map<const Eigen::Vector2f>(dancer.step(music.hear(descriptors.data())));
    return std::abs(synthetic::mean_phase_step(frames));
  };
  const double cha_cha = phase_step({1, 0, 0, 0}), waltz = phase_step({0, 0, 0, 1}), halfway = phase_step({0.5f, 0, 0, 0.5f});
  MESSAGE("phase step per frame: cha-cha " << cha_cha << " (data " << synthetic::oscillator_speed(0) << "), waltz " << waltz << " (data "
                                           << synthetic::oscillator_speed(1) << "), half of each " << halfway);
  CHECK(cha_cha == doctest::Approx(synthetic::oscillator_speed(0)).epsilon(0.15));
  CHECK(waltz == doctest::Approx(synthetic::oscillator_speed(1)).epsilon(0.15));
  // A blend of the two, which training never saw alone, dances between them.
  CHECK(halfway > 1.1 * waltz);
  CHECK(halfway < 0.9 * cha_cha);
}
