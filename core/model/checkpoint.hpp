#pragma once
// Checkpoints: a model file that also carries the trainer's state (epochs done, options and
// momentum increments). Because every random draw is
// derived from (seed, epoch, batch, shard), that state is all a new process needs to continue
// exactly where the old one stopped.
#include "model/cd_trainer.hpp"
#include "model/model_file.hpp"

namespace groovenet {

ModelFile make_checkpoint(const Fcrbm& model, const CdTrainer& trainer, const ModelMetadata& metadata);

// Throws groovenet::Error, naming `source` and every option that differs with both values, when a
// run with `now` would not continue the run that wrote the checkpoint with `saved`. Every option
// counts but two: the epoch count (a resumed run may go on for longer) and the thread count (the
// result does not depend on it). Learning rates, noise and auto-conditioning count: a resume that
// changed them would write a model that no single recipe trained.
void require_same_run(const TrainingOptions& saved, const TrainingOptions& now, const std::string& source);

// Restores the trainer from a checkpoint whose model has already been loaded into the trainer's
// model. Throws groovenet::Error if the file holds no training state or require_same_run refuses.
void resume_from_checkpoint(const ModelFile& checkpoint, CdTrainer& trainer, const std::string& source);

}  // namespace groovenet
