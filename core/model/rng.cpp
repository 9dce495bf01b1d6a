#include "model/rng.hpp"

#include <cmath>

namespace groovenet {

std::uint64_t mix_seed(std::uint64_t value) {
  value += 0x9E3779B97F4A7C15ull;
  value = (value ^ (value >> 30)) * 0xBF58476D1CE4E5B9ull;
  value = (value ^ (value >> 27)) * 0x94D049BB133111EBull;
  return value ^ (value >> 31);
}

std::uint32_t derive_seed(std::uint64_t seed, std::uint64_t a, std::uint64_t b, std::uint64_t c) {
  std::uint64_t x = mix_seed(seed);
  x = mix_seed(x ^ a);
  x = mix_seed(x ^ b);
  x = mix_seed(x ^ c);
  return static_cast<std::uint32_t>(x >> 32);
}

void Rng::fill_uniform(float* out, std::size_t n) {
  engine_.for_each_run(n, [out](std::size_t first, const std::uint32_t* words, std::size_t count) {
    float* o = out + first;
    for (std::size_t i = 0; i < count; ++i) o[i] = to_uniform(Mt19937::temper(words[i]));
  });
}

float Rng::normal() {
  if (has_spare_) {
    has_spare_ = false;
    return spare_;
  }
  // 1 - uniform() is in (0, 1]: the logarithm stays finite. Computed in double so that the
  // native and WASM libm agree to well within float precision.
  const double u1 = 1.0 - double(uniform());
  const double u2 = double(uniform());
  const double radius = std::sqrt(-2.0 * std::log(u1));
  const double angle = 6.283185307179586 * u2;
  spare_ = float(radius * std::sin(angle));
  has_spare_ = true;
  return float(radius * std::cos(angle));
}

std::uint32_t Rng::below(std::uint32_t n) {
  const std::uint32_t limit = std::uint32_t(0xFFFFFFFFu - (0xFFFFFFFFu % n + 1) % n);  // accept [0, limit]
  std::uint32_t value;
  do value = static_cast<std::uint32_t>(engine_()); while (value > limit);
  return value % n;
}

}  // namespace groovenet
