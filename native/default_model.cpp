#include "default_model.hpp"

#include "util/error.hpp"

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>

namespace groovenet::cli {

std::string shipped_models_dir() {
  if (const char* dir = std::getenv("GROOVENET_MODELS_DIR"); dir && *dir) return dir;
  return GROOVENET_MODELS_DIR;
}

std::string default_model_path() {
  const std::filesystem::path dir = shipped_models_dir();
  const std::filesystem::path pointer = dir / "default-model";
  std::ifstream in(pointer);
  if (!in) throw Error(pointer.string() + ": cannot read the name of the default model: pass a model with -m, or set GROOVENET_MODELS_DIR");
  std::string name;
  std::getline(in, name);
  while (!name.empty() && (name.back() == '\r' || name.back() == ' ')) name.pop_back();
  if (name.empty() || name.find('/') != std::string::npos)
    throw Error(pointer.string() + ": its first line must be the file name of a model in " + dir.string());
  const std::filesystem::path model = dir / name;
  if (!std::filesystem::is_regular_file(model))
    throw Error(model.string() + ": the default model named by " + pointer.string() + " is missing: pass a model with -m");
  return model.string();
}

std::string model_path_or_default(const std::string& explicit_path, const char* command) {
  if (!explicit_path.empty()) return explicit_path;
  std::string path = default_model_path();
  std::fprintf(stderr, "%s: no -m given: dancing with the shipped default model %s\n", command, path.c_str());
  return path;
}

}  // namespace groovenet::cli
