// sgsoft_train CONFIG.json [--restart] [--steps N] [--stop-after N] [--cache DIR] [--data DIR] [--out DIR]:
// trains an SGSoft model (see configs/). --data replaces data.dataset; --out puts the
// model (OUT/model.sgsoft) and checkpoints (OUT/checkpoints) under one folder.
// A killed run resumes from its checkpoint directory when started again with the same command.
// A configuration with "stages" (see loadTrainStages()) runs its curriculum in one command: each
// stage in CHECKPOINTS/stageK, starting from the stage before; finished stages are skipped on a rerun,
// so a stage appended to a finished curriculum trains alone, from the model the last stage wrote.
// sgsoft_train CONFIG.json --validate MODEL.sgsoft [--per-shape OUT.tsv]: the validation error of a
// model file on the run's held-back training material (and each validation shape's, as name<TAB>error x100).
// sgsoft_train --upgrade-model OLD.sgsoft NEW.sgsoft: rewrites a model file of the LibTorch
// format (version 1) in the current one.
// sgsoft_train --average OUT.sgsoft A.sgsoft B.sgsoft ...: writes the parameter-wise mean of
// models of one configuration (checkpoint averaging).
#include "cli.h"
#include <pcl_sgsoft/atomic_file.h>

#include <pcl_sgsoft/model/sgsoft_model.h>
#include <pcl_sgsoft/train/trainer.h>

#include <pcl/console/print.h>

#include <filesystem>
#include <fstream>
#include <iostream>

namespace {

void
averageModels (const std::vector<std::string>& paths)
{
  if (paths.size () < 3)
    throw std::invalid_argument ("--average needs OUT.sgsoft and at least two models");
  std::vector<pcl::sgsoft::SGSoftModel::ConstPtr> models;
  std::string sources;
  for (std::size_t i = 1; i < paths.size (); ++i)
  {
    models.push_back (pcl::sgsoft::SGSoftModel::load (paths[i]));
    sources += std::string (sources.empty () ? "" : ", ") + "\"" + paths[i] + "\"";
  }
  const auto averaged = pcl::sgsoft::SGSoftModel::average (models);
  averaged->metadata = "{\"averaged_from\": [" + sources + "]}";
  averaged->save (paths[0]);
  std::cout << "model: " << paths[0] << " (mean of " << models.size () << " models)\n";
}

void
validate (pcl::sgsoft::TrainConfig config, const std::string& model_path, const std::string& per_shape_path)
{
  const auto model = pcl::sgsoft::SGSoftModel::load (model_path);
  std::vector<std::pair<std::string, double>> per_shape;
  const double error = pcl::sgsoft::validateModel (config, *model, &per_shape);
  if (!per_shape_path.empty ())
  {
    pcl::sgsoft::writeFileAtomically (per_shape_path, [&] (std::ostream& out) {
      for (const auto& [name, e] : per_shape)
        out << name << '\t' << 100.0 * e << '\n';
    });
  }
  std::cout << "validation error x100 " << 100.0 * error << " (" << model_path << ")\n";
}

/** A finished stage whose model file is gone: a stage appended to a finished curriculum finds
 * the stage before it written as the curriculum's output (it was the last one then), a file a
 * later stage may since have replaced. The stage's own checkpoint folder still holds its last
 * step's network (latest.sgsoft, the same weights), which is copied back so that the next stage
 * can start from it. */
void
recoverStageModel (const std::string& checkpoint_dir, const std::string& stage_output)
{
  namespace fs = std::filesystem;
  if (fs::exists (stage_output))
    return;
  const std::string latest = checkpoint_dir + "/latest.sgsoft";
  if (!fs::exists (latest))
    throw std::runtime_error (checkpoint_dir + ": the stage finished, but neither its model " + stage_output + " nor " +
                              latest + " exists; rerun with --restart");
  fs::create_directories (fs::path (stage_output).parent_path ());
  pcl::sgsoft::writeFileAtomically (stage_output, [&] (std::ostream& out) { out << std::ifstream (latest, std::ios::binary).rdbuf (); });
  std::cout << "  its model was the curriculum's output then; " << latest << " copied to " << stage_output << "\n";
}

} // namespace

