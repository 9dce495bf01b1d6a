#pragma once
// Tempo change with the pitch kept (Rubber Band, offline mode), for the evaluation's question:
// does the dance's period follow when the same song is played 10% faster or slower?
#include <vector>

namespace groovenet::cli {

// tempo_factor 1.1 plays the song 10% faster (the output is 1/1.1 as long).
std::vector<float> change_tempo(const std::vector<float>& mono, double sample_rate, double tempo_factor);

}  // namespace groovenet::cli
