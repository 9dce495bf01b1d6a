#pragma once
// Checkpoints: a model file that also carries the trainer's state (epochs done, options, momentum
// increments). Because every random draw is derived from (seed, epoch, batch, shard), that state
// is all a new process needs to continue exactly where the old one stopped.
#include "model/cd_trainer.hpp"
#include "model/model_file.hpp"

namespace groovenet {

ModelFile make_checkpoint(const Fcrbm& model, const CdTrainer& trainer, const ModelMetadata& metadata);

// Restores the trainer from a checkpoint whose model has already been loaded into the trainer's
// model. Throws groovenet::Error if the file holds no training state or its options differ in a
// way that would change the result (seed, shards, batch size, CD steps).
void resume_from_checkpoint(const ModelFile& checkpoint, CdTrainer& trainer, const std::string& source);

}  // namespace groovenet
