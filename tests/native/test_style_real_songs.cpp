// The style classifier on real music: trained on a few training songs of two styles, it names
// the style of the validation takes of those styles, which it never heard.
#include "dance/style_classifier.hpp"
#include "dance/style_training.hpp"
#include "song_descriptor_cache.hpp"

#include <doctest/doctest.h>

#include <filesystem>
#include <string>
#include <vector>

using namespace groovenet;

TEST_CASE("style classifier: trained on six songs, it names the style of unheard cha-cha and waltz songs") {
  const std::filesystem::path root = std::filesystem::path(GROOVENET_SHARED_DATA_DIR) / "tang";
  if (!std::filesystem::is_directory(root)) {
    MESSAGE("skipped: " << root.string() << " is not present (../shared/data holds the test data)");
    return;
  }
  DescriptorConfig config;
  config.fps = 25.0;
  auto song = [&](const std::string& name) { return cli::song_descriptors((root / name / "audio.mp3").string(), config, ""); };
  dance::StyleTrainingSettings settings;
  std::vector<Eigen::MatrixXf> rows;
  std::vector<int> styles;
  for (const char* name : {"DANCE_C_2", "DANCE_C_4", "DANCE_C_6", "DANCE_W_1", "DANCE_W_3", "DANCE_W_4"}) {
    rows.push_back(dance::style_feature_rows(song(name), settings));
    styles.push_back(dance::style_of_take(name));
  }
  const dance::StyleModel model = dance::fit_style_model(rows, styles, settings);
  for (const char* name : {"DANCE_C_7", "DANCE_W_28"}) {
    CAPTURE(name);
    const std::vector<float> p = dance::style_probabilities_over(model, settings.fps, song(name));
    const std::size_t frames = p.size() / dance::kStyleCount, settle = std::size_t(settings.settle_seconds * settings.fps);
    REQUIRE(frames > settle);
    std::size_t right = 0;
    for (std::size_t t = settle; t < frames; ++t) {
      const float* q = p.data() + t * dance::kStyleCount;
      right += std::max_element(q, q + dance::kStyleCount) - q == dance::style_of_take(name);
    }
    CHECK(double(right) / double(frames - settle) > 0.7);
  }
}
