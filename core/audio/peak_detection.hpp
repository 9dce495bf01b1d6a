#pragma once
// Local maxima of an array with parabolic interpolation, following Essentia's PeakDetection
// (interpolate = true, minPeakDistance = 0): peaks inside [min_position, max_position] above a
// threshold, positions scaled by range / (size - 1). Used for spectral peaks (frequencies in Hz)
// and for the YIN minimum (lags). Storage is taken up front; detect() does not allocate.
//
// Speed: Essentia's walk down and up the array branches on every value, and on noisy spectra and
// YIN curves those branches are coin flips. When the scanned span has no two equal neighbours
// and no non-finite value (the usual case), the walk finds exactly the strict local maxima, so
// detect() takes them with one branch-free pass instead; otherwise (plateaus, NaN, very short
// arrays) it walks as Essentia does. Both paths give the same peaks (tests/core/test_peak_detection.cpp).
#include <cstddef>
#include <vector>

namespace groovenet {

struct Peak {
  float position;
  float value;
};

class PeakDetection {
 public:
  enum class Order { kByPosition, kByValue };

  struct Settings {
    double range = 1.0;
    std::size_t max_peaks = 100;
    double min_position = 0.0;
    double max_position = 1.0;
    double threshold = -1e6;
    Order order = Order::kByPosition;
    bool always_walk = false;  // for tests: Essentia's walk even where the branch-free pass applies
  };

  // capacity: the largest array size detect() will see.
  PeakDetection(const Settings& settings, std::size_t capacity);

  // Returns the number of peaks found; they are peaks()[0 .. returned), in the chosen order.
  std::size_t detect(const float* array, std::size_t size);
  const Peak* peaks() const { return peaks_.data(); }
  void set_threshold(double threshold) { settings_.threshold = threshold; }

 private:
  std::size_t walk(const float* array, int size, int start);
  // Returns false, having found nothing, when the span needs the walk.
  bool strict_maxima(const float* array, int size, int start, std::size_t& count);
  std::size_t order_and_keep(std::size_t count);

  Settings settings_;
  std::vector<Peak> peaks_;
  std::vector<int> candidates_;  // indices of strict local maxima, for the branch-free pass
};

}  // namespace groovenet
