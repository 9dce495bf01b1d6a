#pragma once
// Offline beat tracker by dynamic programming (Ellis, "Beat Tracking by Dynamic Programming",
// J. New Music Research 2007): a global tempo from the onset envelope's autocorrelation weighted
// by a log-Gaussian tempo prior, then the beat sequence that maximises onset strength at the
// beats minus a penalty on inter-beat intervals that stray from that tempo.
#include <vector>

namespace groovenet::metrics {

struct BeatTrackerSettings {
  double prior_bpm = 120;       // centre of the tempo prior
  double prior_octaves = 1.0;   // its width, in octaves (standard deviation of log2 tempo)
  double min_bpm = 50, max_bpm = 220;
  double tightness = 100;       // weight of the interval penalty, (log(interval / period))^2
};

struct BeatTrack {
  double bpm = 0;
  std::vector<double> beats_s;
};

// onset: an onset-strength envelope sampled at fps (for example spectral flux per frame).
BeatTrack track_beats(const std::vector<double>& onset, double fps, const BeatTrackerSettings& settings = {});

}  // namespace groovenet::metrics
