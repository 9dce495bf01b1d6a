#include "dance/style_units.hpp"

#include "util/error.hpp"

#include <algorithm>
#include <cmath>
#include <set>

namespace groovenet::dance {
namespace {
constexpr const char* kPrefix = "style.";

std::vector<std::string> layout_styles(const ModelFile& file) {
  std::vector<std::string> styles;
  for (const std::string& name : file.metadata.descriptor_layout)
    if (name.rfind(kPrefix, 0) == 0) styles.push_back(name.substr(std::string(kPrefix).size()));
  return styles;
}
}  // namespace

const std::vector<std::string>& dance_styles() {
  static const std::vector<std::string> styles(style_names().begin(), style_names().end());
  return styles;
}

std::string style_unit_name(const std::string& style) { return kPrefix + style; }

int style_unit_count(const ModelFile& file) { return int(layout_styles(file).size()); }

std::vector<std::string> style_section_for(const ModelFile& file, const std::string& source) {
  const nlohmann::json& section = file.metadata.style;
  const std::vector<std::string> units = layout_styles(file);
  const auto fail = [&](const std::string& problem) { throw Error(source + ": " + problem); };
  if (section.is_null()) {
    if (!units.empty()) fail("the context has " + std::to_string(units.size()) + " style units but the header has no style section");
    return {};
  }
  if (!section.is_object()) fail("style must be an object");
  for (auto it = section.begin(); it != section.end(); ++it)
    if (it.key() != "styles" && it.key() != "classifier") fail("style." + it.key() + " is not a style setting");
  // A model without style units may still carry the classifier, to show what it hears.
  if (!section.contains("styles")) {
    if (units.empty() && section.contains("classifier")) return {};
    fail("style.styles is missing");
  }
  const nlohmann::json& names = section["styles"];
  if (!names.is_array() || names.empty()) fail("style.styles must be a non-empty array of style names");
  std::vector<std::string> styles;
  std::set<std::string> seen;
  for (const nlohmann::json& name : names) {
    if (!name.is_string() || name.get<std::string>().empty()) fail("style.styles holds a non-name: " + name.dump());
    if (!seen.insert(name.get<std::string>()).second) fail("style.styles names '" + name.get<std::string>() + "' twice");
    styles.push_back(name.get<std::string>());
  }
  if (styles != units) {
    std::string layout;
    for (const std::string& unit : units) layout += (layout.empty() ? "" : ", ") + unit;
    fail("style.styles does not match the context's style units (" + (layout.empty() ? std::string("none") : layout) + ")");
  }
  return styles;
}

void store_style_section(const std::vector<std::string>& styles, ModelFile& file) {
  nlohmann::json& section = file.metadata.style;
  if (styles.empty()) {
    if (section.is_object()) section.erase("styles");
    if (section.is_object() && section.empty()) section = nullptr;
    return;
  }
  if (!section.is_object()) section = nlohmann::json::object();
  section["styles"] = styles;
}

int required_style_of_take(const std::string& take_name) {
  const int style = style_of_take(take_name);
  if (style < 0) throw Error(take_name + ": the take's name gives no style (expected DANCE_<C|R|T|W>_n)");
  return style;
}

int style_index(const std::string& name, const std::vector<std::string>& styles) {
  const auto found = std::find(styles.begin(), styles.end(), name);
  if (found != styles.end()) return int(found - styles.begin());
  std::string list;
  for (const std::string& style : styles) list += (list.empty() ? "" : ", ") + style;
  throw Error("style '" + name + "' is not one of the model's: " + (list.empty() ? std::string("it has no style units") : list));
}

std::vector<float> smoothed_one_hot(int style, int count, float smoothing) {
  if (style < 0 || style >= count) throw Error("style " + std::to_string(style) + " is not one of " + std::to_string(count));
  if (!(smoothing >= 0 && smoothing < 1)) throw Error("style smoothing must be in [0, 1)");
  std::vector<float> units(std::size_t(count), smoothing / float(count));
  units[std::size_t(style)] += 1.0f - smoothing;
  return units;
}

void validate_style_probabilities(const float* values, std::size_t count, std::size_t expected, const char* who) {
  if (count != expected)
    throw Error(std::string(who) + ": " + std::to_string(count) + " style probabilities, the model has " + std::to_string(expected) + " styles");
  double sum = 0;
  for (std::size_t i = 0; i < count; ++i) {
    if (!(values[i] >= 0 && values[i] <= 1)) throw Error(std::string(who) + ": a style probability is outside [0, 1]");
    sum += values[i];
  }
  if (std::abs(sum - 1) > 1e-3) throw Error(std::string(who) + ": the style probabilities sum to " + std::to_string(sum) + ", not 1");
}

}  // namespace groovenet::dance
