#include "file_descriptors.hpp"

#include "audio/descriptor_extractor.hpp"
#include "audio_stream.hpp"
#include "util/error.hpp"

#include <nlohmann/json.hpp>

#include <cstdint>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>

namespace groovenet::cli {
namespace {
constexpr char kMagic[4] = {'G', 'N', 'D', 'F'};
constexpr std::uint32_t kVersion = 1;

void put_u32(std::ostream& out, std::uint32_t v) {
  const unsigned char b[4] = {static_cast<unsigned char>(v), static_cast<unsigned char>(v >> 8),
                              static_cast<unsigned char>(v >> 16), static_cast<unsigned char>(v >> 24)};
  out.write(reinterpret_cast<const char*>(b), 4);
}

std::uint32_t get_u32(const unsigned char* b) {
  return std::uint32_t(b[0]) | std::uint32_t(b[1]) << 8 | std::uint32_t(b[2]) << 16 | std::uint32_t(b[3]) << 24;
}

// Writes through "<path>.tmp" and renames it into place once complete.
template <class Write>
void write_atomically(const std::string& path, Write&& write) {
  const std::string temp = path + ".tmp";
  {
    std::ofstream out(temp, std::ios::binary | std::ios::trunc);
    if (!out) throw Error(path + ": cannot open for writing");
    write(out);
    out.flush();
    if (!out) {
      out.close();
      std::remove(temp.c_str());
      throw Error(path + ": write failed (disk full?)");
    }
  }
  std::error_code error;
  std::filesystem::rename(temp, path, error);
  if (error) {
    std::remove(temp.c_str());
    throw Error(path + ": cannot move the written file into place: " + error.message());
  }
}

nlohmann::json header_of(const DescriptorTable& t) {
  return {{"format", "groovenet-descriptors"},
          {"sample_rate", t.config.sample_rate},
          {"fps", t.config.fps},
          {"window_seconds", t.config.window_seconds},
          {"window_samples", t.config.window_samples()},
          {"hop_samples", t.config.hop_samples()},
          {"lowpass_hz", t.config.lowpass_hz},
          {"delay_frames", t.config.delay_frames()},
          {"frames", t.frame_count()},
          {"dimension", t.dimension()},
          {"names", DescriptorConfig::names()},
          {"source", t.source},
          {"source_samples", t.source_samples},
          {"source_channels", t.source_channels}};
}
}  // namespace

DescriptorTable extract_file_descriptors(const std::string& path, DescriptorConfig config,
                                         const std::function<void(double)>& progress) {
  MonoAudioStream stream(path);
  config.sample_rate = stream.sample_rate();
  try {
    config.validate();
  } catch (const Error& error) {
    throw Error(path + ": " + error.what());
  }
  DescriptorTable table;
  table.config = config;
  table.source = path;
  table.source_channels = stream.channels();

  constexpr std::size_t kBlock = 1 << 15;
  DescriptorExtractor extractor(config, kBlock);
  const double announced = double(stream.announced_frames());
  if (announced > 0 && announced < 1e10) {
    table.frames.reserve(std::size_t(announced / double(config.hop_samples()) + 2) * table.dimension());
  }
  double next_report = 0.1;
  for (;;) {
    const std::size_t got = stream.read(extractor.input(), kBlock);
    if (got == 0) break;
    const std::size_t frames = extractor.push(got);
    table.frames.insert(table.frames.end(), extractor.output(), extractor.output() + frames * table.dimension());
    if (progress && announced > 0 && double(stream.samples_read()) / announced >= next_report) {
      progress(std::min(1.0, double(stream.samples_read()) / announced));
      next_report += 0.1;
    }
  }
  if (stream.samples_read() == 0) throw Error(path + ": the file holds no audio samples");
  table.source_samples = stream.samples_read();
  extractor.finish(table.frames);
  return table;
}

void write_descriptor_csv(const DescriptorTable& table, const std::string& path) {
  write_atomically(path, [&](std::ostream& out) {
    out << "time_s";
    for (const auto& name : DescriptorConfig::names()) out << ',' << name;
    out << '\n';
    char number[32];
    for (std::size_t k = 0; k < table.frame_count(); ++k) {
      std::snprintf(number, sizeof number, "%.6f", double(k) / table.config.fps);
      out << number;
      for (std::size_t d = 0; d < table.dimension(); ++d) {
        std::snprintf(number, sizeof number, ",%.9g", double(table.frames[k * table.dimension() + d]));
        out << number;
      }
      out << '\n';
    }
  });
}

void write_descriptor_f32(const DescriptorTable& table, const std::string& path) {
  const std::string header = header_of(table).dump();
  write_atomically(path, [&](std::ostream& out) {
    out.write(kMagic, 4);
    put_u32(out, kVersion);
    put_u32(out, std::uint32_t(header.size()));
    out.write(header.data(), std::streamsize(header.size()));
    const std::size_t used = 12 + header.size();
    const std::string padding((64 - used % 64) % 64, '\0');
    out.write(padding.data(), std::streamsize(padding.size()));
    std::vector<unsigned char> bytes(table.frames.size() * 4);
    for (std::size_t i = 0; i < table.frames.size(); ++i) {
      std::uint32_t bits;
      std::memcpy(&bits, &table.frames[i], 4);
      for (int b = 0; b < 4; ++b) bytes[i * 4 + std::size_t(b)] = static_cast<unsigned char>(bits >> (8 * b));
    }
    out.write(reinterpret_cast<const char*>(bytes.data()), std::streamsize(bytes.size()));
  });
}

DescriptorTable read_descriptor_f32(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw Error(path + ": cannot open");
  std::vector<unsigned char> bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  if (bytes.size() < 12 || std::memcmp(bytes.data(), kMagic, 4) != 0) throw Error(path + ": not a GNDF descriptor file");
  if (get_u32(bytes.data() + 4) != kVersion) throw Error(path + ": unsupported GNDF version");
  const std::size_t header_size = get_u32(bytes.data() + 8);
  if (12 + header_size > bytes.size()) throw Error(path + ": header runs past the end of the file");
  nlohmann::json header;
  try {
    header = nlohmann::json::parse(bytes.begin() + 12, bytes.begin() + long(12 + header_size));
  } catch (const std::exception& error) {
    throw Error(path + ": header is not valid JSON: " + error.what());
  }
  DescriptorTable t;
  t.config.sample_rate = header.at("sample_rate");
  t.config.fps = header.at("fps");
  t.config.window_seconds = header.at("window_seconds");
  t.config.lowpass_hz = header.at("lowpass_hz");
  t.source = header.value("source", "");
  if (header.at("names").get<std::vector<std::string>>() != DescriptorConfig::names()) {
    throw Error(path + ": descriptor names differ from this build's layout");
  }
  const std::size_t frames = header.at("frames");
  const std::size_t offset = (12 + header_size + 63) / 64 * 64;
  const std::size_t values = frames * t.dimension();
  if (offset + values * 4 != bytes.size()) {
    throw Error(path + ": expected " + std::to_string(values * 4) + " bytes of frames after the header, found " +
                std::to_string(bytes.size() > offset ? bytes.size() - offset : 0));
  }
  t.frames.resize(values);
  for (std::size_t i = 0; i < values; ++i) {
    const std::uint32_t bits = get_u32(bytes.data() + offset + i * 4);
    std::memcpy(&t.frames[i], &bits, 4);
  }
  return t;
}

}  // namespace groovenet::cli
