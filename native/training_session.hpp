#pragma once
// A training run on disk: resumes from the checkpoint if there is one, trains epoch by epoch,
// writes the checkpoint atomically after every epoch (a kill loses at most the epoch in
// progress, and resuming gives the same bytes as an uninterrupted run), and writes the final
// model (without training state) atomically at the end.
#include "model/cd_trainer.hpp"
#include "model/model_file.hpp"

#include <functional>
#include <string>
#include <vector>

namespace groovenet::cli {

struct TrainingSession {
  FcrbmDims dims;
  std::uint32_t init_seed = 1;
  TrainingOptions options;
  ModelMetadata metadata;
  std::string checkpoint_path;  // empty: no checkpoints
  std::string output_path;      // the finished model
  int stop_after_epochs = -1;   // for tests of resuming: stop (as if killed) after this epoch
};

using EpochCallback = std::function<void(const EpochReport&, const ValidationReport*)>;

// Returns the number of epochs done when it stopped.
int run_training_session(const TrainingSession& session, const std::vector<TrainingSequence>& training,
                         const std::vector<TrainingSequence>& validation, const EpochCallback& on_epoch);

}  // namespace groovenet::cli
