#pragma once
// Tempo change with the pitch kept (Rubber Band, offline mode), for the evaluation's question:
// does the dance's period follow when the same song is played 10% faster or slower? And a
// plain speed change for augmentation.
#include <vector>

namespace groovenet::cli {

// tempo_factor 1.1 plays the song 10% faster (the output is 1/1.1 as long), at the input's RMS.
std::vector<float> change_tempo(const std::vector<float>& mono, double sample_rate, double tempo_factor);

// The song played faster like a record: tempo and pitch change together (libsamplerate's
// resampling). About a hundred times cheaper than change_tempo, which runs at 4-7x real time
// on this machine: the training augmentation uses this one.
std::vector<float> change_speed(const std::vector<float>& mono, double speed_factor);

}  // namespace groovenet::cli
