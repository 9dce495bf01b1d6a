#pragma once
// A read-only view of global joint positions over time, the input of every motion metric:
// frame-major x, y, z per joint, in metres, y up, sampled at fps.
#include "util/error.hpp"

#include <Eigen/Core>

#include <cstddef>
#include <string>

namespace groovenet::metrics {

struct JointPositions {
  const float* xyz = nullptr;
  std::size_t frames = 0;
  std::size_t joints = 0;
  double fps = 0;

  Eigen::Vector3d at(std::size_t frame, std::size_t joint) const {
    const float* p = xyz + 3 * (frame * joints + joint);
    return {p[0], p[1], p[2]};
  }

  // Throws unless the view holds at least min_frames frames at a positive rate.
  void require(std::size_t min_frames, const std::string& metric) const {
    if (xyz == nullptr || joints == 0 || fps <= 0 || frames < min_frames) {
      throw Error(metric + ": needs at least " + std::to_string(min_frames) + " frames of joint positions at a positive frame rate (got " +
                  std::to_string(frames) + " frames, " + std::to_string(joints) + " joints, " + std::to_string(fps) + " fps)");
    }
  }
};

}  // namespace groovenet::metrics
