#include "metrics/dance_evaluation.hpp"

#include "metrics/beat_alignment.hpp"
#include "metrics/kinetic_features.hpp"
#include "metrics/onset_envelope.hpp"
#include "util/error.hpp"

#include <cmath>

namespace groovenet::metrics {

MusicAnalysis analyse_music(const float* samples, std::size_t count, double sample_rate) {
  MusicAnalysis music;
  const OnsetSettings settings;
  music.onset = onset_envelope(samples, count, sample_rate, settings);
  music.onset_fps = settings.fps;
  music.period = dominant_period(music.onset, music.onset_fps, kMinPeriodS, kMaxPeriodS);
  music.beats = track_beats(music.onset, music.onset_fps);
  return music;
}

Periodicity motion_periodicity(const JointPositions& motion) { return envelope_periodicity(kinematic_envelope(motion), motion.fps); }

Periodicity envelope_periodicity(const std::vector<double>& envelope, double fps) {
  return dominant_period(envelope, fps, kMinPeriodS, kMaxPeriodS);
}

ClipMetrics measure_clip(const JointPositions& motion, const MusicAnalysis& music, const std::vector<std::size_t>& foot_joints,
                         const StabilityReference& reference) {
  motion.require(8, "clip metrics");
  ClipMetrics m;
  m.seconds = double(motion.frames) / motion.fps;
  m.stability = stability(motion, reference);
  if (!m.stability.finite) return m;  // nothing else means anything on NaN poses
  m.beat_align = beat_align_score(motion_beats(motion), music.beats.beats_s);
  m.motion_period = motion_periodicity(motion);
  m.tempo_match = period_matches(m.motion_period.period_s, music.period.period_s);
  m.foot_skating = foot_skating(motion, foot_joints);
  m.jerk = mean_jerk(motion);
  return m;
}

LagCurve autocorrelation_curve(const std::vector<double>& signal, double rate, double lag_scale) {
  if (!(rate > 0) || !(lag_scale > 0)) throw Error("autocorrelation plot: the rate and the lag scale must be positive");
  const std::vector<double> r = autocorrelation(signal, std::size_t(kMaxPeriodS * rate / lag_scale) + 1);
  LagCurve curve;
  for (std::size_t lag = 0; lag < r.size(); ++lag) {
    // From the shortest period the rules read: r(0) = 1 would squash the peaks into the floor.
    if (lag_scale * double(lag) / rate < kMinPeriodS) continue;
    curve.lag_s.push_back(lag_scale * double(lag) / rate);
    curve.r.push_back(r[lag]);
  }
  return curve;
}

Eigen::MatrixXd windowed_kinetic_features(const JointPositions& motion, double window_s) {
  const auto window = std::size_t(std::lround(window_s * motion.fps));
  std::vector<Eigen::VectorXd> rows;
  for (std::size_t first = 0; window >= 8 && first + window / 2 <= motion.frames; first += window) {
    const std::size_t frames = std::min(window, motion.frames - first);
    if (frames < window / 2 || frames < 8) break;
    const JointPositions part{motion.xyz + 3 * first * motion.joints, frames, motion.joints, motion.fps};
    rows.push_back(kinetic_features(part));
  }
  Eigen::MatrixXd out(Eigen::Index(rows.size()), rows.empty() ? 0 : rows.front().size());
  for (std::size_t i = 0; i < rows.size(); ++i) out.row(Eigen::Index(i)) = rows[i].transpose();
  return out;
}

}  // namespace groovenet::metrics
