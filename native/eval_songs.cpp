#include "eval_songs.hpp"

#include "audio/descriptor_extractor.hpp"
#include "metrics/time_scaling.hpp"
#include "util/error.hpp"

#include <cmath>
#include <cstdio>

namespace groovenet::cli {

Song make_song(std::string name, std::vector<float> audio, double sample_rate, const DescriptorConfig& model_config) {
  Song song;
  song.name = std::move(name);
  DescriptorConfig config = model_config;
  config.sample_rate = sample_rate;
  song.descriptors = extract_descriptors(audio.data(), audio.size(), config);
  song.frames = song.descriptors.size() / DescriptorConfig::size();
  song.music = metrics::analyse_music(audio.data(), audio.size(), sample_rate);
  song.audio = std::move(audio);
  song.sample_rate = sample_rate;
  if (song.frames < 50) throw Error(song.name + ": shorter than 2 seconds; too short to evaluate a dance on");
  return song;
}

Song exactly_faster(const Song& song, double factor) {
  Song changed;
  changed.name = song.name;
  changed.descriptors = metrics::time_scaled_frames(song.descriptors.data(), song.frames, DescriptorConfig::size(), factor,
                                                    (song.name + ": exact tempo change").c_str());
  changed.frames = changed.descriptors.size() / DescriptorConfig::size();
  changed.sample_rate = song.sample_rate;
  changed.music.period = song.music.period;
  changed.music.period.period_s /= factor;
  changed.music.period.runner_up_period_s /= factor;
  return changed;
}

Song heard_later(const Song& song, double delay_s, const DescriptorConfig& model_config) {
  if (!(delay_s >= 0.0 && delay_s <= 10.0)) {
    char message[96];
    std::snprintf(message, sizeof message, ": a delay of %g s; it must be from 0 to 10 s", delay_s);
    throw Error(song.name + message);
  }
  std::vector<float> audio(std::size_t(std::lround(delay_s * song.sample_rate)), 0.0f);
  audio.insert(audio.end(), song.audio.begin(), song.audio.end());
  Song later = make_song(song.name, std::move(audio), song.sample_rate, model_config);
  later.take = song.take;
  return later;
}

}  // namespace groovenet::cli
