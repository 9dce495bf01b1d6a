#pragma once
// Reads an audio file block by block as mono float PCM (libsndfile), so that hours of audio never
// sit in memory at once. Same mixing and checks as read_mono_audio (audio_file.hpp).
#include <cstddef>
#include <memory>
#include <string>
#include <vector>

namespace groovenet::cli {

class MonoAudioStream {
 public:
  explicit MonoAudioStream(const std::string& path);  // throws groovenet::Error naming the file
  ~MonoAudioStream();
  MonoAudioStream(const MonoAudioStream&) = delete;
  MonoAudioStream& operator=(const MonoAudioStream&) = delete;

  double sample_rate() const { return sample_rate_; }
  int channels() const { return channels_; }
  // Frames announced by the header: an estimate for some MP3s, for progress only.
  long long announced_frames() const { return announced_frames_; }

  // Reads up to `capacity` mono samples into out; returns how many (0 at end of file).
  std::size_t read(float* out, std::size_t capacity);
  std::size_t samples_read() const { return samples_read_; }

 private:
  struct Impl;
  std::string path_;
  std::unique_ptr<Impl> impl_;
  double sample_rate_ = 0;
  int channels_ = 0;
  long long announced_frames_ = 0;
  std::size_t samples_read_ = 0;
  std::vector<float> interleaved_;
};

}  // namespace groovenet::cli
