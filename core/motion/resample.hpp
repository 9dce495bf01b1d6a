#pragma once
// Resampling a clip in time, so a model can run at a frame rate other than its data's (the paper
// used 60 fps, the Tang data is 25 fps). Rotations are slerped per joint, position channels
// interpolated linearly; output frame k is at time k * frame_time, up to the clip's last frame.
#include "motion/skeleton.hpp"

namespace groovenet::motion {

Motion resample(const Motion& motion, double frame_time);

}  // namespace groovenet::motion
