#pragma once
// Tempo warping: a model that dances in beats rather than in seconds. An FCRBM trained on takes
// at their own tempi learns motion at whatever speed its dancers moved, and on a song 10%
// faster it dances at the same speed, only in a different mood. A tempo-warped model is
// trained in model time, where every take's beat (the beat clock's period) lasts
// reference_period_s; while it dances, the Performer advances it by
//   rate = reference_period_s / the beat clock's period
// model frames per output frame, so a faster song plays the same dance faster. The rate is
// smoothed in the log domain (an octave slip of the clock does not jerk the dance) and
// clamped, and training (warp_frames) walks each take through exactly the loop the Performer
// runs, so both see the same time. The model is given the clock's period in model time
// (period * rate, the reference once the rate has settled), not in seconds: a song played 10%
// faster then reaches the model as the same context at the same model times, and the model
// cannot tell the two apart. Allocates nothing after construction.
#include <cstddef>
#include <vector>

namespace groovenet::dance {

struct TempoWarpSettings {
  double reference_period_s = 0.55;  // one beat of model time (109 BPM, mid-range for ballroom)
  double min_rate = 0.5, max_rate = 2.0;
  double smoothing_seconds = 1.0;  // time constant of the log-rate's one-pole smoother
  // false: each model frame hears the context of the output frame that made it. Above a rate of
  // 1 two model frames then hear one context every 1 / (rate - 1) frames and the beat clock's
  // phase stands still for a model frame, at a rhythm set by the rate, not by the song. true:
  // each model frame hears the context at its own time, interpolated between the two output
  // frames around it (a warped model's +-10% test: 5 -> 8 of 14, models/tang-beat-clock.md).
  // Models from before the setting read as false.
  bool context_between_frames = false;
  // false: each shown frame is the linear interpolation of the model's last two frames, whose
  // speed has a kink at every model frame. true: the Catmull-Rom cubic (util/catmull_rom.hpp)
  // through the last four, one model frame behind (40 ms at the reference tempo), whose speed is
  // continuous. (Measured: 8 -> 9 of 14.) Models from before the setting read as false.
  bool cubic_display = false;
};

class TempoWarp {
 public:
  TempoWarp(double fps, TempoWarpSettings settings);
  void reset();  // a new song: the next period read is taken as it is
  // One output frame: the beat clock's current period in, the model frames it advances out.
  double advance(double clock_period_s);
  double rate() const;
  const TempoWarpSettings& settings() const { return settings_; }

 private:
  double target(double clock_period_s) const;  // clamped log-rate
  TempoWarpSettings settings_;
  double alpha_;
  double log_rate_ = 0;
  bool started_ = false;
};

// The Performer's stepping loop over a take's frames: the first output frame makes model frame 0;
// after it `phase` gains `rate` each output frame and every time it passes 1 the model makes a
// frame. Model frame 0 is real frame 0; model frame k
// (k >= 1) lies at the fractional real frame where the accumulated rate reached k, and is made
// while real frame made_at[k] plays, whose context it is given.
struct WarpedFrames {
  std::vector<double> positions;     // real frame index of each model frame (fractional)
  std::vector<std::size_t> made_at;  // the real frame whose step made it
  std::vector<double> rates;         // the rate at that frame
  std::vector<double> frame_rates;   // the rate at each real frame
};
// clock_periods[t * stride] is the beat clock's period at real frame t, for t < frames.
WarpedFrames warp_frames(const float* clock_periods, std::size_t stride, std::size_t frames, double fps,
                         const TempoWarpSettings& settings);

}  // namespace groovenet::dance
