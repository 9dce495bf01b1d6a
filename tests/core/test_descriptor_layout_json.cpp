#include "audio/descriptor_layout_json.hpp"
#include "util/error.hpp"

#include <doctest/doctest.h>

using namespace groovenet;

TEST_CASE("descriptor layout JSON: round trip of the default layout") {
  DescriptorConfig c;
  const auto json = descriptor_layout_to_json(c);
  CHECK(json["delay_frames"] == 12);
  CHECK(json["names"].size() == 61);
  CHECK(json["names"][56] == "pitch");
  const DescriptorConfig back = descriptor_layout_from_json(json, "model.gnm");
  CHECK(back.fps == 60.0);
  CHECK(back.window_seconds == doctest::Approx(0.0667));
  CHECK(back.lowpass_hz == 5.0);
  CHECK(back.delay_frames() == 12);
}

TEST_CASE("descriptor layout JSON: a different layout is refused naming the first mismatch") {
  auto json = descriptor_layout_to_json(DescriptorConfig{});
  std::swap(json["names"][56], json["names"][57]);
  CHECK_THROWS_WITH(descriptor_layout_from_json(json, "model.gnm"),
                    "model.gnm: descriptor layout: descriptor 56 is 'pitch_salience', this build has 'pitch' there "
                    "(61 stored, 61 in this build)");
  json = descriptor_layout_to_json(DescriptorConfig{});
  json["names"].erase(60);
  CHECK_THROWS_WITH(descriptor_layout_from_json(json, "m.gnm"),
                    "m.gnm: descriptor layout: descriptor 60 is '(none)', this build has 'dissonance' there "
                    "(60 stored, 61 in this build)");
  json = descriptor_layout_to_json(DescriptorConfig{});
  json.erase("fps");
  CHECK_THROWS_WITH(descriptor_layout_from_json(json, "m.gnm"),
                    "m.gnm: descriptor layout: field 'fps' is missing or not a number");
  json = descriptor_layout_to_json(DescriptorConfig{});
  json["lowpass_hz"] = 45;
  CHECK_THROWS_WITH(descriptor_layout_from_json(json, "m.gnm"),
                    "m.gnm: descriptor layout: descriptor config: lowpass_hz = 45 is not below half the frame rate");
}

TEST_CASE("descriptor layout JSON: the oversampling round trips, is 1 when absent, and is checked") {
  DescriptorConfig c;
  c.fps = 25;
  c.oversampling = 4;
  auto json = descriptor_layout_to_json(c);
  CHECK(json["oversampling"] == 4);
  CHECK(descriptor_layout_from_json(json, "m.gnm").oversampling == 4);
  json.erase("oversampling");  // a layout written before oversampling existed
  CHECK(descriptor_layout_from_json(json, "m.gnm").oversampling == 1);
  for (const nlohmann::json bad : {nlohmann::json(0), nlohmann::json(17), nlohmann::json(2.5), nlohmann::json("4")}) {
    CAPTURE(bad.dump());
    json["oversampling"] = bad;
    CHECK_THROWS_WITH(descriptor_layout_from_json(json, "m.gnm"), "m.gnm: descriptor layout: field 'oversampling' must be a whole number 1..16");
  }
}
