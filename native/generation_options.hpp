#pragma once
// The generation settings that `generate` and `eval` share: one set of options, one way to
// build the Performer from them.
#include "dance/performer.hpp"
#include "model/model_file.hpp"

#include <CLI/CLI.hpp>

#include <cstdint>
#include <map>
#include <memory>
#include <string>
#include <vector>

namespace groovenet::cli {

struct GenerationOptions {
  int gibbs = 30;
  std::uint32_t seed = 1;
  float init_noise = DancerOptions{}.init_noise;
  float smoothing = -1;  // < 0: the model's own
  int smoothing_order = 0;  // 0: the model's own
  float motion_gain = -1;          // < 0: the model's own (dance/motion_gain.hpp; 1 when it has none)
  float motion_gain_seconds = -1;  // < 0: the model's own
  bool no_fitted_gains = false;    // drop the model's per-dimension (or per-pattern) gains
  double foot_cleanup_m = -1;  // < 0: the model's own
  std::string foot_cleanup_turns;  // empty: the model's own (dance::turn_hold_name otherwise)
  std::string tempo_lock;          // empty: the model's own; "on" or "off" (dance/tempo_lock.hpp)
};

// The clean-up's turn settings by their names (dance::turn_hold_name), for the options that take
// one: generate's and eval's here, train's --foot-cleanup-turns.
std::map<std::string, dance::TurnHold> turn_holds_by_name();
std::vector<std::string> turn_hold_names();

void add_generation_options(CLI::App& command, GenerationOptions& options);

// A Performer for the model with these settings; `source` names the model in errors.
std::unique_ptr<dance::Performer> make_performer(const ModelFile& file, const std::string& source, const GenerationOptions& options);

}  // namespace groovenet::cli
