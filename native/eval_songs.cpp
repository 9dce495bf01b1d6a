#include "eval_songs.hpp"

#include "audio/descriptor_extractor.hpp"
#include "metrics/time_scaling.hpp"
#include "util/error.hpp"

#include <algorithm>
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

double bar_line_near(const std::vector<double>& beats_s, int beats_per_bar, double time_s) {
  if (beats_s.empty()) throw Error("bar line: the song has no tracked beats");
  if (beats_per_bar < 1) throw Error("bar line: " + std::to_string(beats_per_bar) + " beats per bar");
  double best = beats_s.front();
  for (std::size_t i = 0; i < beats_s.size(); i += std::size_t(beats_per_bar))
    if (std::abs(beats_s[i] - time_s) < std::abs(best - time_s)) best = beats_s[i];
  return best;
}

Medley join_songs(const Song& first, int first_beats_per_bar, const Song& second, int second_beats_per_bar, double seconds,
                  const DescriptorConfig& model_config) {
  const auto sample = [](const Song& song, double t) {
    return std::min(song.audio.size(), std::size_t(std::max(0.0, std::round(t * song.sample_rate))));
  };
  if (first.sample_rate != second.sample_rate)
    throw Error(first.name + " and " + second.name + ": a medley needs one sample rate, they have " + std::to_string(first.sample_rate) +
                " and " + std::to_string(second.sample_rate) + " Hz");
  const double join = bar_line_near(first.music.beats.beats_s, first_beats_per_bar, seconds);
  const double start = bar_line_near(second.music.beats.beats_s, second_beats_per_bar, 0.0);
  std::vector<float> audio(first.audio.begin(), first.audio.begin() + std::ptrdiff_t(sample(first, join)));
  audio.insert(audio.end(), second.audio.begin() + std::ptrdiff_t(sample(second, start)),
               second.audio.begin() + std::ptrdiff_t(sample(second, start + seconds)));
  Medley medley;
  medley.join_s = double(sample(first, join)) / first.sample_rate;
  medley.song = make_song(first.name + " → " + second.name, std::move(audio), first.sample_rate, model_config);
  return medley;
}

}  // namespace groovenet::cli
