#pragma once
// The songs `groovenet eval` dances to, and the changed versions its tempo tests dance to: the
// song without a stretcher played faster (its descriptors read at the changed times), and the
// song heard a few milliseconds later, the same music on another descriptor grid.
#include "audio/descriptor_config.hpp"
#include "dance/training_set.hpp"
#include "metrics/dance_evaluation.hpp"

#include <cstddef>
#include <string>
#include <vector>

namespace groovenet::cli {

struct Song {
  std::string name;
  std::vector<float> descriptors;  // raw, frames x K
  std::size_t frames = 0;
  std::vector<float> audio;        // the span the descriptors cover
  double sample_rate = 0;
  metrics::MusicAnalysis music;
  const dance::DanceTake* take = nullptr;  // real motion, when the song has some
  bool given = false;                      // from `eval --song`, outside the data
};

// Describes the audio with the model's descriptor settings at the audio's sample rate, and
// analyses its music. Throws groovenet::Error naming the song when it is under 2 s of frames.
Song make_song(std::string name, std::vector<float> audio, double sample_rate, const DescriptorConfig& model_config);

// `--stretch-engine exact`: no audio is stretched. The song played `factor` times as fast is its
// own descriptor frames read at the changed times, and its music's period the unchanged one over
// the factor: what a perfect stretcher would give the model. A dance that follows this change
// and not Rubber Band's misses on what the stretcher does to the sound, not on the tempo.
Song exactly_faster(const Song& song, double factor);

// The song with `delay_s` seconds of silence in front, described again (`eval --delay-control`).
// Its music is the same, but every descriptor window falls `delay_s` later on it: half a hop
// later, each window straddles two of the unchanged song's, the furthest a start can move the
// windows. A dance that keeps its period to it keeps it whatever the song's start; one that
// does not is moved by where the frames fall, not by the music. The delay must be in [0, 10] s.
Song heard_later(const Song& song, double delay_s, const DescriptorConfig& model_config);

// The bar line nearest `time_s`: the tracked beat nearest it among every `beats_per_bar`-th from
// the first one. The tracker finds beats, not downbeats, so the bar is counted from the first
// beat. Throws groovenet::Error without beats or with beats_per_bar < 1.
double bar_line_near(const std::vector<double>& beats_s, int beats_per_bar, double time_s);

// Two songs joined at a bar line, each about `seconds` long: `first` from its start to its bar
// line nearest `seconds`, then `second` from its first tracked beat on for `seconds` (the end of
// a song that is shorter). Described again as one song, so its descriptors cross the join as a
// listener's would. The join, in seconds of the medley, is in `join_s`.
struct Medley {
  Song song;
  double join_s = 0;
};
Medley join_songs(const Song& first, int first_beats_per_bar, const Song& second, int second_beats_per_bar, double seconds,
                  const DescriptorConfig& model_config);

}  // namespace groovenet::cli
