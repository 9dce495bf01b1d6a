#include "audio/peak_detection.hpp"

#include "util/error.hpp"

#include <algorithm>
#include <cmath>

namespace groovenet {
namespace {
// Parabola through three neighbouring values (Essentia's PeakDetection::interpolate).
Peak interpolate(float left, float middle, float right, int bin, double scale) {
  const float delta = 0.5f * ((left - right) / (left - 2.0f * middle + right));
  return Peak{float((bin + delta) * scale), middle - 0.25f * (left - right) * delta};
}
}  // namespace

PeakDetection::PeakDetection(const Settings& settings, std::size_t capacity)
    : settings_(settings), peaks_(capacity + 2) {
  if (capacity < 2) throw Error("peak detection: arrays need at least 2 values");
}

std::size_t PeakDetection::detect(const float* array, std::size_t array_size) {
  const int size = int(array_size);
  if (size < 2 || array_size + 2 > peaks_.size()) {
    throw Error("peak detection: array of " + std::to_string(array_size) +
                " values does not fit the configured capacity");
  }
  const double scale = settings_.range / double(size - 1);
  const float threshold = float(settings_.threshold);
  std::size_t count = 0;
  // A peak next to a NaN would be NaN itself, and NaN breaks the sort's ordering: leave it out.
  auto add = [&](Peak peak) {
    if (std::isfinite(peak.value) && std::isfinite(peak.position)) peaks_[count++] = peak;
  };

  int i = std::max(0, int(std::ceil(settings_.min_position / scale)));
  if (i + 1 < size && array[i] > array[i + 1] && array[i] > threshold) {
    add(Peak{float(i * scale), array[i]});
  }
  for (;;) {
    const int start = i;
    while (i + 1 < size - 1 && array[i] >= array[i + 1]) ++i;  // going down
    while (i + 1 < size - 1 && array[i] < array[i + 1]) ++i;   // climbing
    int j = i;
    while (j + 1 < size - 1 && array[j] == array[j + 1]) ++j;  // plateau
    if (j + 1 < size - 1 && array[j + 1] < array[j] && array[j] > threshold) {
      Peak peak = j != i ? Peak{float((i + j) * 0.5 * scale), array[i]}
                         : interpolate(array[j - 1], array[j], array[j + 1], j, scale);
      if (peak.position > settings_.max_position) break;
      add(peak);
    }
    i = j;
    // With finite values every pass moves on; a NaN compares false both ways and would stall the
    // scan forever (found by fuzzing): step over it.
    if (i == start && i + 1 < size - 1) ++i;
    if (i + 1 >= size - 1) {
      if (i == size - 2 && array[i - 1] < array[i] && array[i + 1] < array[i] && array[i] > threshold) {
        add(interpolate(array[i - 1], array[i], array[i + 1], j, scale));
      }
      break;
    }
  }
  const double last = settings_.max_position / scale;
  if (size - 2 < last && last <= size - 1 && array[size - 1] > array[size - 2] &&
      array[size - 1] > threshold) {
    add(Peak{float((size - 1) * scale), array[size - 1]});
  }

  const std::size_t kept = std::min(count, settings_.max_peaks);
  if (settings_.order == Order::kByValue) {
    // Descending value; equal values keep the lower position first (as Essentia). Positions are
    // distinct, so this order is total and only the kept peaks need sorting: the YIN minimum
    // keeps 1 of the hundreds of local extrema of a noisy frame (a linear scan, not a sort).
    const auto by_value = [](const Peak& a, const Peak& b) {
      return a.value != b.value ? a.value > b.value : a.position < b.position;
    };
    if (kept == 1) {
      std::iter_swap(peaks_.begin(), std::min_element(peaks_.begin(), peaks_.begin() + count, by_value));
    } else {
      std::partial_sort(peaks_.begin(), peaks_.begin() + kept, peaks_.begin() + count, by_value);
    }
  }
  return kept;
}

}  // namespace groovenet
