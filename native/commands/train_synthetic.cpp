// `groovenet train-synthetic`: trains an FCRBM on the synthetic context-driven oscillators
// (core/model/synthetic_oscillators.hpp) through the same training session as `train`
// (training_session.hpp), in a second: the end-to-end test of checkpoints and resume that needs
// no data set (tests/node/fcrbm-checkpoint.test.mjs).
#include "commands.hpp"
#include "model/synthetic_oscillators.hpp"
#include "training_session.hpp"

#include <memory>

namespace groovenet::cli {
namespace {
struct SyntheticOptions {
  TrainingSession session;
  bool labels = false;
};

void run_train_synthetic(SyntheticOptions o) {
  TrainingSession& s = o.session;
  s.command = "train-synthetic";
  const FcrbmDims dims{2, 32, 32, 32, 32, 4, o.labels ? 4 : 2, o.labels ? 2 : 0};
  s.options.cd_steps = 1;
  s.options.batch_size = 50;
  s.options.lr_factors = s.options.lr_b_factors = s.options.lr_biases = s.options.lr_a_factors = s.options.lr_labels = 0.05f;
  s.options.momentum_delay_epochs = 1;
  s.options.past_noise = 0.1f;
  ModelFile file;
  file.model = Fcrbm::initialised(dims, 1);
  file.metadata.fps = 60;
  if (!o.labels) file.metadata.descriptor_layout = {"speed_selector", "constant"};
  file.metadata.provenance = {{"data", "synthetic oscillators"}, {"made_by", "groovenet train-synthetic"}};
  const auto training = synthetic::oscillator_sequences(o.labels, 2, 8, 60);
  const auto validation = synthetic::oscillator_sequences(o.labels, 1, 4, 60);
  s.measure = [&](const EpochReport& report, const Fcrbm& model) {
    const ValidationReport v = validate(model, training, validation);
    return nlohmann::json{{"reconstruction_mse", report.reconstruction_mse},
                          {"validation_one_step_mse", v.one_step_mse},
                          {"free_energy_gap", v.free_energy_gap}};
  };
  run_training_session(s, file, training);
}

void register_train_synthetic(CLI::App& app) {
  auto o = std::make_shared<SyntheticOptions>();
  CLI::App* command = app.add_subcommand("train-synthetic", "train an FCRBM on synthetic context-driven oscillators (checkpointed)");
  command->add_option("--out", o->session.output_path, "the finished model file");
  command->add_option("--checkpoint", o->session.checkpoint_path, "checkpoint written every epoch; resumed from if present");
  command->add_option("--epochs", o->session.options.epochs, "total epochs")->capture_default_str();
  command->add_option("--seed", o->session.options.seed, "training seed")->capture_default_str();
  command->add_option("--threads", o->session.options.threads, "threads")->capture_default_str();
  command->add_flag("--labels", o->labels, "label mode (one-hot pattern labels) instead of a real-valued context");
  o->session.options.epochs = 40;
  o->session.options.threads = 2;  // the result does not depend on it (see CdTrainer)
  command->callback([o] { run_train_synthetic(*o); });
}
}  // namespace

GROOVENET_COMMAND(register_train_synthetic);

}  // namespace groovenet::cli
