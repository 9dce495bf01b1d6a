#include "dance/style_classifier.hpp"

#include "audio/descriptor_config.hpp"
#include "util/error.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace groovenet::dance {
namespace {
// The RMS below which the window counts as silence, and from which it counts fully as music:
// music is heard at an RMS of 0.05 to 0.3, a fade or a pause far below.
constexpr double kQuietRms = 1e-3, kLoudRms = 1e-2;

StyleModel checked(StyleModel model, double fps, const std::string& source) {
  validate_style_model(model, source);
  if (std::abs(model.fps - fps) > 1e-9) {
    char rates[96];
    std::snprintf(rates, sizeof rates, "%g fps, the music is analysed at %g", model.fps, fps);
    throw Error(source + ": the style classifier was trained at " + rates);
  }
  if (model.descriptor_layout != DescriptorConfig::names())
    throw Error(source + ": the style classifier reads another descriptor layout than this build's extractor writes");
  if (model.features != StyleFeatures::names())
    throw Error(source + ": the style classifier was trained on other features than this build computes (" +
                std::to_string(model.features.size()) + " against " + std::to_string(StyleFeatures::size()) + ")");
  return model;
}
}  // namespace

StyleClassifier::StyleClassifier(StyleModel model, double fps, const std::string& source)
    : model_(checked(std::move(model), fps, source)),
      clock_(fps, DescriptorConfig::size()),
      features_(fps, model_.window_seconds),
      settle_frames_(std::size_t(std::ceil(model_.settle_seconds * fps))) {
  reset();
}

void StyleClassifier::reset() {
  clock_.reset();
  features_.reset();
  evidence_ = 0;
  probabilities_.fill(1.0f / float(kStyleCount));
  model_probabilities_ = probabilities_;
}

void StyleClassifier::hear(const float* descriptors) {
  clock_.step(descriptors, clock_values_);
  hear(descriptors, clock_values_);
}

void StyleClassifier::hear(const float* descriptors, const float* beat_clock) {
  features_.step(descriptors, beat_clock);
  const float* x = features_.values();
  const std::size_t n = model_.features.size();
  double logits[kStyleCount];
  double top = -1e300;
  for (std::size_t s = 0; s < kStyleCount; ++s) {
    double sum = model_.bias[s];
    for (std::size_t i = 0; i < n; ++i) {
      const float z = std::clamp((x[i] - model_.mean[i]) / model_.std[i], -kStyleFeatureLimit, kStyleFeatureLimit);
      sum += double(model_.weights[s][i]) * double(std::isfinite(z) ? z : 0.0f);
    }
    logits[s] = sum;
    top = std::max(top, sum);
  }
  double total = 0;
  for (double& l : logits) total += (l = std::exp(l - top));
  const double heard = settle_frames_ ? std::min(1.0, double(features_.frames_heard()) / double(settle_frames_)) : 1.0;
  const double loud = std::clamp(std::log10(std::max(features_.loudness(), 1e-12) / kQuietRms) / std::log10(kLoudRms / kQuietRms), 0.0, 1.0);
  evidence_ = float(heard * loud);
  for (std::size_t s = 0; s < kStyleCount; ++s) {
    model_probabilities_[s] = float(logits[s] / total);
    probabilities_[s] = evidence_ * model_probabilities_[s] + (1 - evidence_) / float(kStyleCount);
  }
}

int StyleClassifier::most_likely() const {
  return int(std::max_element(probabilities_.begin(), probabilities_.end()) - probabilities_.begin());
}

float StyleClassifier::confidence() const { return *std::max_element(probabilities_.begin(), probabilities_.end()); }

float StyleClassifier::entropy() const {
  double h = 0;
  for (float p : probabilities_)
    if (p > 0) h -= double(p) * std::log(double(p));
  return float(h);
}

bool StyleClassifier::settled() const { return features_.frames_heard() >= settle_frames_; }

void StyleTally::add(const StyleClassifier& classifier) {
  heard_music_ = heard_music_ || classifier.evidence() > 0;
  if (!classifier.settled()) return;
  for (std::size_t s = 0; s < kStyleCount; ++s) sum_[s] += double(classifier.probabilities()[s]);
  ++settled_frames_;
}

std::array<double, kStyleCount> StyleTally::mean() const {
  std::array<double, kStyleCount> mean{};
  if (settled_frames_ == 0) return mean;
  for (std::size_t s = 0; s < kStyleCount; ++s) mean[s] = sum_[s] / double(settled_frames_);
  return mean;
}

int StyleTally::most_likely() const {
  if (settled_frames_ == 0) return -1;
  return int(std::max_element(sum_.begin(), sum_.end()) - sum_.begin());
}

std::vector<float> style_probabilities_over(const StyleModel& model, double fps, const std::vector<float>& descriptors) {
  const std::size_t dimension = DescriptorConfig::size();
  if (descriptors.size() % dimension) throw Error("style classifier: descriptor rows are not whole frames");
  StyleClassifier classifier(model, fps, "style model");
  const std::size_t frames = descriptors.size() / dimension;
  std::vector<float> out(frames * kStyleCount);
  for (std::size_t t = 0; t < frames; ++t) {
    classifier.hear(descriptors.data() + t * dimension);
    std::copy_n(classifier.probabilities(), kStyleCount, out.data() + t * kStyleCount);
  }
  return out;
}

}  // namespace groovenet::dance
