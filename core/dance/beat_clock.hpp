#pragma once
// A causal beat clock computed from the descriptor frames, for a model to dance in time with
// music it has never heard. The paper's descriptors describe the sound of a frame; none says
// where the frame falls in the beat, and an FCRBM driven by them alone does not keep the
// music's tempo. The clock adds four context values per frame:
//   onset_strength   half-wave rectified rise of the log-compressed energy, summed over the
//                    27 Bark bands (the clock measures it less its mean over the last second)
//   beat_period      the dominant period of the onset strength over the last few seconds, in
//                    seconds: the same choice as the evaluation's (metrics/periodicity.hpp, the
//                    shortest period among near-ties in [kMinPeriodS, kMaxPeriodS])
//   beat_phase.sin   sin and cos of the phase within that period, 0 on a beat: a phase-locked
//   beat_phase.cos   loop that advances one period per period and is pulled towards the
//                    phase that best lines a comb of beats up with the recent onsets
// It reads only frames already heard, so training (over each take, frame by frame) and the
// Performer (the page, live) compute the same values. Everything is allocated in the
// constructor; step() allocates nothing.
#include <cstddef>
#include <string>
#include <vector>

namespace groovenet::dance {

struct BeatClockSettings {
  double window_seconds = 12.0;  // onset history the period and phase are measured over
  double detrend_seconds = 1.0;  // the onset strength's moving mean over this is subtracted
  double phase_gain = 0.2;      // how far each frame's measured phase pulls the loop, in [0, 1]
  double default_period_seconds = 0.5;  // until the window holds enough to measure (120 BPM)
};

class BeatClock {
 public:
  static constexpr std::size_t kOutputs = 4;
  static constexpr std::size_t kPeriodOutput = 1;  // where beat_period is among the outputs
  static std::vector<std::string> names();  // onset_strength, beat_period, beat_phase.sin, beat_phase.cos

  // fps: descriptor frames per second. descriptor_dimension: values per extractor frame (the
  // Bark bands are read at their place in DescriptorConfig::names()).
  BeatClock(double fps, std::size_t descriptor_dimension, BeatClockSettings settings = {});

  // Back to silence (a new song).
  void reset();
  // One extractor frame in, kOutputs values out.
  void step(const float* descriptors, float* out);

  double period_seconds() const { return period_frames_ / fps_; }
  double phase() const { return phase_; }  // in [0, 1)

 private:
  double onset_strength(const float* descriptors);
  double measured_phase() const;  // of the comb that best fits the window, in [0, 1)
  double history(double frames_ago) const;  // onset strength, linearly interpolated

  double fps_;
  BeatClockSettings settings_;
  std::size_t min_lag_, max_lag_;
  std::vector<double> previous_log_bark_, ring_, detrend_, window_, correlation_;
  std::size_t head_ = 0, filled_ = 0, detrend_head_ = 0, detrend_filled_ = 0;
  double detrend_sum_ = 0;
  bool has_previous_ = false;
  double period_frames_ = 0, phase_ = 0;
};

// The clock run over a whole take's descriptors (row-major frames x dimension), frame by frame
// as the Performer would: the same rows with kOutputs values appended.
std::vector<float> with_beat_clock(const std::vector<float>& descriptors, std::size_t dimension, double fps,
                                   const BeatClockSettings& settings = {});

}  // namespace groovenet::dance
