#include "model/mt19937.hpp"

namespace groovenet {
namespace {
constexpr int kShift = 397;  // the recurrence's middle word: x[i + 624] uses x[i + 397]
constexpr std::uint32_t kMatrix = 0x9908b0dfu, kUpper = 0x80000000u, kLower = 0x7fffffffu;

// x[i + 624] = x[i + 397] ^ twist(upper bit of x[i], lower 31 bits of x[i + 1]).
inline std::uint32_t next_word(std::uint32_t middle, std::uint32_t current, std::uint32_t following) {
  const std::uint32_t y = (current & kUpper) | (following & kLower);
  return middle ^ (y >> 1) ^ ((0u - (y & 1u)) & kMatrix);  // no branch on the low bit
}
}  // namespace

void Mt19937::seed(std::uint32_t seed) {
  state_[0] = seed;
  for (int i = 1; i < kStateSize; ++i) state_[i] = 1812433253u * (state_[i - 1] ^ (state_[i - 1] >> 30)) + std::uint32_t(i);
  index_ = kStateSize;
}

// In place, in order, as the recurrence defines it; split where the middle word's index wraps, so
// that each loop reads at fixed offsets (ahead of what it writes, or 227 words behind it) and
// vectorises.
void Mt19937::regenerate() {
  constexpr int n = kStateSize, wrap = n - kShift;  // 227
  std::uint32_t* x = state_;
  for (int i = 0; i < wrap; ++i) x[i] = next_word(x[i + kShift], x[i], x[i + 1]);
  for (int i = wrap; i < n - 1; ++i) x[i] = next_word(x[i - wrap], x[i], x[i + 1]);
  x[n - 1] = next_word(x[kShift - 1], x[n - 1], x[0]);
  index_ = 0;
}

}  // namespace groovenet
