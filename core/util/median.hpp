#pragma once
// Medians of a list of values.
// - median: the middle one, or the mean of the two middle ones; NaN for an empty list.
//   eval-patterns reports the pattern model's speeds with it and fit-motion-gain fits them with
//   it, so that a fitted speed is the speed that is reported.
// - upper_median: the value at index size / 2 in sorted order, the upper of the two middle ones
//   for an even count; `if_empty` for an empty list. The skeleton's bone lengths, the stability
//   reference, the evaluation's clock periods and energies, the pattern clock and the bench have
//   always been reported with it, and their figures stay as they were.
#include <algorithm>
#include <cmath>
#include <cstddef>
#include <vector>

namespace groovenet {

inline double median(std::vector<double> values) {
  if (values.empty()) return std::nan("");
  std::sort(values.begin(), values.end());
  const std::size_t mid = values.size() / 2;
  return values.size() % 2 ? values[mid] : 0.5 * (values[mid - 1] + values[mid]);
}

inline double upper_median(std::vector<double> values, double if_empty = std::nan("")) {
  if (values.empty()) return if_empty;
  const auto mid = values.begin() + std::ptrdiff_t(values.size() / 2);
  std::nth_element(values.begin(), mid, values.end());
  return *mid;
}

}  // namespace groovenet
