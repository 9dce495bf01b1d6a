#include "audio/peak_detection.hpp"

#include "util/error.hpp"
#include "util/lane4.hpp"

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
    : settings_(settings), peaks_(capacity + 2), candidates_(capacity + 2) {
  if (capacity < 2) throw Error("peak detection: arrays need at least 2 values");
}

std::size_t PeakDetection::detect(const float* array, std::size_t array_size) {
  const int size = int(array_size);
  if (size < 2 || array_size + 2 > peaks_.size()) {
    throw Error("peak detection: array of " + std::to_string(array_size) +
                " values does not fit the configured capacity");
  }
  const double scale = settings_.range / double(size - 1);
  const int start = std::max(0, int(std::ceil(settings_.min_position / scale)));
  std::size_t count = 0;
  if (settings_.always_walk || !strict_maxima(array, size, start, count)) count = walk(array, size, start);
  return order_and_keep(count);
}

// Essentia's walk: down, up, over a plateau; a peak where the walk turns down.
std::size_t PeakDetection::walk(const float* array, int size, int i) {
  const double scale = settings_.range / double(size - 1);
  const float threshold = float(settings_.threshold);
  std::size_t count = 0;
  // A peak next to a NaN would be NaN itself, and NaN breaks the sort's ordering: leave it out.
  auto add = [&](Peak peak) {
    if (std::isfinite(peak.value) && std::isfinite(peak.position)) peaks_[count++] = peak;
  };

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
  return count;
}

// The walk's peaks when the values it visits have no equal neighbours and are all finite:
//   - array[start], unless it rises (the walk starts on a slope);
//   - every strict local maximum j in (start, size - 2), interpolated, until one lies past
//     max_position (the walk stops there);
//   - then, if the walk did not stop, one at size - 2 (the walk adds it without the
//     max_position test, and so does this);
//   - array[size - 1] when max_position falls on the last interval and the array ends rising.
// The interpolated position of j lies within half a bin of j, so the pass can end at the last j
// that may lie within max_position; past it, the walk only needs to know whether another maximum
// comes before size - 2, which a short scan finds (it stops at the first one).
// In the pass only the index is stored for every value, and the count moves on only for a
// maximum: no branch depends on the data (four values at a time, util/lane4.hpp).
bool PeakDetection::strict_maxima(const float* array, int size, int start, std::size_t& count) {
  if (size < 4 || start + 3 > size - 1) return false;
  const double scale = settings_.range / double(size - 1);
  const float threshold = float(settings_.threshold);
  // One bin more than the half-bin bound, so that rounding in the interpolation cannot matter.
  const double reach = std::floor(settings_.max_position / scale + 0.5) + 1.0;
  const int end = reach < double(size - 2) ? std::max(start + 1, int(reach)) : size - 2;  // last j of the pass
  auto finite = [](float x) { return x - x == 0.0f; };
  int suspicious = int(!finite(array[start])) | int(array[end] == array[end + 1]) | int(!finite(array[end + 1]));
  std::size_t found = 0;
  int* candidates = candidates_.data();
  int j = start + 1;
  // Four values at a time: the tests as vector compares, then each lane's index stored and
  // counted (a lane's mask is -1 where it holds a maximum).
  const Lane4 threshold4 = splat4(threshold), zero4 = splat4(0.0f);
  Mask4 bad = Mask4{0, 0, 0, 0};
  for (; j + 3 <= end; j += 4) {
    const Lane4 left = load4(array + j - 1), middle = load4(array + j), right = load4(array + j + 1);
    bad |= (left == middle) | ((middle - middle) != zero4);
    const Mask4 peak = (left < middle) & (middle > right) & (middle > threshold4);
    for (int l = 0; l < 4; ++l) {
      candidates[found] = j + l;
      found -= std::size_t(std::ptrdiff_t(peak[l]));
    }
  }
  suspicious |= bad[0] | bad[1] | bad[2] | bad[3];
  for (; j <= end; ++j) {
    const float left = array[j - 1], middle = array[j], right = array[j + 1];
    suspicious |= int(left == middle) | int(!finite(middle));
    candidates[found] = j;
    found += std::size_t(int(left < middle) & int(middle > right) & int(middle > threshold));
  }
  if (suspicious) return false;

  count = 0;
  auto add = [&](Peak peak) {
    if (std::isfinite(peak.value) && std::isfinite(peak.position)) peaks_[count++] = peak;
  };
  if (array[start] > array[start + 1] && array[start] > threshold) add(Peak{float(start * scale), array[start]});
  // Only the best peak kept (the YIN minimum): a maximum that cannot beat the best so far is not
  // interpolated. Its vertex lies at most 1/8 of its larger drop above it, so with twice that
  // margin float rounding cannot matter; a later peak that ties loses to the earlier one anyway.
  // Where a vertex could fall past max_position the full test runs.
  const bool best_only = settings_.order == Order::kByValue && settings_.max_peaks == 1;
  const double surely_inside = settings_.max_position / scale - 1.0;
  float best = count > 0 ? peaks_[0].value : -INFINITY;
  bool stopped = false;
  for (std::size_t c = 0; c < found && !stopped; ++c) {
    const int j = candidates[c];
    if (best_only && double(j) < surely_inside) {
      const float middle = array[j];
      if (middle + 0.25f * std::max(middle - array[j - 1], middle - array[j + 1]) <= best) continue;
    }
    const std::size_t before = count;
    const Peak peak = interpolate(array[j - 1], array[j], array[j + 1], j, scale);
    if (j == size - 2) {
      add(peak);
    } else if (peak.position > settings_.max_position) {
      stopped = true;
    } else {
      add(peak);
    }
    if (count > before) best = std::max(best, peaks_[count - 1].value);
  }
  // Past the pass: the next maximum before size - 2 stops the walk; a maximum at size - 2 with
  // none before it is kept. Above a high threshold (the strong spectral peaks) that maximum
  // may be far away or absent: four values at a time are passed over while none of them is a
  // maximum above the threshold or needs the walk (equal neighbours, non-finite), and the value
  // by value scan below settles the four that hold one.
  j = end + 1;
  if (!stopped) {
    for (; j + 3 <= size - 2; j += 4) {
      const Lane4 left = load4(array + j - 1), middle = load4(array + j), right = load4(array + j + 1);
      const Mask4 settle = ((left < middle) & (middle > right) & (middle > threshold4)) | (left == middle) |
                           (middle == right) | ((right - right) != zero4);
      if (settle[0] | settle[1] | settle[2] | settle[3]) break;
    }
  }
  for (; j <= size - 2 && !stopped; ++j) {
    const float left = array[j - 1], middle = array[j], right = array[j + 1];
    if (left == middle || middle == right || !finite(right)) return false;  // the walk decides
    if (left < middle && middle > right && middle > threshold) {
      if (j == size - 2) add(interpolate(left, middle, right, j, scale));
      stopped = true;
    }
  }
  const double last = settings_.max_position / scale;
  if (size - 2 < last && last <= size - 1 && array[size - 1] > array[size - 2] && array[size - 1] > threshold) {
    add(Peak{float((size - 1) * scale), array[size - 1]});
  }
  return true;
}

std::size_t PeakDetection::order_and_keep(std::size_t count) {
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
