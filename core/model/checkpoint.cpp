#include "model/checkpoint.hpp"

#include "util/error.hpp"

namespace groovenet {

ModelFile make_checkpoint(const Fcrbm& model, const CdTrainer& trainer, const ModelMetadata& metadata) {
  ModelFile file;
  file.model = model;
  file.metadata = metadata;
  file.training = TrainingState{trainer.epoch(), trainer.options(), trainer.increments()};
  return file;
}

void resume_from_checkpoint(const ModelFile& checkpoint, CdTrainer& trainer, const std::string& source) {
  if (!checkpoint.training) throw Error(source + ": holds no training state (a finished model, not a checkpoint)");
  const TrainingOptions& saved = checkpoint.training->options;
  const TrainingOptions& now = trainer.options();
  auto differs = [&](const char* name, auto a, auto b) {
    if (a != b)
      throw Error(source + ": the checkpoint was trained with " + name + " = " + std::to_string(a) + ", this run has " +
                  std::to_string(b) + ": resuming would not continue the same run");
  };
  differs("seed", saved.seed, now.seed);
  differs("shards", saved.shards, now.shards);
  differs("batch_size", saved.batch_size, now.batch_size);
  differs("cd_steps", saved.cd_steps, now.cd_steps);
  trainer.restore(checkpoint.training->epochs_done, checkpoint.training->increments);
}

}  // namespace groovenet
