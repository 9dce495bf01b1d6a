#pragma once
// What the style classifier hears of the music: song-level statistics over the last few
// seconds, updated every extractor frame: running means and deviations over an exponential
// window of the beat clock's period (tempo and its stability), the onset strength and the
// loudness, and the running mean of the music's periodicity profile (the onset strength's
// autocorrelation over a log-spaced grid of lags, where tempo and meter both show). It reads only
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
