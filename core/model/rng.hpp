#pragma once
// Random numbers that are the same natively (libstdc++) and in WASM (libc++): only the raw
// mt19937 bit stream is trusted (the standard fixes it; Mt19937 gives the same stream); every
// transform to uniform or normal variates is our own, because std::uniform_real_distribution and
// std::normal_distribution differ between the two libraries.
#include "model/mt19937.hpp"

#include <cstddef>
#include <cstdint>

namespace groovenet {

// Mixes a 64-bit value (splitmix64 finaliser). Used to derive independent seeds for each
// (epoch, batch, shard) so that training is reproducible whatever the thread count.
std::uint64_t mix_seed(std::uint64_t value);
std::uint32_t derive_seed(std::uint64_t seed, std::uint64_t a, std::uint64_t b = 0, std::uint64_t c = 0);

class Rng {
 public:
  explicit Rng(std::uint32_t seed = 5489u) : engine_(seed) {}

  void seed(std::uint32_t seed) { engine_.seed(seed); has_spare_ = false; }

  // Uniform in [0, 1) with 24 random bits: exactly representable as float.
  float uniform() { return to_uniform(engine_()); }
  // n uniforms, the same as n calls of uniform(), in one vectorised pass per run of the state.
  void fill_uniform(float* out, std::size_t n);

  // Standard normal by the Box-Muller transform on two uniforms (the second value is kept).
  float normal();

  // Uniform integer in [0, n) by rejection (no modulo bias), n > 0.
  std::uint32_t below(std::uint32_t n);

 private:
  // Through a signed int: the 24-bit value is exact either way, and int -> float is one vector
  // instruction where uint32 -> float is not.
  static float to_uniform(std::uint32_t bits) { return float(std::int32_t(bits >> 8)) * (1.0f / 16777216.0f); }

  Mt19937 engine_;
  float spare_ = 0.0f;
  bool has_spare_ = false;
};

}  // namespace groovenet
