#pragma once
// The 32-bit Mersenne Twister, giving exactly std::mt19937's stream (the standard fixes it), with
// one more way to read it: a whole run of outputs at once. std::mt19937 regenerates its 624-word
// state one word at a time behind a branch and tempers each output on its own; here the state is
// regenerated in three straight loops and a run of outputs is tempered in one, loops the compiler
// vectorises (SSE natively, SIMD128 in WASM). The Dancer draws 15,000 uniforms a frame.
#include <cstddef>
#include <cstdint>

namespace groovenet {

class Mt19937 {
 public:
  static constexpr int kStateSize = 624;
  static constexpr std::uint32_t kDefaultSeed = 5489u;  // std::mt19937's

  explicit Mt19937(std::uint32_t seed = kDefaultSeed) { this->seed(seed); }
  void seed(std::uint32_t seed);

  std::uint32_t operator()() {
    if (index_ == kStateSize) regenerate();
    return temper(state_[index_++]);
  }

  // Calls f(first, words, count) for the next `count` raw (untempered) state words in runs that
  // together cover the next n outputs in order; `first` is the offset of the run in the n
  // outputs. The caller tempers them with temper() (so that its loop stays one loop).
  template <class F>
  void for_each_run(std::size_t n, F&& f) {
    std::size_t done = 0;
    while (done < n) {
      if (index_ == kStateSize) regenerate();
      std::size_t count = std::size_t(kStateSize - index_);
      if (count > n - done) count = n - done;
      f(done, state_ + index_, count);
      index_ += int(count);
      done += count;
    }
  }

  static std::uint32_t temper(std::uint32_t y) {
    y ^= y >> 11;
    y ^= (y << 7) & 0x9d2c5680u;
    y ^= (y << 15) & 0xefc60000u;
    return y ^ (y >> 18);
  }

 private:
  void regenerate();

  std::uint32_t state_[kStateSize];
  int index_ = kStateSize;
};

}  // namespace groovenet
