#include "training_session.hpp"

#include "line_chart_svg.hpp"
#include "model/checkpoint.hpp"
#include "model_io.hpp"
#include "text_files.hpp"
#include "util/error.hpp"

#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <map>
#include <set>

namespace groovenet::cli {
namespace {

std::string bar(int done, int total) {
  const int width = 24, filled = total ? done * width / total : width;
  return "[" + std::string(std::size_t(filled), '#') + std::string(std::size_t(width - filled), '.') + "]";
}

// The provenance keys in which a checkpoint's header may differ from the run resuming it.
nlohmann::json run_description(nlohmann::json provenance) {
  for (const char* key : {"curve", "groovenet_version"}) provenance.erase(key);
  return provenance;
}

void write_curve(const std::string& output, const nlohmann::json& curve) {
  std::map<std::string, ChartSeries> by_name;
  std::vector<std::string> order;
  for (const nlohmann::json& row : curve)
    for (auto it = row.begin(); it != row.end(); ++it) {
      if (it.key() == "epoch") continue;
      if (!by_name.count(it.key())) order.push_back(it.key());
      ChartSeries& s = by_name[it.key()];
      s.name = it.key();
      s.x.push_back(row["epoch"].get<double>());
      s.y.push_back(it->get<double>());
    }
  std::vector<ChartSeries> series;
  for (const std::string& name : order) series.push_back(by_name[name]);
  for (const std::string& path : {output + ".curve.svg", output + ".curve.json"}) remove_stale_temporaries(path);
  write_file_atomically(output + ".curve.svg",
                        line_chart_svg("Training curve: " + std::filesystem::path(output).filename().string(), "epoch", series));
  write_file_atomically(output + ".curve.json", curve.dump(1) + "\n");
}

}  // namespace

void run_training_session(const TrainingSession& session, ModelFile& file, const std::vector<TrainingSequence>& sequences) {
  const std::string& name = session.command;
  const auto to_file = [&](const Fcrbm& model) { return session.to_file ? session.to_file(model) : model; };
  const auto from_file = [&](const FcrbmParams& params) { return session.from_file ? session.from_file(params) : params; };
  // A run killed while writing leaves a temporary next to the file (never a truncated file).
  for (const std::string* path : {&session.checkpoint_path, &session.output_path})
    if (!path->empty()) remove_stale_temporaries(*path);

  nlohmann::json curve = nlohmann::json::array();
  CdTrainer trainer(file.model, sequences, session.options);
  if (!session.checkpoint_path.empty() && std::filesystem::exists(session.checkpoint_path)) {
    const ModelFile saved = load_model_file(session.checkpoint_path);
    if (!saved.training) throw Error(session.checkpoint_path + ": holds no training state (a finished model, not a checkpoint)");
    const nlohmann::json saved_run = run_description(saved.metadata.provenance), this_run = run_description(file.metadata.provenance);
    if (!(saved.model.dims == to_file(file.model).dims) || saved_run != this_run) {
      std::set<std::string> keys;
      for (const nlohmann::json* json : {&saved_run, &this_run})
        for (auto it = json->begin(); it != json->end(); ++it)
          if (saved_run.value(it.key(), nlohmann::json()) != this_run.value(it.key(), nlohmann::json())) keys.insert(it.key());
      std::string differences;
      for (const std::string& key : keys) differences += (differences.empty() ? "" : ", ") + key;
      if (!(saved.model.dims == to_file(file.model).dims)) differences += std::string(differences.empty() ? "" : ", ") + "model size";
      throw Error(session.checkpoint_path + ": a checkpoint of another run (it differs in: " + differences + "); delete it to start again");
    }
    // The model first, then the trainer's state, whose options must be this run's.
    file.model.params = from_file(saved.model.params);
    ModelFile state = saved;
    state.training->increments = from_file(saved.training->increments);
    resume_from_checkpoint(state, trainer, session.checkpoint_path);
    if (saved.metadata.provenance.contains("curve")) curve = saved.metadata.provenance["curve"];
    if (trainer.epoch() > session.options.epochs)
      throw Error(session.checkpoint_path + ": the checkpoint is after epoch " + std::to_string(trainer.epoch()) + ", beyond this run's " +
                  std::to_string(session.options.epochs) + " epochs");
    std::fprintf(stderr, "%s: resuming %s after epoch %d\n", name.c_str(), session.checkpoint_path.c_str(), trainer.epoch());
  }

  const int epochs = session.options.epochs;
  while (trainer.epoch() < epochs) {
    const auto started = std::chrono::steady_clock::now();
    const EpochReport report = trainer.run_epoch();
    nlohmann::json row = session.measure ? session.measure(report, file.model) : nlohmann::json();
    // A diverged epoch is never checkpointed: the checkpoint keeps the last good one.
    bool finite = std::isfinite(report.reconstruction_mse);
    if (row.is_object())
      for (const nlohmann::json& value : row) finite = finite && value.is_number() && std::isfinite(value.get<double>());
    if (!finite)
      throw Error(name + ": training diverged at epoch " + std::to_string(report.epoch) + " (try a smaller learning rate, or a tighter update cap)");
    std::string figures;
    if (row.is_object()) {
      for (auto it = row.begin(); it != row.end(); ++it) {
        if (it.key() == "reconstruction_mse") continue;  // said first
        char text[96];
        std::snprintf(text, sizeof text, " | %s %.4f", it.key().c_str(), it->get<double>());
        figures += text;
      }
      row["epoch"] = report.epoch;
      curve.push_back(row);
    }
    std::fprintf(stderr, "%s: epoch %d/%d %s reconstruction %.4f%s | %.1f s\n", name.c_str(), report.epoch, epochs,
                 bar(report.epoch, epochs).c_str(), report.reconstruction_mse, figures.c_str(),
                 std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count());
    if (!session.checkpoint_path.empty()) {
      ModelFile state = make_checkpoint(to_file(file.model), trainer, file.metadata);
      if (session.to_file) {
        // The momentum is a change of the weights: it unfolds as they do.
        Fcrbm increments{file.model.dims, trainer.increments()};
        state.training->increments = to_file(increments).params;
      }
      state.metadata.provenance["curve"] = curve;
      save_model_file(session.checkpoint_path, state);
    }
  }
  file.model = to_file(file.model);
  file.metadata.provenance["curve"] = curve;
  file.metadata.provenance["epochs"] = epochs;
  file.metadata.provenance["training"] = training_options_to_json(session.options);
  if (session.finish) session.finish(file);
  if (!session.output_path.empty()) {
    // The model last: once it is there, the run is complete.
    write_curve(session.output_path, curve);
    save_model_file(session.output_path, file);
  }
}

}  // namespace groovenet::cli
