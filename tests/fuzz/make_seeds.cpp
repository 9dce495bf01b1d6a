// Writes the seed corpora of the fuzz targets: small synthetic inputs made by the project's own
// code (always), and, when the shared data folder is given and present, small inputs cut from
// real files (a BVH clip cut to a few frames, Tang takes cut to a few frames, short audio
// snippets as raw float32). Nothing it writes is committed: it goes to build/sanitize/corpus.
//   groovenet_fuzz_seeds <corpus-dir> <project-dir> [<shared-data-dir>]
#include "audio_file.hpp"
#include "dance/motion_block.hpp"
#include "model/fcrbm.hpp"
#include "model/model_file.hpp"
#include "model_io.hpp"
#include "motion/bvh.hpp"
#include "text_files.hpp"
#include "util/error.hpp"

#include <nlohmann/json.hpp>

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <limits>
#include <random>
#include <string>
#include <vector>

namespace fs = std::filesystem;
using namespace groovenet;

namespace {
int written = 0;

void put(const fs::path& dir, const std::string& name, const std::string& bytes) {
  fs::create_directories(dir);
  std::ofstream(dir / name, std::ios::binary).write(bytes.data(), std::streamsize(bytes.size()));
  ++written;
}
std::string bytes_of(const std::vector<std::uint8_t>& v) { return std::string(v.begin(), v.end()); }

const char* kSmallBvh = R"(HIERARCHY
ROOT Hips
{
	OFFSET 0 90 0
	CHANNELS 6 Xposition Yposition Zposition Zrotation Xrotation Yrotation
	JOINT Spine
	{
		OFFSET 0 10 0
		CHANNELS 3 Zrotation Xrotation Yrotation
		End Site
		{
			OFFSET 0 20 0
		}
	}
	JOINT Leg
	{
		OFFSET 10 -5 0
		CHANNELS 3 Xrotation Yrotation Zrotation
		End Site
		{
			OFFSET 0 -40 0
		}
	}
}
MOTION
Frames: 2
Frame Time: 0.0333333
0 90 0 0 0 0 0 0 0 10 0 0
1 91 2 5 -5 90 1e-3 2 3 -170 45 0.5
)";

void bvh_seeds(const fs::path& out, const fs::path& shared) {
  put(out, "small.bvh", kSmallBvh);
  put(out, "small-written.bvh", motion::write_bvh(motion::parse_bvh(kSmallBvh, "small.bvh")));
  const fs::path real = shared / "bandai" / "dataset-1_dance-short_normal_001.bvh";
  if (!shared.empty() && fs::exists(real)) {
    motion::Motion clip = motion::parse_bvh(cli::read_text_file(real.string()), real.string());
    for (int frames : {1, 4}) {
      motion::Motion cut = clip;
      cut.frames = clip.frames.topRows(frames);
      put(out, "bandai-" + std::to_string(frames) + ".bvh", motion::write_bvh(cut));
    }
  }
}

std::string tang_config(int start, int end) {
  return nlohmann::json{{"start_position", start}, {"end_position", end}}.dump();
}

void tang_seeds(const fs::path& out, const fs::path& shared) {
  // A standing figure of 23 points (cm, y up) moving a little, 3 frames.
  const double base[23][3] = {{0, 165, 5},  {0, 160, 10}, {0, 96, 0},   {-18, 140, 0}, {-20, 112, 0}, {-22, 88, 0},
                              {-22, 80, 0}, {-9, 92, 0},  {-9, 45, 2},  {-9, 8, 0},   {-9, 2, 8},   {-9, 2, 16},
                              {18, 140, 0}, {20, 112, 0}, {22, 88, 0},  {22, 80, 0},  {9, 92, 0},   {9, 45, 2},
                              {9, 8, 0},    {9, 2, 8},    {9, 2, 16},   {-22, 78, 4}, {22, 78, 4}};
  nlohmann::json skeletons = nlohmann::json::array(), center = nlohmann::json::array();
  for (int f = 0; f < 3; ++f) {
    nlohmann::json frame = nlohmann::json::array();
    for (int k = 0; k < 23; ++k)
      frame.push_back({base[k][0] + f, base[k][1] - (k == 2 ? 0 : 96) + 0.5 * f * (k % 3), base[k][2] - f});
    skeletons.push_back(frame);
    center.push_back({0.1 * f, 96.0, 2.0 * f});
  }
  const nlohmann::json take{{"length", 3}, {"skeletons", skeletons}, {"center", center}};
  put(out, "synthetic-fixed-config.json", take.dump());
  put(out, "synthetic.json", tang_config(10, 13) + std::string(1, '\0') + take.dump());
  if (shared.empty()) return;
  for (const char* name : {"DANCE_C_2", "DANCE_R_2", "DANCE_T_5", "DANCE_W_1"}) {
    const fs::path dir = shared / "tang" / name;
    if (!fs::exists(dir / "skeletons.json")) continue;
    nlohmann::json real = nlohmann::json::parse(cli::read_text_file((dir / "skeletons.json").string()));
    const std::string config = cli::read_text_file((dir / "config.json").string());
    nlohmann::json cut{{"length", 3}, {"skeletons", nlohmann::json::array()}, {"center", nlohmann::json::array()}};
    for (int f = 0; f < 3; ++f) {
      cut["skeletons"].push_back(real["skeletons"][f]);
      cut["center"].push_back(real["center"][f]);
    }
    put(out, std::string(name) + ".json", config + std::string(1, '\0') + cut.dump());
  }
}

