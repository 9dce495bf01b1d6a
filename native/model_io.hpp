#pragma once
// Files for the model core: whole-file reads, and atomic writes (a temporary file in the same
// folder, flushed to disk, then renamed over the target), so a model or checkpoint on disk is
// always either the old one or the new one, never half written, even if the process is killed.
#include "model/model_file.hpp"

#include <cstdint>
#include <string>
#include <vector>

namespace groovenet::cli {

std::vector<std::uint8_t> read_file_bytes(const std::string& path);
void write_file_atomically(const std::string& path, const std::vector<std::uint8_t>& bytes);

ModelFile load_model_file(const std::string& path);
void save_model_file(const std::string& path, const ModelFile& file);

}  // namespace groovenet::cli
