#include "dance/music_context.hpp"

#include "dance/model_descriptors.hpp"
#include "dance/style_units.hpp"
#include "util/error.hpp"

#include <algorithm>

namespace groovenet::dance {
namespace {
ContextNormaliser make_normaliser(const ModelFile& file, const std::string& source) {
  const std::size_t context = std::size_t(file.model.dims.context);
  if (context == 1) throw Error(source + ": a context of one unit leaves no room for descriptors");
  const auto descriptors = Eigen::Index(context - 1);  // the last unit is the constant
  Eigen::VectorXf mean = normaliser_values(file.metadata.audio.mean, context, "audio normaliser mean", source, 0.0f).head(descriptors);
  Eigen::VectorXf deviation = normaliser_values(file.metadata.audio.std, context, "audio normaliser std", source, 1.0f).head(descriptors);
  if ((deviation.array() <= 0).any()) throw Error(source + ": an audio normaliser std is not positive");
  return ContextNormaliser(std::move(mean), std::move(deviation));
}
}  // namespace

MusicContext::MusicContext(const ModelFile& file, const std::string& source)
    : normaliser_(make_normaliser(file, source)),
      styles_(style_section_for(file, source)),
      descriptor_dimension_(std::size_t(normaliser_.dimension()) - styles_.size()) {
  if (uses_beat_clock(file)) {
    descriptor_dimension_ -= BeatClock::kOutputs;
    beat_clock_ = std::make_unique<BeatClock>(file.metadata.fps, descriptor_dimension_);
  }
  raw_.setZero(normaliser_.dimension());
  context_.resize(normaliser_.dimension() + 1);
  // Until told otherwise, no style more than another.
  style_.setConstant(Eigen::Index(styles_.size()), styles_.empty() ? 0.0f : 1.0f / float(styles_.size()));
  if (std::optional<StyleModel> model = style_model_of(file, source)) {
    if (!styles_.empty() && styles_ != std::vector<std::string>(style_names().begin(), style_names().end()))
      throw Error(source + ": the style classifier's styles are not the model's style units");
    classifier_.emplace(std::move(*model), file.metadata.fps, source);
  }
}

void MusicContext::set_style(const float* probabilities, std::size_t count) {
  validate_style_probabilities(probabilities, count, styles_.size(), "performer: set_style");
  std::copy_n(probabilities, count, style_.data());
  fixed_style_ = true;
}

void MusicContext::reset() {
  if (beat_clock_) beat_clock_->reset();
  if (classifier_) classifier_->reset();
  if (style_follows_music()) std::copy_n(classifier_->probabilities(), style_.size(), style_.data());
}

const float* MusicContext::hear(const float* descriptors) {
  const float* raw = descriptors;
  if (beat_clock_ || style_.size() > 0) {
    std::copy_n(descriptors, descriptor_dimension_, raw_.data());
    if (beat_clock_) beat_clock_->step(descriptors, raw_.data() + descriptor_dimension_);
    raw = raw_.data();
  }
  if (classifier_) {
    // The classifier reads the same frame and the same clock values as the context.
    if (beat_clock_) classifier_->hear(descriptors, raw_.data() + descriptor_dimension_); else classifier_->hear(descriptors);
    if (style_follows_music()) std::copy_n(classifier_->probabilities(), style_.size(), style_.data());
  }
  normaliser_.apply(raw, context_.data(), kContextLimit);
  put_style();
  return context_.data();
}

const float* MusicContext::silence() {
  context_.setZero();
  put_style();
  return context_.data();
}

void MusicContext::put_style() {
  // The style units are probabilities, given raw (never z-scored), just before the constant.
  const Eigen::Index constant = context_.size() - 1;
  context_.segment(constant - style_.size(), style_.size()) = style_;
  context_[constant] = 1.0f;
}

}  // namespace groovenet::dance
