// `groovenet bvh info <file>`: what a BVH file holds (joints, channels, frames, frame rate, size
// of the figure). `groovenet bvh convert <in> -o <out>`: rewrites a BVH in the standard layout,
// optionally resampled to another frame rate (slerp) and/or through the paper's motion
// representation and back (a check of the representation on any file).
#include "commands.hpp"
#include "motion/bvh.hpp"
#include "motion/kinematics.hpp"
#include "motion/representation.hpp"
#include "motion/resample.hpp"
#include "text_files.hpp"
#include "util/error.hpp"

#include <nlohmann/json.hpp>

#include <cstdio>
#include <memory>
#include <string>

namespace groovenet::cli {
namespace {
struct BvhInfoOptions {
  std::string input;
  bool json = false;
};

struct BvhConvertOptions {
  std::string input;
  std::string output;
  double fps = 0;  // 0: keep the file's frame rate
  bool through_representation = false;
};

void run_bvh_info(const BvhInfoOptions& options) {
  const motion::Motion m = motion::parse_bvh(read_text_file(options.input), options.input);
  const motion::Skeleton& s = m.skeleton;
  std::size_t end_sites = 0;
  for (const motion::Joint& j : s.joints()) end_sites += j.end_site ? 1 : 0;
  // Extent of the figure over the clip, and its height range, from forward kinematics.
  const Eigen::MatrixXd positions = motion::joint_positions(m);
  Eigen::Vector3d lo = Eigen::Vector3d::Constant(INFINITY), hi = Eigen::Vector3d::Constant(-INFINITY);
  for (Eigen::Index f = 0; f < positions.cols(); ++f) {
    for (std::size_t j = 0; j < s.joint_count(); ++j) {
      const Eigen::Vector3d p = positions.col(f).segment<3>(Eigen::Index(3 * j));
      lo = lo.cwiseMin(p);
      hi = hi.cwiseMax(p);
    }
  }
  if (options.json) {
    nlohmann::json info = {{"file", options.input},
                           {"joints", s.joint_count() - end_sites},
                           {"end_sites", end_sites},
                           {"channels", s.channel_count()},
                           {"frames", m.frames.rows()},
                           {"frame_time", m.frame_time},
                           {"fps", 1.0 / m.frame_time},
                           {"duration_s", double(m.frames.rows()) * m.frame_time},
                           {"extent_min", {lo.x(), lo.y(), lo.z()}},
                           {"extent_max", {hi.x(), hi.y(), hi.z()}},
                           {"skeleton", s}};
    std::printf("%s\n", info.dump(1).c_str());
    return;
  }
  std::printf("%s\n", options.input.c_str());
  std::printf("  joints %zu (+%zu end sites), channels %zu\n", s.joint_count() - end_sites, end_sites, s.channel_count());
  std::printf("  frames %lld, frame time %.7g s (%.4g fps), duration %.3f s\n", static_cast<long long>(m.frames.rows()),
              m.frame_time, 1.0 / m.frame_time, double(m.frames.rows()) * m.frame_time);
  std::printf("  extent x %.2f..%.2f  y %.2f..%.2f  z %.2f..%.2f\n", lo.x(), hi.x(), lo.y(), hi.y(), lo.z(), hi.z());
  for (std::size_t j = 0; j < s.joint_count(); ++j) {
    const motion::Joint& joint = s.joint(j);
    std::string channels;
    for (motion::Channel c : joint.channels) channels += std::string(" ") + motion::channel_name(c);
    std::printf("  %3zu %-24s parent %3d offset (%.4g, %.4g, %.4g)%s\n", j, joint.name.c_str(), joint.parent,
                joint.offset.x(), joint.offset.y(), joint.offset.z(), joint.end_site ? "  end site" : channels.c_str());
  }
}

void run_bvh_convert(const BvhConvertOptions& options) {
  motion::Motion m = motion::parse_bvh(read_text_file(options.input), options.input);
  if (options.fps > 0) m = motion::resample(m, 1.0 / options.fps);
  if (options.through_representation) {
    const motion::MotionRepresentation r = motion::MotionRepresentation::fit(m.skeleton, {&m});
    const motion::Motion back = r.decode(r.encode(m), m.frame_time);
    const double error = (motion::joint_positions(back) - motion::joint_positions(m)).cwiseAbs().maxCoeff();
    std::fprintf(stderr, "bvh convert: representation of %zu dimensions (of %zu), worst joint-position error %.3g\n",
                 r.dimension(), r.full_dimension(), error);
    m = back;
  }
  write_file_atomically(options.output, motion::write_bvh(m));
  std::fprintf(stderr, "bvh convert: wrote %s (%lld frames at %.4g fps)\n", options.output.c_str(),
               static_cast<long long>(m.frames.rows()), 1.0 / m.frame_time);
}

void register_bvh(CLI::App& app) {
  CLI::App* bvh = app.add_subcommand("bvh", "Inspect and convert BVH motion files");
  bvh->require_subcommand(1);

  auto info = std::make_shared<BvhInfoOptions>();
  CLI::App* info_command = bvh->add_subcommand("info", "Joints, channels, frames and extent of a BVH file");
  info_command->add_option("file", info->input, "BVH file")->required();
  info_command->add_flag("--json", info->json, "print JSON (includes the skeleton as the model file stores it)");
  info_command->callback([info] { run_bvh_info(*info); });

  auto convert = std::make_shared<BvhConvertOptions>();
  CLI::App* convert_command = bvh->add_subcommand("convert", "Rewrite a BVH file, optionally resampled");
  convert_command->add_option("input", convert->input, "BVH file to read")->required();
  convert_command->add_option("-o,--output", convert->output, "BVH file to write")->required();
  convert_command->add_option("--fps", convert->fps, "resample to this frame rate (slerp for rotations)")
      ->check(CLI::PositiveNumber);
  convert_command->add_flag("--through-representation", convert->through_representation,
                            "encode to the paper's motion representation and decode back before writing");
  convert_command->callback([convert] { run_bvh_convert(*convert); });
}
}  // namespace

GROOVENET_COMMAND(register_bvh);

}  // namespace groovenet::cli
