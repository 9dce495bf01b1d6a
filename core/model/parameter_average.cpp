#include "model/parameter_average.hpp"

#include <vector>

namespace groovenet {

void ParameterAverage::add(const FcrbmParams& params) {
  if (updates == 0) {
    mean = params;
    updates = 1;
    return;
  }
  ++updates;
  const float weight = 1.0f / float(updates);
  std::vector<const FcrbmParams::Matrix*> current;
  params.for_each([&](const char*, const FcrbmParams::Matrix& m, TensorGroup, bool) { current.push_back(&m); });
  std::size_t i = 0;
  mean.for_each([&](const char*, FcrbmParams::Matrix& m, TensorGroup, bool) {
    m += weight * (*current[i] - m);
    ++i;
  });
}

}  // namespace groovenet
