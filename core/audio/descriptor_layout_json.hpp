#pragma once
// The descriptor layout as a model file stores it (a JSON object in its header), and the check a
// loader makes: a model trained on other descriptors, or in another order, is refused by name.
//   {"fps": 60, "window_seconds": 0.0667, "lowpass_hz": 5, "delay_frames": 12,
//    "names": ["rms", "bark_00", ...]}
// sample_rate is not part of it: the same model runs at whatever rate the audio has.
#include "audio/descriptor_config.hpp"

#include <nlohmann/json.hpp>

#include <optional>
#include <string>

namespace groovenet {

nlohmann::json descriptor_layout_to_json(const DescriptorConfig& config);

// source names the file in error messages ("model.gnm: descriptor 57 is 'pitch', this build
// has 'pitch_salience' there"). Returns the config (sample_rate left at its default).
DescriptorConfig descriptor_layout_from_json(const nlohmann::json& layout, const std::string& source);

// An oversampling as a header stores it: a whole number 1..kMaxOversampling, or nullopt (the
// layout's and the model provenance's readers each name the field in their message).
std::optional<std::size_t> oversampling_from_json(const nlohmann::json& value);
// "a whole number 1..16", for those messages.
std::string oversampling_rule();

}  // namespace groovenet
