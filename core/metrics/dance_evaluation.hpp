#pragma once
// The figures of one dance clip set against one piece of music (`groovenet eval`'s): Beat
// Align Score against the music's tracked beats, the motion's dominant period against the
// music's, foot skating, jerk, stability and the kinetic features for FID_k / Div_k. The
// evaluation command runs this on real motion, on generated motion and on the baselines alike,
// so that every row of its table is measured the same way.
#include "metrics/beat_tracker.hpp"
#include "metrics/joint_positions.hpp"
#include "metrics/motion_quality.hpp"
#include "metrics/periodicity.hpp"

#include <Eigen/Core>

#include <cstddef>
#include <vector>

namespace groovenet::metrics {

// Periods are searched between these bounds, for music and motion alike: from a fast beat
// (240 BPM) to a slow bar. Waltz motion repeats once per bar, just over 2 s on these songs, so
// an upper bound of 2 s would find no period in most waltz takes; with 3 s, real motion matches
// its own song about half the time and another take's song about a quarter (eval's calibration).
constexpr double kMinPeriodS = 0.25;
constexpr double kMaxPeriodS = 3.0;

// The motion's dominant period: of its kinematic envelope, between the bounds above.
Periodicity motion_periodicity(const JointPositions& motion);
// The same from a kinematic envelope already computed (frames at fps).
Periodicity envelope_periodicity(const std::vector<double>& envelope, double fps);

struct MusicAnalysis {
  std::vector<double> onset;  // onset envelope (onset_envelope.hpp)
  double onset_fps = 0;
  Periodicity period;         // dominant period of the onset envelope
  BeatTrack beats;            // tracked beats
};
MusicAnalysis analyse_music(const float* samples, std::size_t count, double sample_rate);

struct ClipMetrics {
  double seconds = 0;
  double beat_align = 0;        // BAS against the music's tracked beats
  Periodicity motion_period;    // of the kinematic envelope
  bool tempo_match = false;     // motion period within 5% of 1/2, 1 or 2 music periods
  double foot_skating = 0;      // m/s
  double jerk = 0;              // m/s^3
  StabilityReport stability;
};

// The motion starts at music time 0.
ClipMetrics measure_clip(const JointPositions& motion, const MusicAnalysis& music, const std::vector<std::size_t>& foot_joints,
                         const StabilityReference& reference);

// The autocorrelation of `signal` (sampled at `rate` per second) over the lags the periodicity
// rules read, kMinPeriodS to kMaxPeriodS, with the lags in seconds times lag_scale: the dance to a
// song played f times as fast, drawn with lag_scale f, peaks where the unchanged dance does if it
// followed. Throws groovenet::Error unless the rate and the lag scale are positive.
struct LagCurve {
  std::vector<double> lag_s, r;
};
LagCurve autocorrelation_curve(const std::vector<double>& signal, double rate, double lag_scale = 1.0);

// Kinetic features (kinetic_features.hpp) of consecutive windows of window_s seconds, one row
// each; a last partial window shorter than half a window is dropped.
Eigen::MatrixXd windowed_kinetic_features(const JointPositions& motion, double window_s);

}  // namespace groovenet::metrics
