// sgsoft_train CONFIG.json [--restart] [--steps N] [--stop-after N] [--cache DIR] [--data DIR] [--out DIR]:
// trains an SGSoft model (see configs/). --data replaces data.dataset; --out puts the
// model (OUT/model.sgsoft) and checkpoints (OUT/checkpoints) under one folder.
// A killed run resumes from its checkpoint directory when started again with the same command.
#include <pcl_sgsoft/train/trainer.h>

#include <pcl/console/print.h>

#include <iostream>

int
main (int argc, char** argv)
{
  pcl::console::setVerbosityLevel (pcl::console::L_ERROR);
  if (argc < 2 || std::string (argv[1]) == "--help" || std::string (argv[1]) == "-h")
  {
    std::cerr << "usage: sgsoft_train CONFIG.json [--restart] [--steps N] [--stop-after N] [--cache DIR] [--data DIR] [--out DIR]\n";
    return argc < 2 ? 2 : 0;
  }
  try
  {
    auto config = pcl::sgsoft::loadTrainConfig (argv[1]);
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
