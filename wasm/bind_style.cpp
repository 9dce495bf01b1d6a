// Embind layer for the style heard in the music (dance/style_classifier.hpp), standalone: built
// from the classifier's JSON (a train-style file, or a model header's "style" section) and the
// frame rate the music is analysed at. JS writes an extractor frame into inputView(), calls
// hear(), and reads the four probabilities (cha-cha, rumba, tango, waltz) from
// probabilitiesView(). hear() never allocates, so the views stay fresh after it.
#include "audio/descriptor_config.hpp"
#include "dance/style_classifier.hpp"
#include "js_error.hpp"
#include "util/error.hpp"

#include <emscripten/bind.h>
#include <emscripten/val.h>

#include <nlohmann/json.hpp>

#include <memory>
#include <string>
#include <vector>

namespace {
using groovenet::wasm::rethrow_as_js_error;
namespace dance = groovenet::dance;

class PageStyleClassifier {
 public:
  PageStyleClassifier(const std::string& json, double fps) {
    nlohmann::json parsed;
    try {
      parsed = nlohmann::json::parse(json);
    } catch (const nlohmann::json::exception& e) {
      throw groovenet::Error(std::string("style classifier: not JSON (") + e.what() + ")");
    }
    classifier_ = std::make_unique<dance::StyleClassifier>(dance::style_model_from_json(parsed, "style classifier"), fps, "style classifier");
    input_.assign(groovenet::DescriptorConfig::size(), 0.0f);
  }
  emscripten::val input_view() { return emscripten::val(emscripten::typed_memory_view(input_.size(), input_.data())); }
  emscripten::val probabilities_view() const {
    return emscripten::val(emscripten::typed_memory_view(dance::kStyleCount, classifier_->probabilities()));
  }
  void hear() { classifier_->hear(input_.data()); }
  void reset() { classifier_->reset(); }
  bool settled() const { return classifier_->settled(); }
  int most_likely() const { return classifier_->most_likely(); }
  float confidence() const { return classifier_->confidence(); }
  float entropy() const { return classifier_->entropy(); }
  float evidence() const { return classifier_->evidence(); }
  std::string styles_json() const { return nlohmann::json(dance::style_names()).dump(); }
  std::size_t descriptor_dimension() const { return input_.size(); }

 private:
  std::unique_ptr<dance::StyleClassifier> classifier_;
  std::vector<float> input_;
};

PageStyleClassifier* make_style_classifier(const std::string& json, double fps) {
  return rethrow_as_js_error([&] { return new PageStyleClassifier(json, fps); });
}
}  // namespace

EMSCRIPTEN_BINDINGS(groovenet_style) {
  emscripten::class_<PageStyleClassifier>("StyleClassifier")
      .constructor(&make_style_classifier, emscripten::allow_raw_pointers())
      .function("inputView", &PageStyleClassifier::input_view)
      .function("probabilitiesView", &PageStyleClassifier::probabilities_view)
      .function("hear", &PageStyleClassifier::hear)
      .function("reset", &PageStyleClassifier::reset)
      .function("stylesJson", &PageStyleClassifier::styles_json)
      .property("settled", &PageStyleClassifier::settled)
      .property("mostLikely", &PageStyleClassifier::most_likely)
      .property("confidence", &PageStyleClassifier::confidence)
      .property("entropy", &PageStyleClassifier::entropy)
      .property("evidence", &PageStyleClassifier::evidence)
      .property("descriptorDimension", &PageStyleClassifier::descriptor_dimension);
}