int
main (int argc, char** argv)
{
  pcl::console::setVerbosityLevel (pcl::console::L_ERROR);
  CLI::App app{"Trains an SGSoft model from a configuration (configs/); a killed run resumes from its checkpoints "
               "when started again with the same command.",
               "sgsoft_train"};
  std::string config_path, cache, data, out, validate_path, per_shape_path;
  std::vector<std::string> average;
  bool restart = false;
  int steps = -1, stop_after = -1;
  auto* config_option = app.add_option ("CONFIG", config_path, "Training configuration (JSON)");
  app.add_flag ("--restart", restart, "Start again from step 0, ignoring checkpoints");
  app.add_option ("--steps", steps, "Total steps (overrides the configuration)");
  app.add_option ("--stop-after", stop_after, "Stop after this many steps of this run (resume later)");
  app.add_option ("--cache", cache, "Cache folder for network inputs (default: the build tree's)");
  app.add_option ("--data", data, "Replaces data.dataset");
  app.add_option ("--out", out, "Write OUT/model.sgsoft and OUT/checkpoints");
  auto* validate_option =
      app.add_option ("--validate", validate_path, "Only print MODEL's error on the run's held-back training material");
  app.add_option ("--per-shape", per_shape_path, "With --validate: each validation shape's error (name, x100)")
      ->needs (validate_option);
  app.add_option ("--average", average, "OUT.sgsoft A.sgsoft B.sgsoft ...: the parameter-wise mean of models")
      ->excludes (config_option);
  std::vector<std::string> upgrade;
  app.add_option ("--upgrade-model", upgrade,
                  "OLD.sgsoft NEW.sgsoft: rewrite a model of the LibTorch format (version 1) in the current format")
      ->expected (2)
      ->excludes (config_option);
  return sgsoft_apps::runApp (app, argc, argv, [&] {
    if (!average.empty ())
      return averageModels (average);
    if (!upgrade.empty ())
    {
      const std::string identity = pcl::sgsoft::upgradeModelFile (upgrade[0], upgrade[1]);
      std::cout << upgrade[1] << ": model " << identity << " (from " << upgrade[0] << ")\n";
      return;
    }
    if (config_path.empty ())
      throw std::invalid_argument ("a CONFIG.json is needed (or --average)");
    auto stages = pcl::sgsoft::loadTrainStages (config_path);
    if (stages.size () > 1 && steps > 0)
      throw std::invalid_argument (config_path + ": --steps is for configurations without stages (set each stage's steps)");
    for (auto& stage : stages)
    {
      auto& config = stage.config;
      if (!cache.empty ())
        config.data.cache_dir = cache;
      if (config.data.cache_dir.empty ())
        config.data.cache_dir = SGSOFT_DEFAULT_CACHE_DIR;
      if (steps > 0)
        config.steps = steps;
      if (stop_after > 0)
        config.stop_after = stop_after;
      if (!data.empty ())
        config.data.dataset = data;
      if (!out.empty ())
      {
        // Both the model and the checkpoints go under this folder.
        config.output = out + "/model.sgsoft";
        config.checkpoint_dir = out + "/checkpoints";
      }
    }
    if (!validate_path.empty ())
      return validate (stages.back ().config, validate_path, per_shape_path);
    pcl::sgsoft::chainStages (stages);
    for (std::size_t k = 0; k < stages.size (); ++k)
    {
      const auto& config = stages[k].config;
      // A finished stage leaves a marker beside its checkpoints; a rerun goes on with the next.
      const std::string done = config.checkpoint_dir + "/finished";
      if (stages.size () > 1)
      {
        if (!restart && std::ifstream (done))
        {
          std::cout << stages[k].name << " (" << k + 1 << "/" << stages.size () << "): finished before, " << config.output
                    << "\n";
          recoverStageModel (config.checkpoint_dir, config.output);
          continue;
        }
        std::cout << stages[k].name << " (" << k + 1 << "/" << stages.size () << "): " << config.steps << " steps\n";
      }
      const auto r = pcl::sgsoft::trainModel (config, restart);
      std::cout << "trained " << r.steps << " steps in " << r.seconds << " s; loss " << r.first_loss << " -> "
                << r.last_loss;
      if (r.validation_error >= 0)
        std::cout << "; validation error x100 " << 100.0 * r.validation_error;
      std::cout << "\nmodel: " << r.model_path << "\n";
      if (r.steps < config.steps)
      {
        std::cout << "stopped at step " << r.steps << " of " << config.steps
                  << (stages.size () > 1 ? " in " + stages[k].name : std::string ()) << "; run the same command again to go on\n";
        return;
      }
      if (stages.size () > 1)
        pcl::sgsoft::writeFileAtomically (done, [&] (std::ostream& o) { o << r.model_path << "\n"; });
    }
  });
}