void model_seeds(const fs::path& out, const fs::path& project) {
  // A tiny label-mode model with a training state (a checkpoint), and a tiny real-valued one.
  FcrbmDims label{3, 4, 4, 4, 4, 2, 2, 3};
  ModelFile checkpoint{Fcrbm::initialised(label, 1), {}, TrainingState{}};
  checkpoint.training->epochs_done = 2;
  checkpoint.training->increments = FcrbmParams::zeros(label);
  checkpoint.metadata.provenance = {{"made_by", "groovenet_fuzz_seeds"}};
  put(out, "tiny-label-checkpoint.gnm", bytes_of(encode_model_file(checkpoint)));
  FcrbmDims real_valued{2, 3, 3, 3, 3, 2, 2, 0};
  ModelFile plain{Fcrbm::initialised(real_valued, 2), {}, std::nullopt};
  plain.metadata.descriptor_layout = {"a", "b"};
  plain.metadata.audio.mean = {0, 0};
  plain.metadata.audio.std = {1, 1};
  put(out, "tiny-real.gnm", bytes_of(encode_model_file(plain)));
  // The shipped model's header (skeleton, seed history, normalisers, layout) with tiny hidden
  // and factor sizes: the Performer accepts it, and the file stays a few tens of KB.
  for (const auto& entry : fs::directory_iterator(project / "models")) {
    if (entry.path().extension() != ".gnm") continue;
    const ModelFile shipped = cli::load_model_file(entry.path().string());
    FcrbmDims dims = shipped.model.dims;
    dims.hidden = dims.factors = dims.factors_a = dims.factors_b = 2;
    ModelFile small{Fcrbm::initialised(dims, 3), shipped.metadata, std::nullopt};
    put(out, entry.path().stem().string() + "-tiny.gnm", bytes_of(encode_model_file(small)));
  }
}

std::string samples_seed(std::uint8_t rate, std::uint8_t fps, std::uint8_t flags, std::uint8_t block,
                         const std::vector<float>& samples) {
  std::string s{char(rate), char(fps), char(flags), char(block)};
  s.append(reinterpret_cast<const char*>(samples.data()), samples.size() * sizeof(float));
  return s;
}

void descriptor_seeds(const fs::path& out, const fs::path& shared) {
  const float inf = std::numeric_limits<float>::infinity(), nan = std::numeric_limits<float>::quiet_NaN();
  const float denormal = std::numeric_limits<float>::denorm_min(), huge = std::numeric_limits<float>::max();
  std::mt19937 bits(5);
  std::vector<float> tone(4000), noise(4000), silence(4000, 0.0f), specials(4000), tiny(4000), loud(4000);
  for (std::size_t i = 0; i < tone.size(); ++i) {
    tone[i] = float(0.5 * std::sin(2 * M_PI * 440.0 * double(i) / 8000.0));
    noise[i] = float(double(bits()) / 2147483648.0 - 1.0);
    const float cycle[] = {nan, inf, -inf, denormal, -denormal, huge, -huge, 0.0f, 1.0f};
    specials[i] = (i % 50 < 9) ? cycle[i % 50] : tone[i];
    tiny[i] = float(i % 2 ? denormal : -denormal) * float(i % 7);
    loud[i] = tone[i] * 1e30f;
  }
  put(out, "tone-8k.f32", samples_seed(0, 0, 0, 31, tone));
  put(out, "noise-8k-60fps.f32", samples_seed(0, 2, 0, 127, noise));
  put(out, "silence-8k.f32", samples_seed(0, 0, 1, 31, silence));
  put(out, "specials-8k.f32", samples_seed(0, 0, 0, 0, specials));
  put(out, "denormals-8k.f32", samples_seed(0, 1, 0, 200, tiny));
  put(out, "loud-8k.f32", samples_seed(0, 0, 0, 31, loud));
  if (shared.empty()) return;
  for (const char* name : {"DANCE_C_2", "DANCE_W_1"}) {
    const fs::path song = shared / "tang" / name / "audio.mp3";
    if (!fs::exists(song)) continue;
    const cli::MonoAudio audio = cli::read_mono_audio(song.string());
    // 0.2 s from the middle of the song, at its own rate (44.1 kHz is choice 3).
    const std::size_t n = std::size_t(0.2 * audio.sample_rate), mid = audio.samples.size() / 2;
    std::vector<float> snippet(audio.samples.begin() + long(mid), audio.samples.begin() + long(mid + n));
    put(out, std::string(name) + "-0.2s.f32", samples_seed(audio.sample_rate == 48000 ? 4 : 3, 0, 0, 31, snippet));
  }
}
}  // namespace

int main(int argc, char** argv) {
  if (argc < 3) {
    std::fprintf(stderr, "usage: %s <corpus-dir> <project-dir> [<shared-data-dir>]\n", argv[0]);
    return 2;
  }
  const fs::path out = argv[1], project = argv[2];
  fs::path shared = argc > 3 ? fs::path(argv[3]) : fs::path();
  if (!shared.empty() && !fs::exists(shared)) {
    std::fprintf(stderr, "fuzz seeds: no shared data at %s: synthetic seeds only\n", shared.c_str());
    shared.clear();
  }
  try {
    bvh_seeds(out / "bvh", shared);
    tang_seeds(out / "tang", shared);
    model_seeds(out / "model_file", project);
    descriptor_seeds(out / "descriptors", shared);
  } catch (const std::exception& error) {
    std::fprintf(stderr, "fuzz seeds: %s\n", error.what());
    return 1;
  }
  std::printf("fuzz seeds: %d files in %s%s\n", written, out.c_str(), shared.empty() ? " (synthetic only)" : " (synthetic and real)");
  return 0;
}
