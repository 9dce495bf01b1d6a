// The shipped pattern model dances the same after a change to the Performer: 100 frames of label
// steps through its three patterns, checked bit for bit against a checksum recorded before.
// Native only: WASM's floats differ in the last bits, and a Gibbs sample flipped by them changes
// every frame after.
#include "dance/performer.hpp"
#include "model/model_file.hpp"

#include <doctest/doctest.h>

#include <cstdint>
#include <cstring>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

using namespace groovenet;

namespace {
ModelFile shipped_pattern_model() {
  const std::string path = std::string(GROOVENET_SOURCE_DIR) + "/models/tang-patterns-R_7.gnm";
  std::ifstream in(path, std::ios::binary);
  REQUIRE_MESSAGE(in.good(), "cannot read " << path);
  const std::vector<std::uint8_t> bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  return decode_model_file(bytes.data(), bytes.size(), path);
}

// Recorded with the Performer before it became a chain of stages.
constexpr double kRecordedSum = 2400.2972134999982;
constexpr std::uint64_t kRecordedHash = 0x0c11a4fe81e0b06eull;

// FNV-1a over the bits of the values.
void hash_into(std::uint64_t& hash, const float* values, std::size_t count) {
  for (std::size_t i = 0; i < count; ++i) {
    std::uint32_t bits;
    std::memcpy(&bits, values + i, sizeof bits);
    for (int b = 0; b < 4; ++b) {
      hash ^= (bits >> (8 * b)) & 0xffu;
      hash *= 1099511628211ull;
    }
  }
}
}  // namespace

#ifndef __EMSCRIPTEN__
TEST_CASE("shipped pattern model: 100 frames of label steps through its patterns are the recorded ones") {
  const ModelFile file = shipped_pattern_model();
  dance::Performer performer(file, "tang-patterns-R_7.gnm");
  REQUIRE(performer.label_count() == 3);
  std::uint64_t hash = 14695981039346656037ull;
  double sum = 0;
  for (int t = 0; t < 100; ++t) {
    const int pattern = t < 40 ? 0 : t < 70 ? 1 : 2;
    const float* positions = performer.step_label(pattern);
    const std::size_t count = 3 * performer.joint_count();
    hash_into(hash, positions, count);
    for (std::size_t i = 0; i < count; ++i) sum += positions[i];
  }
  CHECK(sum == doctest::Approx(kRecordedSum).epsilon(1e-9));
  CHECK(hash == kRecordedHash);
}
#endif
