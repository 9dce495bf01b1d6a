#include "dance/warped_take.hpp"

#include "motion/resample.hpp"
#include "util/error.hpp"

#include <algorithm>

namespace groovenet::dance {

DanceTake warped_take(const DanceTake& take, std::size_t period_column, double fps, const TempoWarpSettings& settings) {
  const std::size_t width = take.descriptor_dimension;
  if (period_column >= width) throw Error("tempo warp: take " + take.name + " has no beat clock period column");
  const auto frames = std::size_t(take.motion.frames.rows());
  if (take.descriptors.size() < frames * width)
    throw Error("tempo warp: take " + take.name + " has fewer descriptor rows than motion frames");
  const WarpedFrames warped = warp_frames(take.descriptors.data() + period_column, width, frames, fps, settings);
  DanceTake out;
  out.name = take.name;
  out.descriptor_dimension = width;
  out.song_offset_frames = take.song_offset_frames;
  // Frame times stay the model's own: velocities come out per second of model time.
  out.motion = motion::resample_at(take.motion, warped.positions, take.motion.frame_time);
  out.descriptors.resize(warped.made_at.size() * width);
  for (std::size_t k = 0; k < warped.made_at.size(); ++k) {
    float* row = out.descriptors.data() + k * width;
    std::copy_n(take.descriptors.data() + warped.made_at[k] * width, width, row);
    row[period_column] = float(double(row[period_column]) * warped.rates[k]);  // the period in model time
  }
  return out;
}

}  // namespace groovenet::dance
