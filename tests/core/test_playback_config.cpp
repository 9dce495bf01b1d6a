// The playback section of a model file (dance/playback_config.hpp): written and read back whole,
// checked against the model, and refused field by field with the file and the field named.
#include "dance/model_descriptors.hpp"
#include "dance/playback_config.hpp"
#include "model/model_file.hpp"
#include "util/error.hpp"

#include <doctest/doctest.h>

#include <string>

using namespace groovenet;

namespace {
ModelFile music_model(bool beat_clock) {
  ModelFile file;
  file.model = Fcrbm::initialised({2, 4, 4, 4, 4, 2, int(dance::context_layout(beat_clock).size()), 0}, 1, 0.01f);
  dance::store_descriptor_layout(25, file, beat_clock);
  return file;
}

ModelFile pattern_model(int labels) {
  ModelFile file;
  file.model.dims.visible = 2;
  file.model.dims.labels = labels;
  return file;
}

// The same file with one field of its playback section replaced (a JSON pointer).
ModelFile with_field(ModelFile file, const std::string& pointer, const nlohmann::json& value) {
  file.metadata.playback[nlohmann::json::json_pointer(pointer)] = value;
  return file;
}
}  // namespace

TEST_CASE("playback config: every setting round-trips through the model file") {
  ModelFile file = music_model(true);
  dance::PlaybackConfig config;
  config.analysis = {0.05, 4.0};
  config.output_smoothing = {0.4f, 2};
  config.motion_gain.gain = 1.5f;
  config.motion_gain.mean_seconds = 3.0f;
  config.motion_gain.per_dimension = {2.5f, 0.5f};
  config.foot_contact_height_m = 0.025;
  dance::store_playback_config(config, file);
  const std::vector<std::uint8_t> bytes = encode_model_file(file);
  const ModelFile loaded = decode_model_file(bytes.data(), bytes.size(), "m.gnm");
  CHECK(loaded.metadata.playback["version"] == 1);
  const dance::PlaybackConfig back = dance::playback_config_for(loaded, "m.gnm");
  CHECK(back.analysis.window_seconds == 0.05);
  CHECK(back.analysis.lowpass_hz == 4.0);
  CHECK_FALSE(back.pattern_clock.has_value());
  CHECK(back.output_smoothing.amount == 0.4f);
  CHECK(back.output_smoothing.order == 2);
  CHECK(back.motion_gain.gain == 1.5f);
  CHECK(back.motion_gain.mean_seconds == 3.0f);
  CHECK(back.motion_gain.per_dimension == std::vector<float>{2.5f, 0.5f});
  CHECK(back.motion_gain.per_pattern.empty());
  CHECK(back.foot_contact_height_m == 0.025);
  const DescriptorConfig descriptors = dance::descriptor_config_for(loaded, "m.gnm");
  CHECK(descriptors.fps == 25.0);
  CHECK(descriptors.window_seconds == 0.05);
  CHECK(descriptors.lowpass_hz == 4.0);
}

TEST_CASE("playback config: a pattern model keeps its pattern clock and its gains per pattern") {
  ModelFile file = pattern_model(12);
  dance::PlaybackConfig config;
  config.pattern_clock = dance::PatternClock{4, 0.5};
  config.motion_gain.per_pattern = {{2.0f, 2.0f}, {1.0f, 1.5f}, {1.25f, 1.25f}};
  dance::store_playback_config(config, file);
  const dance::PlaybackConfig back = dance::playback_config_for(file, "p.gnm");
  REQUIRE(back.pattern_clock.has_value());
  CHECK(back.pattern_clock->bins == 4);
  CHECK(back.pattern_clock->period_s == 0.5);
  CHECK(back.motion_gain.per_pattern == config.motion_gain.per_pattern);
  // Three patterns of four bins: gains for two are refused, and so is a clock the labels do not divide by.
  CHECK_THROWS_WITH_AS(dance::playback_config_for(with_field(file, "/motion_gain/per_pattern", {{2.0, 2.0}, {1.0, 1.0}}), "p.gnm"),
                       "p.gnm: playback.motion_gain.per_pattern has gains for 2 patterns, the model has 3", Error);
  CHECK_THROWS_WITH_AS(dance::playback_config_for(with_field(file, "/pattern_clock/bins", 5), "p.gnm"),
                       "p.gnm: playback.pattern_clock: the model's 12 labels are not patterns times 5 phase bins", Error);
  CHECK_THROWS_WITH_AS(dance::playback_config_for(with_field(file, "/pattern_clock/bins", 0), "p.gnm"),
                       "p.gnm: playback.pattern_clock.bins must be 1..64", Error);
  CHECK_THROWS_WITH_AS(dance::playback_config_for(with_field(file, "/pattern_clock/period_s", -1), "p.gnm"),
                       "p.gnm: playback.pattern_clock.period_s must be in (0, 60) seconds", Error);
  CHECK_THROWS_WITH_AS(dance::playback_config_for(with_field(file, "/pattern_clock/bins", "4"), "p.gnm"),
                       "p.gnm: playback.pattern_clock.bins must be an integer", Error);
  CHECK_THROWS_WITH_AS(dance::playback_config_for(with_field(file, "/motion_gain/per_pattern", {{2.0, 2.0}, 7, {1.0, 1.0}}), "p.gnm"),
                       "p.gnm: playback.motion_gain.per_pattern[1] must be an array of numbers", Error);
}

