#pragma once
// The running mean of the parameters over CD's updates (Polyak-Ruppert averaging). CD's last
// iterate carries the noise of its last mini-batches, so runs of one recipe with other seeds end
// at other points, and their dances differ in which of near-equal periodicities wins. The mean
// over the final epochs' updates takes most of that noise out: with it the shipped recipes'
// seeds dance nearly alike (models/tang-beat-timbre.md, "Parameter averaging, measured"). The
// factors are averaged one by one, not their three-way products; with CD's steps capped at 1% of
// each tensor's norm they move little over the epochs averaged.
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
