#include "dance/pattern_clock.hpp"

#include "util/error.hpp"

#include <cmath>
#include <string>

namespace groovenet::dance {
int phase_bin(double phase, int bins) {
  const double wrapped = phase - std::floor(phase);
  const int bin = int(std::floor(wrapped * bins));
  return bin < 0 ? 0 : bin >= bins ? bins - 1 : bin;  // a wrapped phase just under 1 can round to bins
}

PatternPhase::PatternPhase(const PatternClock& clock, double fps) : bins_(clock.bins), step_(1.0 / (clock.period_s * fps)) {
  if (!(fps > 0)) throw Error("pattern clock: fps must be positive");
}

int PatternPhase::step(int pattern) {
  const int label = pattern * bins_ + phase_bin(phase_, bins_);
  phase_ += step_;
  phase_ -= std::floor(phase_);
  return label;
}

}  // namespace groovenet::dance
