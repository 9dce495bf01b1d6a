#pragma once
// Beat Align Score, FACT/AIST++ version (references.md): motion beats are the local minima of the
// kinematic envelope e_t = sum_j |x_{t+1} - x_t|; BAS is the mean over motion beats m of
// exp(-min_b (m - b)^2 / (2 sigma^2)). The paper's settings are in frames at 60 fps (minima of
// order 10, sigma 3 frames); here they are held in seconds (1/6 s and 50 ms) so that any frame
// rate gets the same metric.
#include "metrics/joint_positions.hpp"

#include <vector>

namespace groovenet::metrics {

struct BeatAlignSettings {
  double minimum_half_width_s = 10.0 / 60.0;  // argrelextrema order 10 at 60 fps
  double sigma_s = 3.0 / 60.0;                // 3 frames at 60 fps
};

// e_t for t in [0, frames - 1): summed joint displacement from frame t to t + 1 (metres/frame).
std::vector<double> kinematic_envelope(const JointPositions& positions);

// Indices i that are strict minima of values over [i - order, i + order], comparing with the
// nearest valid index near the ends (scipy.signal.argrelextrema(np.less, order, mode='clip')).
std::vector<std::size_t> local_minima(const std::vector<double>& values, std::size_t order);

// Motion beat times in seconds.
std::vector<double> motion_beats(const JointPositions& positions, const BeatAlignSettings& settings = {});

// BAS from motion beats and music beats (seconds). 0 when either list is empty.
double beat_align_score(const std::vector<double>& motion_beats_s, const std::vector<double>& music_beats_s,
                        const BeatAlignSettings& settings = {});

}  // namespace groovenet::metrics
