#pragma once
// A motion played faster or slower, as a dance that follows a tempo change exactly would be:
// the positive control of the tempo-following test. If the test's period estimate misses on
// such a motion, it cannot tell on that song whether a generated dance followed.
#include "metrics/joint_positions.hpp"

#include <vector>

namespace groovenet::metrics {

// The motion played `factor` times as fast (1.1: 10% faster), at its own frame rate: frame t is
// the motion at time t * factor, interpolated between its two nearest frames by a Catmull-Rom
// cubic (linear interpolation would low-pass the motion, and so lower the short periods of its
// kinematic envelope against the long ones: itself a change of the dominant period); as many
// frames as fall within the motion, frame-major x, y, z per joint. Throws groovenet::Error for a
// factor outside [1/16, 16] or a motion of fewer than 2 frames.
std::vector<float> time_scaled_positions(const JointPositions& motion, double factor);

// The same for any frames: `frames` frames of `values` floats each, frame-major. The
// evaluation reads a song's descriptors this way for a tempo change without a stretcher (what a
// perfect one would give). Throws groovenet::Error as above (`what` names the caller).
std::vector<float> time_scaled_frames(const float* data, std::size_t frames, std::size_t values, double factor,
                                      const char* what = "time scaling");

}  // namespace groovenet::metrics
