#pragma once
// How much a change of rendition moves each descriptor. A phase vocoder (Rubber Band, which the
// evaluation's tempo test plays every song through) changes a song's fine spectrum even when it
// barely changes its tempo: a model that leans on the descriptors that change most hears the
// stretched song as another song, and its dance to it is not its own dance played faster. This
// measures, per descriptor, the RMS difference between a song's frames and the changed song's
// frames read at the same musical time, as a share of the descriptor's own standard deviation
// over the song (0: unchanged; about 1.4: as different as two unrelated signals).
#include <cstddef>
#include <vector>

namespace groovenet::metrics {

// `original` and `changed`: frame-major descriptor frames (frames x dimension), both at the same
// frame rate; `changed` is the song played `tempo_factor` times as fast, so original frame t is
// compared with changed time t / tempo_factor (linearly interpolated). Frames whose changed time
// falls outside `changed` are not compared; `skip_edge_frames` at each end are not either (the
// low-pass filter's start and end). A descriptor that does not vary over the song gets 0 when
// it is unchanged too, and infinity when it changes. Throws groovenet::Error for a dimension of
// 0, sizes that are not whole frames, a factor outside [1/16, 16], or fewer than 2 frames compared.
std::vector<double> descriptor_change(const std::vector<float>& original, const std::vector<float>& changed, std::size_t dimension,
                                      double tempo_factor, std::size_t skip_edge_frames = 0);

}  // namespace groovenet::metrics
