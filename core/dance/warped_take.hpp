#pragma once
// A training take in model time (tempo_warp.hpp): its motion resampled where the Performer's
// stepping loop would make each model frame, and each model frame given the context of the
// output frame that made it, with the clock's period in model time (tempo_warp.hpp). Training a tempo-warped model on these takes makes it see time
// exactly as it will while it dances.
#include "dance/tempo_warp.hpp"
#include "dance/training_set.hpp"

namespace groovenet::dance {

// `period_column` is the beat clock's period in the take's descriptor rows.
DanceTake warped_take(const DanceTake& take, std::size_t period_column, double fps, const TempoWarpSettings& settings);

}  // namespace groovenet::dance
