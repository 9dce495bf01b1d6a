// `groovenet generate <song> -m <model.gnm> -o dance.bvh`: a dance for any song. The song is
// described offline with the model's own descriptor settings, the Performer steps once per
// model frame, and the BVH gets every frame's channels. Optionally writes the audio span the
// dance covers, so the two can be played together.
#include "audio/descriptor_extractor.hpp"
#include "audio_file.hpp"
#include "commands.hpp"
#include "default_model.hpp"
#include "generation_options.hpp"
#include "dance/model_descriptors.hpp"
#include "dance/performer.hpp"
#include "model_io.hpp"
#include "motion/bvh.hpp"
#include "text_files.hpp"
#include "util/error.hpp"

#include <sndfile.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <memory>

namespace groovenet::cli {
namespace {
struct GenerateOptions {
  std::string song;
  std::string model;
  std::string output;
  std::string audio_span;
  double start_seconds = 0;
  double seconds = 0;  // 0: to the end of the song
  GenerationOptions generation;
};

void write_wav_atomically(const std::string& path, const float* samples, std::size_t n, double sample_rate) {
  const std::string temporary = path + ".tmp";
  SF_INFO info{};
  info.samplerate = int(std::lround(sample_rate));
  info.channels = 1;
  info.format = SF_FORMAT_WAV | SF_FORMAT_FLOAT;
  SNDFILE* file = sf_open(temporary.c_str(), SFM_WRITE, &info);
  if (!file) throw Error(path + ": cannot write audio: " + sf_strerror(nullptr));
  const sf_count_t written = sf_writef_float(file, samples, sf_count_t(n));
  sf_close(file);
  if (written != sf_count_t(n)) {
    std::filesystem::remove(temporary);
    throw Error(path + ": short write of the audio span");
  }
  std::filesystem::rename(temporary, path);
}

// What the style classifier heard, so that a user knows which style danced, or why none did.
void report_style_heard(const std::string& song, const dance::StyleClassifier& classifier, const dance::StyleTally& tally, double seconds) {
  if (!tally.heard_music()) {
    std::fprintf(stderr, "generate: %s: no music heard (silence): no style was settled, so every style was danced alike\n", song.c_str());
  } else if (tally.settled_frames() == 0) {
    std::fprintf(stderr, "generate: %s: %.1f s is too short to settle a style (the classifier listens for %.0f s): danced with the styles it had begun to hear\n",
                 song.c_str(), seconds, classifier.model().settle_seconds);
  } else {
    const int best = tally.most_likely();
    std::fprintf(stderr, "generate: %s: heard as %s (mean probability %.2f after settling)\n", song.c_str(),
                 dance::style_names()[std::size_t(best)].c_str(), tally.mean()[std::size_t(best)]);
  }
}

void run_generate(const GenerateOptions& options) {
  const ModelFile file = load_model_file(options.model);
  const std::unique_ptr<dance::Performer> performer_owner = make_performer(file, options.model, options.generation);
  dance::Performer& performer = *performer_owner;

  const MonoAudio audio = read_mono_audio(options.song);
  DescriptorConfig config = dance::descriptor_config_for(file, options.model);
  config.sample_rate = audio.sample_rate;
  const double duration = double(audio.samples.size()) / audio.sample_rate;
  if (options.start_seconds < 0 || options.start_seconds >= duration) {
    throw Error(options.song + ": --start " + std::to_string(options.start_seconds) + " s is outside the song (" + std::to_string(duration) + " s)");
  }
  const std::vector<float> descriptors = extract_descriptors(audio.samples.data(), audio.samples.size(), config);
  const std::size_t dimension = DescriptorConfig::size();
  const std::size_t song_frames = descriptors.size() / dimension;
  const auto first = std::size_t(std::lround(options.start_seconds * config.fps));
  std::size_t frames = song_frames - std::min(first, song_frames);
  if (options.seconds > 0) frames = std::min(frames, std::size_t(std::lround(options.seconds * config.fps)));
  if (frames == 0) throw Error(options.song + ": no descriptor frames in the requested span");

  motion::Motion dance;
  dance.skeleton = performer.skeleton();
  dance.frame_time = 1.0 / performer.fps();
  dance.frames.resize(Eigen::Index(frames), Eigen::Index(performer.skeleton().channel_count()));
  dance::StyleTally heard;
  for (std::size_t t = 0; t < frames; ++t) {
    performer.step(descriptors.data() + (first + t) * dimension);
    if (performer.style_classifier()) heard.add(*performer.style_classifier());
    std::copy_n(performer.channels(), dance.frames.cols(), dance.frames.row(Eigen::Index(t)).data());
    if (t % 500 == 0 || t + 1 == frames) {
      std::fprintf(stderr, "\rgenerate: %zu/%zu frames", t + 1, frames);
      std::fflush(stderr);
    }
  }
  std::fputc('\n', stderr);
  write_file_atomically(options.output, motion::write_bvh(dance));
  if (!options.audio_span.empty()) {
    const auto begin = std::size_t(std::lround(double(first) / config.fps * audio.sample_rate));
    const auto end = std::min(audio.samples.size(), std::size_t(std::lround(double(first + frames) / config.fps * audio.sample_rate)));
    write_wav_atomically(options.audio_span, audio.samples.data() + begin, end - begin, audio.sample_rate);
  }
  std::fprintf(stderr, "generate: %s: %zu frames at %g fps (%.1f s from %.1f s)\n", options.output.c_str(), frames, performer.fps(),
               double(frames) / performer.fps(), double(first) / performer.fps());
  if (performer.style_classifier()) report_style_heard(options.song, *performer.style_classifier(), heard, double(frames) / performer.fps());
}

void register_generate(CLI::App& app) {
  auto options = std::make_shared<GenerateOptions>();
  CLI::App* command = app.add_subcommand("generate", "Generate a dance for a song as BVH");
  command->add_option("song", options->song, "audio file")->required();
  command->add_option("-m,--model", options->model, "model file (.gnm); default: the shipped default model (models/default-model)");
  command->add_option("-o,--output", options->output, "BVH file to write")->required();
  command->add_option("--audio-span", options->audio_span, "also write the audio the dance covers (WAV)");
  command->add_option("--start", options->start_seconds, "start in the song, seconds")->capture_default_str();
  command->add_option("--seconds", options->seconds, "length, seconds (default: to the end)");
  add_generation_options(*command, options->generation);
  command->callback([options] {
    options->model = model_path_or_default(options->model, "generate");
    run_generate(*options);
  });
}
}  // namespace

GROOVENET_COMMAND(register_generate);

}  // namespace groovenet::cli
