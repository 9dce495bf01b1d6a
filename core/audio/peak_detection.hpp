#pragma once
// Local maxima of an array with parabolic interpolation, following Essentia's PeakDetection
// (interpolate = true, minPeakDistance = 0): peaks inside [min_position, max_position] above a
// threshold, positions scaled by range / (size - 1). Used for spectral peaks (frequencies in Hz)
// and for the YIN minimum (lags). Storage is taken up front; detect() does not allocate.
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
  };

  // capacity: the largest array size detect() will see.
  PeakDetection(const Settings& settings, std::size_t capacity);

  // Returns the number of peaks found; they are peaks()[0 .. returned), in the chosen order.
  std::size_t detect(const float* array, std::size_t size);
  const Peak* peaks() const { return peaks_.data(); }
  void set_threshold(double threshold) { settings_.threshold = threshold; }

 private:
  Settings settings_;
  std::vector<Peak> peaks_;
};

}  // namespace groovenet
