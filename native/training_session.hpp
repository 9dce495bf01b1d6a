#pragma once
// The one training loop of every `train*` command: it removes the temporaries a killed run left,
// resumes from the checkpoint when there is one (refusing a checkpoint of another run), trains
// epoch by epoch, stops at the first epoch that diverges, writes the checkpoint atomically after
// every epoch (a kill loses at most the epoch in progress, and the resumed run writes the same
// bytes as an uninterrupted one), and at the end writes the finished model (without training
// state) and its training curve (<output>.curve.json and .curve.svg).
#include "model/cd_trainer.hpp"
#include "model/model_file.hpp"

#include <nlohmann/json.hpp>

#include <functional>
#include <string>
#include <vector>

namespace groovenet::cli {

struct TrainingSession {
  std::string command;          // names the command in messages ("train")
  std::string checkpoint_path;  // empty: no checkpoints
  std::string output_path;      // the finished model; empty: none written
  TrainingOptions options;
  // Measures the model after an epoch: one row of the curve (numbers by name), or null for an
  // epoch left out of the curve. Every number must be finite, or the run has diverged.
  std::function<nlohmann::json(const EpochReport&, const Fcrbm&)> measure;
  // A model that trains on fewer context units than its file holds (descriptors left out):
  // to_file makes the model the file holds, from_file takes a checkpoint's weights (or
  // momentum) back onto the trained context. Both empty: the file holds the model as trained.
  std::function<Fcrbm(const Fcrbm&)> to_file;
  std::function<FcrbmParams(const FcrbmParams&)> from_file;
  // What the command does to the trained model before it is written (the motion-gain fit).
  std::function<void(ModelFile&)> finish;
};

// Trains `file.model` (initialised, with its metadata) on `sequences`. On return `file` is the
// finished model as written: the file's model, and in the provenance the curve, the epochs and
// the training options (the checkpoint's provenance must be the run's own, curve and program
// version aside).
void run_training_session(const TrainingSession& session, ModelFile& file, const std::vector<TrainingSequence>& sequences);

}  // namespace groovenet::cli
