#pragma once
// A folder of its own for one test, removed with everything in it when the test ends. ctest runs
// each test case as its own process, two at a time, so the name must be unique across processes:
// mkdtemp creates it atomically (an unseeded std::rand() gave every process the same name, and
// one test removed the folder another was writing into).
#include <filesystem>
#include <stdexcept>
#include <string>

#include <stdlib.h>  // mkdtemp (POSIX)

namespace groovenet::test {

struct TemporaryFolder {
  std::filesystem::path path;
  explicit TemporaryFolder(const std::string& prefix = "groovenet-test") {
    std::string pattern = (std::filesystem::temp_directory_path() / (prefix + "-XXXXXX")).string();
    if (::mkdtemp(pattern.data()) == nullptr) throw std::runtime_error("cannot create a temporary folder from " + pattern);
    path = pattern;
  }
  ~TemporaryFolder() {
    std::error_code ignored;
    std::filesystem::remove_all(path, ignored);
  }
  TemporaryFolder(const TemporaryFolder&) = delete;
  TemporaryFolder& operator=(const TemporaryFolder&) = delete;
};

}  // namespace groovenet::test
