#pragma once
// A synthetic conditional dynamical system for the FCRBM tests: a 2-D oscillator (sin, cos of a
// phase) whose angular speed is set by the context. Context (c, 1) with c in {-1, +1} (or label
// 0/1) selects the period, so a model that learned the system must follow the context. The
// constant second component matters: every gate is linear in y, so with y = c alone the two
// contexts could only give gates of opposite sign.
#include "model/fcrbm.hpp"
#include "model/training_data.hpp"

#include <cmath>
#include <vector>

namespace groovenet::testing {

inline double oscillator_speed(int which) { return which == 0 ? 2 * M_PI / 10.0 : 2 * M_PI / 20.0; }

// Alternating segments of each speed; phase is continuous across segments.
inline std::vector<TrainingSequence> oscillator_sequences(bool labels, int sequences, int segments, int segment_frames) {
  std::vector<TrainingSequence> out;
  for (int s = 0; s < sequences; ++s) {
    TrainingSequence seq;
    const int frames = segments * segment_frames;
    seq.motion.resize(2, frames);
    if (!labels) seq.context.resize(2, frames);
    double phase = 0.7 * s;
    for (int t = 0; t < frames; ++t) {
      const int which = (t / segment_frames + s) % 2;
      phase += oscillator_speed(which);
      seq.motion(0, t) = float(std::sin(phase) * 1.4);
      seq.motion(1, t) = float(std::cos(phase) * 1.4);
      if (labels) seq.labels.push_back(which); else seq.context.col(t) << (which == 0 ? -1.0f : 1.0f), 1.0f;
    }
    out.push_back(std::move(seq));
  }
  return out;
}

// Mean phase advance per frame of generated 2-D frames (columns).
inline double mean_phase_step(const Eigen::MatrixXf& frames) {
  double sum = 0;
  for (Eigen::Index t = 1; t < frames.cols(); ++t) {
    double d = std::atan2(frames(0, t), frames(1, t)) - std::atan2(frames(0, t - 1), frames(1, t - 1));
    while (d > M_PI) d -= 2 * M_PI;
    while (d < -M_PI) d += 2 * M_PI;
    sum += d;
  }
  return sum / double(frames.cols() - 1);
}

}  // namespace groovenet::testing
