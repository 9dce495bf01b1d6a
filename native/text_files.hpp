#pragma once
// Whole-file reads and all-or-nothing writes for the CLI: the core parses and produces text,
// these move it to and from disk.
#include <cstddef>
#include <string>

namespace groovenet::cli {

// Throws groovenet::Error naming the path when the file cannot be read.
std::string read_text_file(const std::string& path);

// Writes to a temporary file next to `path`, then renames it over `path`: a failed or
// interrupted write never leaves a half-written file behind.
void write_file_atomically(const std::string& path, const void* data, std::size_t size);
void write_file_atomically(const std::string& path, const std::string& content);

// A process killed inside write_file_atomically leaves its temporary ("<path>.tmp.<pid>") behind;
// the real file is untouched. Removes those of processes no longer running; returns how many.
int remove_stale_temporaries(const std::string& path);

}  // namespace groovenet::cli
