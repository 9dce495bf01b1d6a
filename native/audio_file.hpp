#pragma once
// Reads an audio file with libsndfile (wav, flac, ogg, opus, mp3, aiff...) into mono float PCM.
#include <string>
#include <vector>

namespace groovenet::cli {

struct MonoAudio {
  std::vector<float> samples;
  double sample_rate = 0;
  int source_channels = 0;
};

// Multi-channel audio is mixed to mono by averaging the channels. Reads until end of file (for
// some MP3s the header's frame count is only an estimate). Throws groovenet::Error naming the
// file for anything unreadable, empty, or holding non-finite samples.
MonoAudio read_mono_audio(const std::string& path);

}  // namespace groovenet::cli