TEST_CASE("playback config: a file without the section, or of another version, is refused by name") {
  ModelFile old = music_model(false);
  old.metadata.provenance["output_smoothing"] = 0.4;  // where files before the section kept it
  CHECK_THROWS_WITH_AS(dance::playback_config_for(old, "old.gnm"), doctest::Contains("old.gnm: no playback section"), Error);
  CHECK_THROWS_WITH_AS(dance::descriptor_config_for(old, "old.gnm"), doctest::Contains("retrain or migrate it"), Error);
  ModelFile file = music_model(false);
  dance::store_playback_config({}, file);
  CHECK_THROWS_WITH_AS(dance::playback_config_for(with_field(file, "/version", 2), "m.gnm"),
                       "m.gnm: playback.version is 2; this build reads version 1", Error);
  file.metadata.playback = nlohmann::json::array();
  CHECK_THROWS_WITH_AS(dance::playback_config_for(file, "m.gnm"), "m.gnm: playback must be an object", Error);
}

TEST_CASE("playback config: each bad field is refused with the file and the field named") {
  ModelFile file = music_model(false);
  dance::store_playback_config({}, file);
  const auto refused = [&](const std::string& pointer, const nlohmann::json& value) {
    try {
      dance::playback_config_for(with_field(file, pointer, value), "model.gnm");
    } catch (const Error& e) {
      return std::string(e.what());
    }
    return std::string("accepted");
  };
  CHECK(refused("/output_smoothing/order", 5) == "model.gnm: playback.output_smoothing.order must be 1..4");
  CHECK(refused("/output_smoothing/order", 1.5) == "model.gnm: playback.output_smoothing.order must be an integer");
  CHECK(refused("/output_smoothing/amount", 1.0) == "model.gnm: playback.output_smoothing.amount must be in [0, 1)");
  CHECK(refused("/output_smoothing/amount", "0.3") == "model.gnm: playback.output_smoothing.amount must be a number");
  CHECK(refused("/analysis/window_seconds", 0) == "model.gnm: playback.analysis.window_seconds must be in (0, 1) seconds");
  CHECK(refused("/analysis/lowpass_hz", -1) == "model.gnm: playback.analysis.lowpass_hz must be >= 0 (0: no low-pass)");
  CHECK(refused("/foot_contact_height_m", 1.5) == "model.gnm: playback.foot_contact_height_m must be in [0, 1) metres");
  CHECK(refused("/motion_gain/per_dimension", {1.0, "x"}) == "model.gnm: playback.motion_gain.per_dimension holds a non-number: \"x\"");
  CHECK(refused("/motion_gain/per_dimension", {1.0, 1.0, 1.0}).find("3 per-dimension motion gains for 2 dimensions") != std::string::npos);
  CHECK(refused("/motion_gain/per_pattern", {{1.0, 1.0}}) ==
        "model.gnm: playback.motion_gain.per_pattern is given, but the model dances to music, not patterns");
  CHECK(refused("/beat_clock", {{"tempo_prior_seconds", 0}}) == "model.gnm: playback.beat_clock is not a playback setting");
  CHECK(refused("/pattern_clock", {{"bins", 4}, {"period_s", 0.5}}) ==
        "model.gnm: playback.pattern_clock is given, but the model dances to music, not patterns");
  CHECK(refused("/output_smoothing_order", 2) == "model.gnm: playback.output_smoothing_order is not a playback setting");
  CHECK(refused("/motion_gain/per_dim", {}) == "model.gnm: playback.motion_gain.per_dim is not a playback setting");
  nlohmann::json without = file.metadata.playback;
  without.erase("motion_gain");
  ModelFile missing = file;
  missing.metadata.playback = without;
  CHECK_THROWS_WITH_AS(dance::playback_config_for(missing, "model.gnm"), "model.gnm: playback.motion_gain is missing", Error);
}

