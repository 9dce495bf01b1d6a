#pragma once
// Style units in a music model's context (Taylor and Hinton's FCRBM gates its factors with a
// style label): one unit per dance style, holding that style's probability, raw in [0, 1] and
// summing to 1, placed after the descriptors and the beat clock, just before the constant unit.
// Training sets them to the take's own style (from its name, DANCE_<C|R|T|W>_n), smoothed towards
// the other styles so that a blend at generation stays near what training saw; at generation a
// fixed style (`generate --style`, Performer::set_style) or the probabilities of the style
// classifier stored beside them (style_classifier.hpp), from the music heard so far.
//
// A model with style units says so in its header's style section,
//   "style": {"styles": ["cha-cha", "rumba", "tango", "waltz"], "classifier": {...}}
// whose names must be its context layout's style units (style_unit_name) in the same order. It is
// read and checked here and nowhere else; a field this build does not read is refused.
#include "dance/style_model.hpp"
#include "model/model_file.hpp"

#include <string>
#include <vector>

namespace groovenet::dance {

// The styles of the dance data (style_names()), in the order of their units.
const std::vector<std::string>& dance_styles();
// The context layout's name for a style's unit: "style." + style.
std::string style_unit_name(const std::string& style);

// How many style units the model's context layout has (0: none).
int style_unit_count(const ModelFile& file);
// The model's style section; empty for a model without one. Throws groovenet::Error naming
// `source` and the problem for a malformed section, one whose styles are not the layout's style
// units, or style units without a section.
std::vector<std::string> style_section_for(const ModelFile& file, const std::string& source);
// Writes the section for `styles`, replacing any earlier one.
void store_style_section(const std::vector<std::string>& styles, ModelFile& file);

// The style of a Tang take from its name (style_of_take in style_model.hpp); throws
// groovenet::Error for a name without one.
int required_style_of_take(const std::string& take_name);
// The index of `name` among `styles`; throws groovenet::Error listing them for another name.
int style_index(const std::string& name, const std::vector<std::string>& styles);

// Training's style units for a take of style `style`: 1 - smoothing on its own unit and
// smoothing spread evenly over all (smoothing in [0, 1)).
std::vector<float> smoothed_one_hot(int style, int count, float smoothing);
// Throws groovenet::Error (opened by `who`) unless `values` are `count` probabilities in
// [0, 1] summing to 1 within 1e-3.
void validate_style_probabilities(const float* values, std::size_t count, std::size_t expected, const char* who);

}  // namespace groovenet::dance
