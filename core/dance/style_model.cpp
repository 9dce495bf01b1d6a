#include "dance/style_model.hpp"

#include "util/error.hpp"

#include <cmath>
#include <set>

namespace groovenet::dance {
namespace {
using nlohmann::json;
constexpr float kMaxAbsValue = 1e6f;

class Reader {
 public:
  Reader(const json& object, const std::string& source) : object_(object), source_(source) {
    if (!object_.is_object()) fail("style must be an object");
  }
  [[noreturn]] void fail(const std::string& problem) const { throw Error(source_ + ": " + problem); }
  const json& at(const char* key) {
    known_.insert(key);
    if (!object_.contains(key)) fail(std::string("style.") + key + " is missing");
    return object_[key];
  }
  double number(const char* key) {
    const json& value = at(key);
    if (!value.is_number()) fail(std::string("style.") + key + " must be a number");
    return value.get<double>();
  }
  std::vector<std::string> strings(const char* key) {
    const json& value = at(key);
    if (!value.is_array()) fail(std::string("style.") + key + " must be an array of strings");
    std::vector<std::string> out;
    for (const json& x : value) {
      if (!x.is_string()) fail(std::string("style.") + key + " holds a non-string: " + x.dump());
      out.push_back(x.get<std::string>());
    }
    return out;
  }
  std::vector<float> numbers(const json& value, const std::string& where) const {
    if (!value.is_array()) fail(where + " must be an array of numbers");
    std::vector<float> out;
    for (const json& x : value) {
      if (!x.is_number()) fail(where + " holds a non-number: " + x.dump());
      out.push_back(x.get<float>());
    }
    return out;
  }
  std::vector<float> numbers(const char* key) { return numbers(at(key), std::string("style.") + key); }
  void no_others() const {
    for (auto it = object_.begin(); it != object_.end(); ++it)
      if (!known_.count(it.key())) fail("style." + it.key() + " is not a style classifier field");
  }

 private:
  const json& object_;
  const std::string& source_;
  std::set<std::string> known_;
};

void check_values(const std::vector<float>& values, std::size_t expected, const std::string& where, const std::string& source) {
  if (values.size() != expected)
    throw Error(source + ": " + where + " has " + std::to_string(values.size()) + " values, expected " + std::to_string(expected));
  for (std::size_t i = 0; i < values.size(); ++i)
    if (!std::isfinite(values[i]) || std::abs(values[i]) > kMaxAbsValue)
      throw Error(source + ": " + where + "[" + std::to_string(i) + "] is not a finite value of sensible size");
}
}  // namespace

const std::array<std::string, kStyleCount>& style_names() {
  static const std::array<std::string, kStyleCount> names{"cha-cha", "rumba", "tango", "waltz"};
  return names;
}

int style_of_take(const std::string& name) {
  std::string tail = name.rfind("DANCE_", 0) == 0 ? name.substr(6) : name;
  if (tail.size() < 2 || tail[1] != '_') return -1;
  switch (tail[0]) {
    case 'C': return 0;
    case 'R': return 1;
    case 'T': return 2;
    case 'W': return 3;
    default: return -1;
  }
}

void validate_style_model(const StyleModel& model, const std::string& source) {
  const auto fail = [&](const std::string& problem) { throw Error(source + ": style." + problem); };
  if (!(model.fps > 0 && model.fps <= 1000)) fail("fps must be in (0, 1000]");
  if (model.descriptor_layout.empty()) fail("descriptor_layout is empty");
  if (!(model.window_seconds >= 0.1 && model.window_seconds <= 60)) fail("window_seconds must be in [0.1, 60]");
  if (!(model.settle_seconds >= 0 && model.settle_seconds <= 120)) fail("settle_seconds must be in [0, 120]");
  if (model.features.empty()) fail("features is empty");
  const std::size_t n = model.features.size();
  check_values(model.mean, n, "style.mean", source);
  check_values(model.std, n, "style.std", source);
  for (std::size_t i = 0; i < n; ++i)
    if (!(model.std[i] > 0)) fail("std[" + std::to_string(i) + "] must be positive");
  for (std::size_t s = 0; s < kStyleCount; ++s) check_values(model.weights[s], n, "style.weights[" + std::to_string(s) + "]", source);
  check_values(std::vector<float>(model.bias.begin(), model.bias.end()), kStyleCount, "style.bias", source);
}

StyleModel style_model_from_json(const json& section, const std::string& source) {
  Reader r(section, source);
  const json& version = r.at("version");
  if (!version.is_number_integer()) r.fail("style.version must be an integer");
  if (version.get<int>() != StyleModel::kVersion)
    r.fail("style.version is " + version.dump() + "; this build reads version " + std::to_string(StyleModel::kVersion));
  const std::vector<std::string> styles = r.strings("styles");
  if (styles != std::vector<std::string>(style_names().begin(), style_names().end()))
    r.fail("style.styles must be [\"cha-cha\", \"rumba\", \"tango\", \"waltz\"], in that order");
  StyleModel model;
  model.fps = r.number("fps");
  model.descriptor_layout = r.strings("descriptor_layout");
  model.window_seconds = r.number("window_seconds");
  model.settle_seconds = r.number("settle_seconds");
  model.features = r.strings("features");
  model.mean = r.numbers("mean");
  model.std = r.numbers("std");
  const json& weights = r.at("weights");
  if (!weights.is_array() || weights.size() != kStyleCount) r.fail("style.weights must be an array of one array per style");
  for (std::size_t s = 0; s < kStyleCount; ++s) model.weights[s] = r.numbers(weights[s], "style.weights[" + std::to_string(s) + "]");
  const std::vector<float> bias = r.numbers("bias");
  if (bias.size() != kStyleCount) r.fail("style.bias must hold one number per style");
  std::copy(bias.begin(), bias.end(), model.bias.begin());
  r.no_others();
  validate_style_model(model, source);
  return model;
}

json style_model_to_json(const StyleModel& model) {
  validate_style_model(model, "style model");
  json weights = json::array();
  for (const auto& row : model.weights) weights.push_back(row);
  return {{"version", StyleModel::kVersion},
          {"styles", style_names()},
          {"fps", model.fps},
          {"descriptor_layout", model.descriptor_layout},
          {"window_seconds", model.window_seconds},
          {"settle_seconds", model.settle_seconds},
          {"features", model.features},
          {"mean", model.mean},
          {"std", model.std},
          {"weights", weights},
          {"bias", model.bias}};
}

std::optional<StyleModel> style_model_of(const ModelFile& file, const std::string& source) {
  const nlohmann::json& section = file.metadata.style;
  if (!section.is_object() || !section.contains("classifier")) return std::nullopt;
  return style_model_from_json(section["classifier"], source);
}

void store_style_model(const StyleModel& model, ModelFile& file) {
  if (!file.metadata.style.is_object()) file.metadata.style = nlohmann::json::object();
  file.metadata.style["classifier"] = style_model_to_json(model);
}

}  // namespace groovenet::dance
