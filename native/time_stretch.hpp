#pragma once
// Tempo change with the pitch kept (Rubber Band, offline mode), for the evaluation's question:
// does the dance's period follow when the same song is played 10% faster or slower? And a
// plain speed change for augmentation.
#include <string>
#include <vector>

namespace groovenet::cli {

// Which of Rubber Band's engines stretches. `faster` (R2, the phase vocoder, short window) was
// the only one until the descriptors of the songs it stretched were compared with the same
// songs' descriptors read at the changed times (`descriptor-stability --stretch-engine`): the
// `finer` engine (R3) moves them less, so a song it plays faster is nearer the same song.
enum class StretchEngine { finer, faster };
// "finer" or "faster"; throws groovenet::Error naming `what` for anything else.
StretchEngine stretch_engine_named(const std::string& name, const std::string& what);
const char* stretch_engine_name(StretchEngine engine);
// Every engine's name, in the enum's order: what the commands' --stretch-engine options accept.
std::vector<std::string> stretch_engine_names();

// tempo_factor 1.1 plays the song 10% faster (the output is 1/1.1 as long), at the input's RMS.
std::vector<float> change_tempo(const std::vector<float>& mono, double sample_rate, double tempo_factor,
                                StretchEngine engine = StretchEngine::finer);

// The song played faster like a record: tempo and pitch change together (libsamplerate's
// resampling). About a hundred times cheaper than change_tempo, which runs at 4-7x real time
// on this machine: the training augmentation uses this one.
std::vector<float> change_speed(const std::vector<float>& mono, double speed_factor);

}  // namespace groovenet::cli
