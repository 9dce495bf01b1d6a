#pragma once
// The dance style heard in the music, causally: every extractor frame, a probability for each of
// cha-cha, rumba, tango and waltz (style_names()), from the last few seconds of music only.
// A multinomial logistic regression (style_model.hpp) on standardised running statistics of the
// music (style_features.hpp). Until it has heard the model's settle time, and while the music is
// quiet, the probabilities are drawn towards uniform: a new song, or silence, says "unsure"
// rather than guessing. Everything is allocated in the constructor; the steps allocate nothing.
//
// For the Performer: build it beside the MusicContext from the model file's "style" section (or
// a standalone file); per frame call hear(descriptors, clock values) with the beat clock's
// outputs of the same frame (a clock with default settings at the model's fps), or
// hear(descriptors) to let it run its own clock; read probabilities(); reset() for a new song.
#include "dance/beat_clock.hpp"
#include "dance/style_features.hpp"
#include "dance/style_model.hpp"

#include <array>
#include <string>
#include <vector>

namespace groovenet::dance {

// Standardised features are clipped to this many deviations: music unlike any training song
// cannot push a probability to certainty on one feature alone.
constexpr float kStyleFeatureLimit = 4.0f;

class StyleClassifier {
 public:
  // Throws groovenet::Error naming `source` when the model was trained at another frame rate,
  // on another descriptor layout or on other features than this build computes.
  StyleClassifier(StyleModel model, double fps, const std::string& source);

  const StyleModel& model() const { return model_; }
  void reset();
  // One extractor frame (DescriptorConfig::size() values) with the beat clock's kOutputs values
  // for the same frame.
  void hear(const float* descriptors, const float* beat_clock);
  // The same, with the classifier's own beat clock.
  void hear(const float* descriptors);

  // kStyleCount probabilities in style_names() order, summing to 1, always finite.
  const float* probabilities() const { return probabilities_.data(); }
  // The model's own verdict, before the pull towards uniform.
  const float* model_probabilities() const { return model_probabilities_.data(); }
  int most_likely() const;
  float confidence() const;  // the largest probability
  float entropy() const;     // of probabilities(), in nats: log(4) is "no idea"
  // Whether it has heard the settle time since the start (or the last reset).
  bool settled() const;
  // How much the verdict counts, in [0, 1]: the fraction of the settle time heard, times how
  // clearly the window holds music rather than silence.
  float evidence() const { return evidence_; }

 private:
  StyleModel model_;
  BeatClock clock_;
  StyleFeatures features_;
  float clock_values_[BeatClock::kOutputs];
  std::size_t settle_frames_;
  float evidence_ = 0;
  std::array<float, kStyleCount> probabilities_, model_probabilities_;
};

// What a classifier heard over a song, added frame by frame: whether it heard any music, and the
// mean probabilities over the frames after it had settled (the song's verdict).
class StyleTally {
 public:
  void add(const StyleClassifier& classifier);
  bool heard_music() const { return heard_music_; }
  std::size_t settled_frames() const { return settled_frames_; }
  // Mean probabilities over the settled frames; zeros before the first.
  std::array<double, kStyleCount> mean() const;
  // The style of the largest mean; -1 before a settled frame.
  int most_likely() const;

 private:
  std::array<double, kStyleCount> sum_{};
  std::size_t settled_frames_ = 0;
  bool heard_music_ = false;
};

// The classifier's verdict per frame over a whole song's descriptors (row-major frames x
// DescriptorConfig::size()), frame by frame as the Performer would: frames x kStyleCount.
std::vector<float> style_probabilities_over(const StyleModel& model, double fps, const std::vector<float>& descriptors);

}  // namespace groovenet::dance
