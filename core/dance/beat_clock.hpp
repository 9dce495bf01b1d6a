#pragma once
// A causal beat clock computed from the descriptor frames, for a model to dance in time with
// music it has never heard. The paper's descriptors describe the sound of a frame; none says
// where the frame falls in the beat, and an FCRBM driven by them alone does not keep the
// music's tempo. The clock adds four context values per frame:
//   onset_strength   half-wave rectified rise of the log-compressed energy, summed over the
//                    27 Bark bands (the clock measures it less its mean over the last second)
//   beat_period      the dominant period of the onset strength over the last few seconds, in
//                    seconds: the same choice as the evaluation's (metrics/periodicity.hpp, the
//                    shortest period among near-ties in [kMinPeriodS, kMaxPeriodS]), or with
//                    a tempo prior (BeatClockSettings::tempo_prior_seconds)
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
  // 0: the period is the evaluation's choice (the shortest among near-ties). Otherwise the peak
  // preferred by a log-Gaussian tempo prior centred here, tempo_prior_octaves wide
  // (metrics::preferred_peak), which holds the beat level when a song is played faster or
  // slower; a tempo-warped model (tempo_warp.hpp) needs that. Stored in the model.
  double tempo_prior_seconds = 0.0;
  double tempo_prior_octaves = 0.5;
  // 0: off. Otherwise the chosen period is folded by powers of two into one octave,
  // [octave_floor_seconds, 2 * octave_floor_seconds): a clock that picks the beat on one song and
  // half or twice it on the same song played 10% faster then still gives one period, so the model
  // sees the tempo change rather than an octave jump. Must lie in [kMinPeriodS, kMaxPeriodS / 2].
  // Stored in the model.
  double octave_floor_seconds = 0.0;
  // 0: the period is measured over the last window_seconds. Otherwise over everything heard since
  // the song began, each frame weighted by exp(-age / period_memory_seconds). A 12-s window's
  // dominant peak moves between the beat, the bar and periods that are neither as the music
  // changes (R_1: 0.44 to 3.0 s), and a tempo-warped model then dances at a wandering rate that a
  // stretched song does not reproduce. A long memory settles on the song's period, and on a song
  // played f times faster it settles on that period / f at the same point of the music. Stored in
  // the model.
  double period_memory_seconds = 0.0;
};

// A period folded by powers of two into [floor, 2 floor); unchanged when floor is 0.
double fold_into_octave(double period, double floor);
// Whether an octave floor is 0 (off) or in [kMinPeriodS, kMaxPeriodS / 2], so that its octave
// lies within the periods the clock measures.
bool valid_octave_floor(double seconds);
// What is wrong with the tempo prior and the octave floor of `settings`, as a sentence the
// caller puts after its own name ("beat clock: ", "model: provenance.beat_clock: "); empty when
// they are valid. The clock and the model header reader refuse by the same rule and words.
std::string beat_clock_timing_problem(const BeatClockSettings& settings);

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
  void accumulate_lag_products();  // the running sums of a long period memory, one frame on

  double fps_;
  BeatClockSettings settings_;
  std::size_t min_lag_, max_lag_;
  std::vector<double> previous_log_bark_, ring_, detrend_, window_, correlation_;
  // With a period memory: decayed sums of x(t) x(t - lag) for lag 0..max_lag + 1, of x and of the
  // weights, and the per-frame decay.
  std::vector<double> lag_products_;
  double weighted_sum_ = 0, weight_ = 0, decay_ = 1;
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
