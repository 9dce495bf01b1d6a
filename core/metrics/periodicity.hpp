#pragma once
// Periodicity of a signal by autocorrelation, used for tempo following: the dominant period of
// the motion's kinematic envelope against that of the music's onset envelope. Beat trackers on
// ballroom music often lock to half or double tempo, and waltz motion repeats once per bar, so
// periods are compared up to a factor of 2 either way.
#include <cstddef>
#include <vector>

namespace groovenet::metrics {

// Autocorrelation of the mean-removed signal at lags 0..max_lag, normalised so that r(0) = 1
// (all zeros for a constant signal); the biased estimate, every lag divided by n.
std::vector<double> autocorrelation(const std::vector<double>& signal, std::size_t max_lag);
// The same into r[0..max_lag], allocating nothing (the beat clock runs it every frame).
void autocorrelation(const double* signal, std::size_t n, std::size_t max_lag, double* r);

struct Periodicity {
  double period_s = 0;   // 0 when no peak lies in the range
  double strength = 0;   // autocorrelation at the peak, in [-1, 1]
  // The highest of the other peaks in the range (0 and 0 when there is none): where its height is
  // near the chosen one's, a small change of the signal can hand it the choice.
  double runner_up_period_s = 0;
  double runner_up_strength = 0;
};

// The dominant local maximum of the autocorrelation at lags in [min_period_s, max_period_s],
// each refined by parabolic interpolation between neighbouring lags: the shortest-period peak
// within 5% of the highest (multiples of a period are otherwise near ties), with the runner-up.
Periodicity dominant_period(const std::vector<double>& signal, double fps, double min_period_s, double max_period_s);
// The same choice made on an autocorrelation r[0..max_lag + 1] that the caller computed, with
// lags in frames; allocates nothing. Without the runner-up: the beat clock calls it every frame
// and needs only the choice.
Periodicity dominant_peak(const double* r, std::size_t min_lag, std::size_t max_lag, double fps);

// A tempo prior instead of the near-tie rule: the local maximum whose height times
// exp(-0.5 * (log2(period / prior_period_s) / prior_octaves)^2) is highest (Ellis's weighting of
// the tempo autocorrelation). The beat clock uses it to hold one metrical level: the near-tie
// rule flips between a beat and a bar when two peaks trade places by a few percent, which a
// song played 10% faster or slower easily does; with the prior, a peak an octave from the
// preferred period needs over e^2 (prior_octaves 0.5) times the height to win. Allocates nothing.
Periodicity preferred_peak(const double* r, std::size_t min_lag, std::size_t max_lag, double fps, double prior_period_s,
                           double prior_octaves);

// How much faster `changed` moves than `reference` (both sampled at fps): the factor s in
// [min_ratio, max_ratio] for which the changed signal's autocorrelation best matches the
// reference's read at s times the lag, r_changed(tau) ~ r_reference(s * tau), over lags in
// [min_period_s, max_period_s] (Pearson correlation across the lags; a grid of 0.1% steps).
// It weighs every periodicity and every time scale of the signal at once, so for weakly
// periodic motion, whose dominant peak can jump to another multiple of the beat, it still
// measures how the whole motion's timing changed. ratio is 0 when a signal is too short.
struct TempoRatio {
  double ratio = 0;
  double correlation = 0;  // of the best match
};
TempoRatio tempo_ratio(const std::vector<double>& reference, const std::vector<double>& changed, double fps, double min_period_s,
                       double max_period_s, double min_ratio = 0.8, double max_ratio = 1.25);

// True when period is within relative tolerance of one half, one or two times reference.
bool period_matches(double period, double reference, double tolerance = 0.05);

}  // namespace groovenet::metrics
