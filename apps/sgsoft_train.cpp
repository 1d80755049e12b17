// sgsoft_train CONFIG.json [--restart] [--steps N] [--stop-after N] [--cache DIR] [--data DIR] [--out DIR]:
// trains an SGSoft model (see configs/). --data replaces data.dataset; --out puts the
// model (OUT/model.sgsoft) and checkpoints (OUT/checkpoints) under one folder.
// A killed run resumes from its checkpoint directory when started again with the same command.
// sgsoft_train CONFIG.json --validate MODEL.sgsoft [--per-shape OUT.tsv]: the validation error of a
// model file on the run's held-back training material (and each validation shape's, as name<TAB>error x100).
// sgsoft_train --average OUT.sgsoft A.sgsoft B.sgsoft ...: writes the parameter-wise mean of
// models of one configuration (checkpoint averaging).
#include <pcl_sgsoft/model/sgsoft_model.h>
#include <pcl_sgsoft/train/trainer.h>

#include <pcl/console/print.h>

#include <fstream>
#include <iostream>

int
main (int argc, char** argv)
{
  pcl::console::setVerbosityLevel (pcl::console::L_ERROR);
  if (argc < 2 || std::string (argv[1]) == "--help" || std::string (argv[1]) == "-h")
  {
    std::cerr << "usage: sgsoft_train CONFIG.json [--restart] [--steps N] [--stop-after N] [--cache DIR] [--data DIR] [--out DIR]\n"
                 "       sgsoft_train CONFIG.json --validate MODEL.sgsoft [--per-shape OUT.tsv]\n"
                 "       sgsoft_train --average OUT.sgsoft A.sgsoft B.sgsoft ...\n";
    return argc < 2 ? 2 : 0;
  }
  try
  {
    if (std::string (argv[1]) == "--average")
    {
      if (argc < 5)
        throw std::invalid_argument ("--average needs OUT.sgsoft and at least two models");
      std::vector<pcl::sgsoft::SGSoftModel::ConstPtr> models;
      std::string sources;
      for (int i = 3; i < argc; ++i)
      {
        models.push_back (pcl::sgsoft::SGSoftModel::load (argv[i]));
        sources += std::string (sources.empty () ? "" : ", ") + "\"" + argv[i] + "\"";
      }
      const auto averaged = pcl::sgsoft::SGSoftModel::average (models);
      averaged->metadata = "{\"averaged_from\": [" + sources + "]}";
      averaged->save (argv[2]);
      std::cout << "model: " << argv[2] << " (mean of " << models.size () << " models)\n";
      return 0;
    }
    auto config = pcl::sgsoft::loadTrainConfig (argv[1]);
    if (argc >= 4 && std::string (argv[2]) == "--validate")
    {
      std::string per_shape_path;
      if (argc == 6 && std::string (argv[4]) == "--per-shape")
        per_shape_path = argv[5];
      else if (argc != 4)
        throw std::invalid_argument ("--validate takes MODEL.sgsoft and optionally --per-shape OUT.tsv");
      if (config.data.cache_dir.empty ())
        config.data.cache_dir = SGSOFT_DEFAULT_CACHE_DIR;
      const auto model = pcl::sgsoft::SGSoftModel::load (argv[3]);
      std::vector<std::pair<std::string, double>> per_shape;
      const double error = pcl::sgsoft::validateModel (config, *model, &per_shape);
      if (!per_shape_path.empty ())
      {
        std::ofstream out (per_shape_path);
        for (const auto& [name, e] : per_shape)
          out << name << '\t' << 100.0 * e << '\n';
        if (!out)
          throw std::runtime_error (per_shape_path + ": cannot write");
      }
      std::cout << "validation error x100 " << 100.0 * error << " (" << argv[3] << ")\n";
      return 0;
    }
    bool restart = false;
    for (int i = 2; i < argc; ++i)
    {
      const std::string a = argv[i];
      if (a == "--restart")
        restart = true;
      else if (a == "--steps" && i + 1 < argc)
        config.steps = std::stoi (argv[++i]);
      else if (a == "--stop-after" && i + 1 < argc)
        config.stop_after = std::stoi (argv[++i]);
      else if (a == "--cache" && i + 1 < argc)
        config.data.cache_dir = argv[++i];
      else if (a == "--data" && i + 1 < argc)
        config.data.dataset = argv[++i];
      else if (a == "--out" && i + 1 < argc)
      {
        // Both the model and the checkpoints go under this folder.
        const std::string out = argv[++i];
        config.output = out + "/model.sgsoft";
        config.checkpoint_dir = out + "/checkpoints";
      }
      else
        throw std::invalid_argument ("unknown argument " + a);
    }
    if (config.data.cache_dir.empty ())
      config.data.cache_dir = SGSOFT_DEFAULT_CACHE_DIR;
    const auto r = pcl::sgsoft::trainModel (config, restart);
    std::cout << "trained " << r.steps << " steps in " << r.seconds << " s; loss " << r.first_loss << " -> "
              << r.last_loss;
    if (r.validation_error >= 0)
      std::cout << "; validation error x100 " << 100.0 * r.validation_error;
    std::cout << "\nmodel: " << r.model_path << "\n";
  }
  catch (const std::exception& e)
  {
    std::cerr << "sgsoft_train: " << e.what () << "\n";
    return 1;
  }
  return 0;
}
