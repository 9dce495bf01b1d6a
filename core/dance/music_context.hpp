#pragma once
// The first stage of a music model's Performer: the FCRBM's context from an extractor frame.
// The frame's descriptors, followed by the beat clock's values for a model that has the clock
// (beat_clock.hpp, computed here from the frames heard so far), z-scored by the training
// statistics and clipped to kContextLimit, then for a model with style units the style's
// probabilities as they are (style_units.hpp), then the constant unit (model_descriptors.hpp).
// Everything is allocated in the constructor; the steps allocate nothing.
#include "dance/beat_clock.hpp"
#include "dance/context_normaliser.hpp"
#include "dance/style_classifier.hpp"
#include "model/model_file.hpp"

#include <Eigen/Core>

#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace groovenet::dance {

class MusicContext {
 public:
  // Throws groovenet::Error naming `source` for statistics of the wrong size, a context of one
  // unit (no room for descriptors), or a missing or malformed style section.
  MusicContext(const ModelFile& file, const std::string& source);

  // Raw values per extractor frame (without the clock's, which are computed here).
  std::size_t descriptor_dimension() const { return descriptor_dimension_; }
  const BeatClock* beat_clock() const { return beat_clock_.get(); }
  // The model's styles, in the order of its style units; empty for a model without them.
  const std::vector<std::string>& styles() const { return styles_; }
  // The style units' values from the next frame on: `count` probabilities (styles().size() of
  // them, each in [0, 1], summing to 1; throws groovenet::Error otherwise), fixed from then on:
  // the classifier, if any, no longer sets them. A new song keeps the style. Until it is called
  // the units hold the classifier's probabilities, or without one every style alike.
  void set_style(const float* probabilities, std::size_t count);
  const Eigen::VectorXf& style() const { return style_; }
  // The classifier of the style heard in the music, stored in the model's style section; null
  // for a model without one. It hears every frame, also while a fixed style dances.
  const StyleClassifier* style_classifier() const { return classifier_ ? &*classifier_ : nullptr; }
  // Whether the style units follow the classifier (they do until set_style).
  bool style_follows_music() const { return classifier_ && !styles_.empty() && !fixed_style_; }
  // Back to silence (a new song).
  void reset();
  // The context for one extractor frame of descriptor_dimension() values. A non-finite
  // descriptor (it should not happen) reads as the mean, so it cannot poison the history.
  const float* hear(const float* descriptors);
  // Every value at its training mean (z = 0, the clock's included; the style units keep the
  // style): the evaluation's motion-only baseline.
  const float* silence();

 private:
  void put_style();

  ContextNormaliser normaliser_;
  std::vector<std::string> styles_;
  std::optional<StyleClassifier> classifier_;
  bool fixed_style_ = false;
  std::unique_ptr<BeatClock> beat_clock_;  // null for a model without it
  std::size_t descriptor_dimension_;
  Eigen::VectorXf raw_, context_, style_;
};

}  // namespace groovenet::dance
