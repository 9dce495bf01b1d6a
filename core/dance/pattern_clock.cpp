#include "dance/pattern_clock.hpp"

#include "util/error.hpp"

#include <cmath>
#include <string>

namespace groovenet::dance {
namespace {
constexpr const char* kKey = "pattern_clock";
constexpr int kMaxBins = 64;
}  // namespace

std::optional<PatternClock> pattern_clock_for(const ModelFile& file, const std::string& source) {
  const auto& provenance = file.metadata.provenance;
  if (!provenance.is_object() || !provenance.contains(kKey)) return std::nullopt;
  const auto& entry = provenance[kKey];
  const std::string where = source + ": provenance.pattern_clock";
  if (!entry.is_object() || !entry.contains("bins") || !entry.contains("period_s") || !entry["bins"].is_number_integer() ||
      !entry["period_s"].is_number())
    throw Error(where + " must hold an integer 'bins' and a number 'period_s'");
  PatternClock clock{entry["bins"].get<int>(), entry["period_s"].get<double>()};
  if (clock.bins < 1 || clock.bins > kMaxBins) throw Error(where + ".bins must be in [1, " + std::to_string(kMaxBins) + "]");
  if (!(clock.period_s > 0 && clock.period_s < 60)) throw Error(where + ".period_s must be in (0, 60) seconds");
  const int labels = file.model.dims.labels;
  if (labels <= 0 || labels % clock.bins) {
    throw Error(where + ": the model's " + std::to_string(labels) + " labels are not patterns times " + std::to_string(clock.bins) + " phase bins");
  }
  return clock;
}

void store_pattern_clock(const PatternClock& clock, ModelFile& file) {
  file.metadata.provenance[kKey] = {{"bins", clock.bins}, {"period_s", clock.period_s}};
}

int phase_bin(double phase, int bins) {
  const double wrapped = phase - std::floor(phase);
  const int bin = int(std::floor(wrapped * bins));
  return bin < 0 ? 0 : bin >= bins ? bins - 1 : bin;  // a wrapped phase just under 1 can round to bins
}

PatternPhase::PatternPhase(const PatternClock& clock, double fps) : bins_(clock.bins), step_(1.0 / (clock.period_s * fps)) {
  if (!(fps > 0)) throw Error("pattern clock: fps must be positive");
}

int PatternPhase::step(int pattern) {
  const int label = pattern * bins_ + phase_bin(phase_, bins_);
  phase_ += step_;
  phase_ -= std::floor(phase_);
  return label;
}

}  // namespace groovenet::dance
