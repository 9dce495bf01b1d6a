#pragma once
// A beat for a pattern model (the paper's pattern experiment, issue 8). A label-mode FCRBM given
// only a constant label has nothing that moves in its context, so it runs down: the models of
// models/tang-patterns-R_4.md dance at 0.08-0.24 m/s while the real parts move at 0.33-0.79,
// and every window then looks like the calmest part. With a pattern clock, each pattern label
// is split into `bins` labels, one per phase bin of the beat: the model's label at a frame is
//   pattern * bins + bin(phase),
// where, in training, the phase is the beat clock's (beat_clock.hpp) over the take's own song,
// and while dancing it runs freely at the take's median beat period (a held pattern has no
// song to follow). The page and `eval-patterns` still choose only the pattern. Stored in the
// model's provenance ("pattern_clock": {"bins", "period_s"}).
#include "model/model_file.hpp"

#include <optional>

namespace groovenet::dance {

struct PatternClock {
  int bins = 0;
  double period_s = 0;
};

// The model's pattern clock, or none. Throws groovenet::Error naming `source` for bad values,
// or for a model whose labels are not its patterns times the bins.
std::optional<PatternClock> pattern_clock_for(const ModelFile& file, const std::string& source);
void store_pattern_clock(const PatternClock& clock, ModelFile& file);

// The bin of a phase in [0, 1) (wrapped first), in [0, bins).
int phase_bin(double phase, int bins);

// A free-running phase at a fixed period: 0 at reset, one period per period_s.
class PatternPhase {
 public:
  PatternPhase() = default;
  PatternPhase(const PatternClock& clock, double fps);
  void reset() { phase_ = 0; }
  // The model label for `pattern` at the current phase; then the phase advances one frame.
  int step(int pattern);
  int bins() const { return bins_; }

 private:
  int bins_ = 1;
  double step_ = 0, phase_ = 0;
};

}  // namespace groovenet::dance
