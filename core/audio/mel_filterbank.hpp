#pragma once
// Essentia's MelBands (HTK mel warping, triangles weighted in mel, 'unit_sum' normalisation,
// 'power' type) stored sparsely: each band keeps only the bins inside its triangle.
#include <cstddef>
#include <vector>

namespace groovenet {

class MelFilterbank {
 public:
  MelFilterbank(std::size_t bands, double low_hz, double high_hz, double sample_rate,
                std::size_t spectrum_size);

  std::size_t bands() const { return first_bin_.size(); }
  // out[b] = sum over the band's bins of weight * spectrum[j]^2. Does not allocate.
  void apply(const float* spectrum, float* out) const;
  // The same from the squared spectrum (power[j] = spectrum[j]^2), summed in partial sums.
  void apply_to_power(const float* power, float* out) const;

 private:
  std::vector<std::size_t> first_bin_;
  std::vector<std::size_t> weight_offset_;  // start of band b in weights_; one past the end last
  std::vector<float> weights_;
};

}  // namespace groovenet
