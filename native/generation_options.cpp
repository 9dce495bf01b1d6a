#include "generation_options.hpp"

#include "util/error.hpp"

namespace groovenet::cli {

std::map<std::string, dance::TurnHold> turn_holds_by_name() {
  std::map<std::string, dance::TurnHold> holds;
  for (dance::TurnHold hold : dance::kTurnHolds) holds[dance::turn_hold_name(hold)] = hold;
  return holds;
}

std::vector<std::string> turn_hold_names() {
  std::vector<std::string> names;
  for (dance::TurnHold hold : dance::kTurnHolds) names.push_back(dance::turn_hold_name(hold));
  return names;
}

void add_generation_options(CLI::App& command, GenerationOptions& options) {
  command.add_option("--gibbs", options.gibbs, "Gibbs iterations per frame (0: the final mean-field pass only)")
      ->check(CLI::NonNegativeNumber)
      ->capture_default_str();
  command.add_option("--seed", options.seed, "random seed")->capture_default_str();
  command.add_option("--init-noise", options.init_noise, "noise on the previous frame that starts each frame's Gibbs chain")
      ->capture_default_str();
  command.add_option("--smoothing", options.smoothing, "output smoothing in [0, 1) (default: the model's)");
  command.add_option("--smoothing-order", options.smoothing_order,
                     "one-pole sections of the output smoothing in cascade (default: the model's; dance/output_smoother.hpp)")
      ->check(CLI::Range(1, dance::OutputSmoothing::kMaxOrder));
  command.add_option("--motion-gain", options.motion_gain,
                     "scale each shown frame's deviation from its slow running mean by this, times the model's per-dimension gains "
                     "(default: the model's; 1 when it has none: off; dance/motion_gain.hpp)")
      ->check(CLI::Range(double(dance::MotionGain::kMinGain), double(dance::MotionGain::kMaxGain)));
  command.add_option("--motion-gain-seconds", options.motion_gain_seconds,
                     "time constant of that running mean, seconds (default: the model's; 2 when it has none)")
      ->check(CLI::Range(0.04, double(dance::MotionGain::kMaxMeanSeconds)));
  command.add_flag("--no-fitted-motion-gain", options.no_fitted_gains, "leave out the model's fitted motion gains (fit-motion-gain)");
  command.add_option("--foot-cleanup", options.foot_cleanup_m,
                     "foot-contact clean-up: contact height in metres, 0: off (default: the model's; dance/foot_contact.hpp)")
      ->check(CLI::Range(0.0, 0.99));
  command.add_option("--foot-cleanup-turns", options.foot_cleanup_turns,
                     "which turns the clean-up holds: none, two-feet (only while both feet are down) or always (default: the model's)")
      ->check(CLI::IsMember(turn_hold_names()));
  command.add_option("--tempo-lock", options.tempo_lock,
                     "retime the dance onto the beat clock's period while it dances: on or off (default: the model's; "
                     "dance/tempo_lock.hpp)")
      ->check(CLI::IsMember({"on", "off"}));
}

std::unique_ptr<dance::Performer> make_performer(const ModelFile& file, const std::string& source, const GenerationOptions& options) {
  DancerOptions dancer;
  dancer.gibbs_iterations = options.gibbs;
  dancer.seed = options.seed;
  dancer.init_noise = options.init_noise;
  auto performer = std::make_unique<dance::Performer>(file, source, dancer);
  // Either smoothing setting alone keeps the model's other one, as the clean-up's do.
  dance::OutputSmoothing smoothing = performer->output_smoothing();
  if (options.smoothing >= 0) smoothing.amount = options.smoothing;
  if (options.smoothing_order > 0) smoothing.order = options.smoothing_order;
  performer->set_output_smoothing(smoothing);
  // Each motion-gain setting given keeps the model's others.
  dance::MotionGain gain = performer->motion_gain();
  if (options.motion_gain >= 0) gain.gain = options.motion_gain;
  if (options.motion_gain_seconds >= 0) gain.mean_seconds = options.motion_gain_seconds;
  if (options.no_fitted_gains) {
    gain.per_dimension.clear();
    gain.per_pattern.clear();
  }
  performer->set_motion_gain(gain);
  // Either setting alone keeps the model's other one.
  dance::FootCleanupSettings cleanup = performer->foot_cleanup();
  if (options.foot_cleanup_m >= 0) cleanup.contact_height = options.foot_cleanup_m;
  if (!options.foot_cleanup_turns.empty()) {
    if (!(cleanup.contact_height > 0)) throw Error("--foot-cleanup-turns: the model has no foot-contact clean-up; give --foot-cleanup too");
    cleanup.turns = dance::turn_hold_from_name(options.foot_cleanup_turns);
  }
  if (options.foot_cleanup_m >= 0 || !options.foot_cleanup_turns.empty()) performer->set_foot_cleanup(cleanup);
  if (options.tempo_lock == "off") performer->set_tempo_lock(std::nullopt);
  if (options.tempo_lock == "on" && !performer->tempo_lock()) {
    if (!performer->beat_clock()) throw Error("--tempo-lock: " + source + " has no beat clock to lock the dance to");
    if (performer->tempo_warp()) throw Error("--tempo-lock: " + source + " is tempo-warped; it already sets its own rate");
    performer->set_tempo_lock(dance::TempoLockSettings{});
  }
  return performer;
}

}  // namespace groovenet::cli
