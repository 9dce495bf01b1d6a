#include "model/checkpoint.hpp"

#include "util/error.hpp"

#include <iomanip>
#include <sstream>

namespace groovenet {

ModelFile make_checkpoint(const Fcrbm& model, const CdTrainer& trainer, const ModelMetadata& metadata) {
  ModelFile file;
  file.model = model;
  file.metadata = metadata;
  file.training = TrainingState{trainer.epoch(), trainer.options(), trainer.increments()};
  return file;
}

namespace {
// The options' floats are single precision: shown at that precision, 0.05 reads as 0.05.
std::string shown(const nlohmann::json& value) {
  if (!value.is_number_float()) return value.dump();
  std::ostringstream out;
  out << std::setprecision(7) << value.get<double>();
  return out.str();
}
}  // namespace

void require_same_run(const TrainingOptions& saved, const TrainingOptions& now, const std::string& source) {
  // The header's own form of the options, so every option the file stores is compared, and a new
  // one is compared as soon as it is stored.
  const nlohmann::json a = training_options_to_json(saved), b = training_options_to_json(now);
  std::string differences;
  for (auto it = a.begin(); it != a.end(); ++it) {
    if (it.key() == "epochs" || it.key() == "threads") continue;
    const nlohmann::json& other = b.contains(it.key()) ? b[it.key()] : nlohmann::json();
    if (*it == other) continue;
    differences += (differences.empty() ? "" : ", ") + it.key() + " " + shown(*it) + " (this run: " + shown(other) + ")";
  }
  if (!differences.empty())
    throw Error(source + ": the checkpoint was trained with other options: " + differences +
                "; resuming would not continue the same run (delete the checkpoint to start again)");
}

void resume_from_checkpoint(const ModelFile& checkpoint, CdTrainer& trainer, const std::string& source) {
  if (!checkpoint.training) throw Error(source + ": holds no training state (a finished model, not a checkpoint)");
  require_same_run(checkpoint.training->options, trainer.options(), source);
  trainer.restore(checkpoint.training->epochs_done, checkpoint.training->increments);
}

}  // namespace groovenet
