#pragma once
// The median of a list of values: the middle one, or the mean of the two middle ones; NaN for an
// empty list. eval-patterns reports the pattern model's speeds with it and fit-motion-gain fits
// them with it, so that a fitted speed is the speed that is reported.
#include <algorithm>
#include <cmath>
#include <vector>

namespace groovenet {

inline double median(std::vector<double> values) {
  if (values.empty()) return std::nan("");
  std::sort(values.begin(), values.end());
  const std::size_t mid = values.size() / 2;
  return values.size() % 2 ? values[mid] : 0.5 * (values[mid - 1] + values[mid]);
}

}  // namespace groovenet
