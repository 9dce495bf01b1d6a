#pragma once
// The running mean of the parameters over CD's updates (Polyak-Ruppert averaging). CD's last
// iterate carries the noise of its last mini-batches: each seed's run ends at another point of
// the same neighbourhood, and its dance differs from the others' in which of near-equal
// periodicities wins. The mean over the final epochs' updates sits nearer the centre of that
// neighbourhood. Averaging the factors of a three-way model is not averaging its interactions,
// but over epochs whose steps are capped at 1% of each tensor's norm the factors move little,
// and the product of the means stays near the mean of the products.
#include "model/fcrbm.hpp"

namespace groovenet {

struct ParameterAverage {
  FcrbmParams mean;  // empty until the first add
  long updates = 0;

  // mean += (params - mean) / (updates + 1), tensor by tensor, in float: the same operations
  // in the same order after a resume, so a resumed run writes the same bytes.
  void add(const FcrbmParams& params);
  bool empty() const { return updates == 0; }
};

}  // namespace groovenet
