#pragma once
// Tempo lock: the dance retimed onto the music's beat while it dances. A model conditioned on a
// beat clock still moves at a tempo of its own on some songs (its dominant period 0.31 s on a
// song whose beat is 0.35 s), so a song played 10% faster leaves that period where it was. The
// lock measures the dance's own period as it is made, in model frames, and plays the model at
//   rate = the dance's period / the beat clock's, folded by powers of two into [1/sqrt 2, sqrt 2)
// model frames per output frame: the dance's period then lands on the beat, or on half or twice
// it, whichever needs the smallest change of speed. It changes the dance's speed, not its moves;
// the model is given the clock's period in model time (period * rate), so the beat it hears has
// the period it dances at. An octave slip of either period does not move the rate (the fold
// takes it out); the log-rate is smoothed so that a change is gradual.
//
// The dance's period is the evaluation's choice (metrics::dominant_peak, periods in
// [kMinPeriodS, kMaxPeriodS]) over the last window_seconds of model time, on the length of each
// model frame's step in the model's z-scored units: a stand-in for the evaluation's joint-speed
// envelope that needs no kinematics per model frame, and one that depends on the model's own time
// only, so a change of rate does not move it. The music's period is the beat clock's. Allocates
// nothing after construction.
#include <cstddef>
#include <string>
#include <vector>

namespace groovenet::dance {

struct TempoLockSettings {
  double window_seconds = 12.0;    // model-time history the dance's period is measured over
  double smoothing_seconds = 2.0;  // time constant of the log-rate's one-pole smoother
};

// What is wrong with the settings, as a sentence after the caller's own name; empty when valid.
std::string tempo_lock_problem(const TempoLockSettings& settings);

class TempoLock {
 public:
  // fps: the model's frame rate; dimension: values per model frame given to observe().
  TempoLock(double fps, std::size_t dimension, TempoLockSettings settings = {});

  void reset();  // a new song: no history, rate 1
  // One model frame, in the model's z-scored units.
  void observe(const float* frame);
  // One output frame: the beat clock's current period in, the model frames it advances out.
  // Rate 1 until the history holds two of the longest periods.
  double advance(double clock_period_s);
  double rate() const;
  // The dance's own period in seconds of model time; 0 until measured.
  double dance_period_seconds() const { return dance_period_s_; }
  // Whether the dance's period has been measured (the rate can differ from 1).
  bool engaged() const { return dance_period_s_ > 0; }
  const TempoLockSettings& settings() const { return settings_; }

 private:
  double fps_;
  TempoLockSettings settings_;
  std::size_t dimension_, min_lag_, max_lag_;
  double alpha_;
  std::vector<float> previous_;
  std::vector<double> ring_, window_, correlation_;
  std::size_t head_ = 0, filled_ = 0;
  bool has_previous_ = false;
  double log_rate_ = 0, dance_period_s_ = 0;
};

// period / reference folded by powers of two into [1/sqrt 2, sqrt 2); 1 when either is not positive.
double folded_ratio(double period, double reference);

}  // namespace groovenet::dance
