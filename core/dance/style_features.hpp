#pragma once
// What the style classifier hears of the music: song-level statistics over the last few
// seconds, updated every extractor frame. Running means (and for some, deviations) over an
// exponential window of tempo, tempo stability, onset density, loudness and timbre, and the
// meter: the onset strength's autocorrelation at fractions and multiples of the beat clock's
// period (a waltz repeats every three beats, the other dances every two and four). It reads only
// frames already heard; everything is allocated in the constructor and step() allocates nothing.
#include <cstddef>
#include <string>
#include <vector>

namespace groovenet::dance {

class StyleFeatures {
 public:
  // The features in their order: what a StyleModel's "features" must name.
  static const std::vector<std::string>& names();
  static std::size_t size() { return names().size(); }

  // fps: extractor frames per second; window_seconds: the running statistics' time constant.
  // Frames hold DescriptorConfig::size() values.
  StyleFeatures(double fps, double window_seconds);

  void reset();
  // One extractor frame and the beat clock's outputs for it (BeatClock::step).
  void step(const float* descriptors, const float* beat_clock);

  const float* values() const { return values_.data(); }
  std::size_t frames_heard() const { return frames_; }
  // The running mean of the RMS: how loud the window is.
  double loudness() const { return weight_ > 0 ? loudness_ / weight_ : 0.0; }

 private:
  double fps_, decay_;
  std::vector<double> scalars_, sum_, sum_squares_;  // per-frame values and their running sums
  std::vector<double> onsets_;                       // the onset ring, detrended
  std::size_t head_ = 0, filled_ = 0, frames_ = 0;
  double weight_ = 0, onset_mean_ = 0, loudness_ = 0;
  std::vector<float> values_;
};

}  // namespace groovenet::dance
