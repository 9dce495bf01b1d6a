#include "training_session.hpp"

#include "model/checkpoint.hpp"
#include "model_io.hpp"
#include "text_files.hpp"
#include "util/error.hpp"

#include <sys/stat.h>

namespace groovenet::cli {
namespace {
bool file_exists(const std::string& path) {
  struct stat info;
  return ::stat(path.c_str(), &info) == 0;
}
}  // namespace

int run_training_session(const TrainingSession& session, const std::vector<TrainingSequence>& training,
                         const std::vector<TrainingSequence>& validation, const EpochCallback& on_epoch) {
  // A run killed while writing leaves a temporary next to the file (never a truncated file).
  for (const std::string* path : {&session.checkpoint_path, &session.output_path})
    if (!path->empty()) remove_stale_temporaries(*path);
  Fcrbm model = Fcrbm::initialised(session.dims, session.init_seed);
  ModelFile checkpoint;
  const bool resuming = !session.checkpoint_path.empty() && file_exists(session.checkpoint_path);
  if (resuming) {
    checkpoint = load_model_file(session.checkpoint_path);
    if (!(checkpoint.model.dims == session.dims))
      throw Error(session.checkpoint_path + ": the checkpoint's dims differ from this run's");
    model = checkpoint.model;
  }
  CdTrainer trainer(model, training, session.options);
  if (resuming) resume_from_checkpoint(checkpoint, trainer, session.checkpoint_path);

  while (trainer.epoch() < session.options.epochs) {
    if (session.stop_after_epochs >= 0 && trainer.epoch() >= session.stop_after_epochs) return trainer.epoch();
    const EpochReport report = trainer.run_epoch();
    ValidationReport validation_report;
    if (!validation.empty()) validation_report = validate(model, training, validation);
    if (!session.checkpoint_path.empty())
      save_model_file(session.checkpoint_path, make_checkpoint(model, trainer, session.metadata));
    if (on_epoch) on_epoch(report, validation.empty() ? nullptr : &validation_report);
  }
  ModelFile finished;
  finished.model = Fcrbm{model.dims, trainer.finished_params()};  // the mean when averaging is on
  finished.metadata = session.metadata;
  finished.metadata.provenance["epochs"] = trainer.epoch();
  finished.metadata.provenance["training_options"] = training_options_to_json(session.options);
  if (!session.output_path.empty()) save_model_file(session.output_path, finished);
  return trainer.epoch();
}

}  // namespace groovenet::cli
