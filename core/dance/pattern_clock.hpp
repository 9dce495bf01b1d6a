#pragma once
// A beat for a pattern model. A label-mode FCRBM given only a constant label has nothing that
// moves in its context, so it runs down and every pattern looks like the calmest one. With a
// pattern clock, each pattern label is split into `bins` labels, one per phase bin of the beat:
// the model's label at a frame is
//   pattern * bins + bin(phase),
// where, in training, the phase is the beat clock's (beat_clock.hpp) over the take's own song,
// and while dancing it runs freely at the take's median beat period (a held pattern has no
// song to follow). The page and `eval-patterns` still choose only the pattern. Stored in the
// model's playback section (playback_config.hpp).

namespace groovenet::dance {

struct PatternClock {
  int bins = 0;
  double period_s = 0;
};

// The bin of a phase in [0, 1) (wrapped first), in [0, bins).
int phase_bin(double phase, int bins);

// A free-running phase at a fixed period: 0 at reset, one period per period_s. The default one
// has a single bin: each pattern is its own label.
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
