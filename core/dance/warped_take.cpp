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
  // Real frame t's context as the Performer hears it: the clock's period in model time.
  auto heard = [&](std::size_t t, std::size_t i) {
    const double value = double(take.descriptors[t * width + i]);
    return i == period_column ? value * warped.frame_rates[t] : value;
  };
  out.descriptors.resize(warped.made_at.size() * width);
  for (std::size_t k = 0; k < warped.made_at.size(); ++k) {
    float* row = out.descriptors.data() + k * width;
    const std::size_t t = warped.made_at[k];
    // How far before frame t this model frame lies, in [0, 1): the Performer's interpolation weight.
    const double back = settings.context_between_frames && t > 0 ? std::clamp(double(t) - warped.positions[k], 0.0, 1.0) : 0.0;
    for (std::size_t i = 0; i < width; ++i)
      row[i] = float(back > 0 ? (1 - back) * heard(t, i) + back * heard(t - 1, i) : heard(t, i));
  }
  return out;
}

}  // namespace groovenet::dance
