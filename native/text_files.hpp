#pragma once
// Whole-file reads and all-or-nothing writes for the CLI: the core parses and produces text,
// these move it to and from disk.
#include <string>

namespace groovenet::cli {

// Throws groovenet::Error naming the path when the file cannot be read.
std::string read_text_file(const std::string& path);

// Writes to a temporary file next to `path`, then renames it over `path`: a failed or
// interrupted write never leaves a half-written file behind.
void write_file_atomically(const std::string& path, const std::string& content);

}  // namespace groovenet::cli
