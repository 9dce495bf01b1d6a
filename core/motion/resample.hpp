#pragma once
// Resampling a clip in time, so a model can run at a frame rate other than its data's (the paper
// used 60 fps, the Tang data is 25 fps). Rotations are slerped per joint, position channels
// interpolated linearly; output frame k is at time k * frame_time, up to the clip's last frame.
#include "motion/skeleton.hpp"

#include <vector>

namespace groovenet::motion {

Motion resample(const Motion& motion, double frame_time);

// Frames at arbitrary times: output frame k is the input at fractional frame index
// positions[k] (clamped to the clip), and the output's frame time is `frame_time`. A tempo-warped
// model's training takes are resampled this way (dance/tempo_warp.hpp).
Motion resample_at(const Motion& motion, const std::vector<double>& positions, double frame_time);

}  // namespace groovenet::motion
