// `groovenet import-tang <dir> -o <out>`: fits one rotational skeleton to the "Dance with
// Melody" takes (23 joint positions per frame) and writes, per take, a BVH at 25 fps and a JSON
// with the matching audio span and the fitting error. Also writes skeleton.json (the dataset's
// median skeleton, as a model file stores it) and takes.json (every take's JSON in one list).
#include "commands.hpp"
#include "dataset/tang.hpp"
#include "motion/bvh.hpp"
#include "text_files.hpp"
#include "util/error.hpp"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

namespace groovenet::cli {
namespace {
namespace fs = std::filesystem;

struct ImportTangOptions {
  std::string input;
  std::string output;
  int gauss_newton_steps = 3;
  std::vector<std::string> only;
  // Bone lengths per take by default: the data holds three bodies (thighs 44.5, 45 and 54 cm),
  // and one set of lengths leaves the long-legged takes at 2.6-3.6 cm mean error. Topology,
  // channels and rest orientation are shared, and skeleton.json holds the dataset medians.
  std::string proportions = "take";
};

void run_import_tang(const ImportTangOptions& options) {
  const fs::path root(options.input);
  if (!fs::is_directory(root)) throw Error(options.input + ": not a directory");
  std::vector<fs::path> folders;
  for (const auto& entry : fs::directory_iterator(root)) {
    const std::string name = entry.path().filename().string();
    if (!entry.is_directory() || name.rfind("DANCE_", 0) != 0) continue;
    if (!options.only.empty() && std::find(options.only.begin(), options.only.end(), name) == options.only.end()) continue;
    if (!fs::exists(entry.path() / "skeletons.json")) {
      std::fprintf(stderr, "import-tang: %s has no skeletons.json (a song without motion), skipped\n", name.c_str());
      continue;
    }
    folders.push_back(entry.path());
  }
  std::sort(folders.begin(), folders.end());
  if (folders.empty()) throw Error(options.input + ": no DANCE_* folder with skeletons.json");

  std::vector<dataset::TangTake> takes;
  takes.reserve(folders.size());
  for (std::size_t i = 0; i < folders.size(); ++i) {
    const std::string name = folders[i].filename().string();
    std::fprintf(stderr, "\rimport-tang: reading %zu/%zu %-16s", i + 1, folders.size(), name.c_str());
    std::fflush(stderr);
    takes.push_back(dataset::parse_tang_take(read_text_file((folders[i] / "skeletons.json").string()),
                                             read_text_file((folders[i] / "config.json").string()),
                                             (root / name).string()));
    takes.back().name = name;
  }
  std::vector<const dataset::TangTake*> pointers;
  for (const auto& take : takes) pointers.push_back(&take);
  std::fprintf(stderr, "\nimport-tang: building the skeleton from %zu takes\n", takes.size());
  const dataset::TangFitter fitter = dataset::TangFitter::build(pointers);

  const fs::path out(options.output);
  std::error_code error;
  fs::create_directories(out, error);
  if (error) throw Error(options.output + ": cannot create the folder (" + error.message() + ")");
  write_file_atomically((out / "skeleton.json").string(), nlohmann::json(fitter.skeleton()).dump(1) + "\n");

  nlohmann::json summary = nlohmann::json::array();
  double worst_mean = 0, worst_worst = 0;
  for (std::size_t i = 0; i < takes.size(); ++i) {
    const dataset::TangTake& take = takes[i];
    std::fprintf(stderr, "\rimport-tang: fitting %zu/%zu %-16s", i + 1, takes.size(), take.name.c_str());
    std::fflush(stderr);
    const dataset::TangFitter take_fitter =
        options.proportions == "take" ? fitter.with_proportions_of(take) : fitter;
    const motion::Motion motion = take_fitter.fit(take, options.gauss_newton_steps);
    const dataset::FitError e = take_fitter.error(take, motion);
    worst_mean = std::max(worst_mean, e.mean_cm);
    worst_worst = std::max(worst_worst, e.worst_cm);
    write_file_atomically((out / (take.name + ".bvh")).string(), motion::write_bvh(motion));
    nlohmann::json info = {
        {"take", take.name},
        {"bvh", take.name + ".bvh"},
        {"audio", fs::absolute(folders[i] / "audio.mp3").string()},
        {"audio_start_s", take.audio_start_seconds()},
        {"audio_end_s", take.audio_end_seconds()},
        {"frames", take.frame_count()},
        {"fps", dataset::kTangFps},
        {"fit_error_cm",
         {{"mean", e.mean_cm}, {"worst", e.worst_cm}, {"worst_frame", e.worst_frame}, {"worst_point", e.worst_point},
          {"point_mean", e.point_mean_cm}, {"frames_over_8cm", e.frames_over_8cm},
          {"largest_bone_stretch_in_data", e.largest_bone_stretch_cm}}}};
    write_file_atomically((out / (take.name + ".json")).string(), info.dump(1) + "\n");
    summary.push_back(info);
    std::fprintf(stderr,
                 "\n  %s: %lld frames, error mean %.3f cm, worst %.3f cm (frame %lld, point %d), %lld frames over 8 cm, "
                 "data's largest bone stretch %.1f cm\n",
                 take.name.c_str(), static_cast<long long>(take.frame_count()), e.mean_cm, e.worst_cm,
                 static_cast<long long>(e.worst_frame), e.worst_point, static_cast<long long>(e.frames_over_8cm),
                 e.largest_bone_stretch_cm);
  }
  write_file_atomically((out / "takes.json").string(), summary.dump(1) + "\n");
  std::fprintf(stderr, "\nimport-tang: %zu takes written to %s; largest mean error %.3f cm, worst point %.3f cm\n",
               takes.size(), options.output.c_str(), worst_mean, worst_worst);
}

void register_import_tang(CLI::App& app) {
  auto options = std::make_shared<ImportTangOptions>();
  CLI::App* command = app.add_subcommand("import-tang", "Fit a rotational skeleton to the Dance with Melody takes and write BVH files");
  command->add_option("dir", options->input, "the dataset folder (DANCE_* takes)")->required();
  command->add_option("-o,--output", options->output, "output folder")->required();
  command->add_option("--steps", options->gauss_newton_steps, "Gauss-Newton refinement steps per frame (0: direct fit)")
      ->check(CLI::Range(0, 50))->capture_default_str();
  command->add_option("--proportions", options->proportions,
                      "bone lengths: 'dataset' (medians over all takes, one skeleton) or 'take' (each take's own)")
      ->check(CLI::IsMember({"dataset", "take"}))->capture_default_str();
  command->add_option("--take", options->only, "import only these takes (e.g. DANCE_C_2); the skeleton is then built from them alone");
  command->callback([options] { run_import_tang(*options); });
}
}  // namespace

GROOVENET_COMMAND(register_import_tang);

}  // namespace groovenet::cli
