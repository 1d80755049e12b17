// sgsoft_eval: the benchmark harness. Runs one correspondence method on benchmark
// folders with ground truth and reports mean geodesic error, error curves,
// symmetric flips and time per pair.
//
//   sgsoft_eval --method NAME --dataset DIR [--dataset DIR ...] [--pairs N]
//               [--save-maps OUTDIR] [--report OUT.json] [--cache DIR]
//               [--split test|train] [--classes a,b,...] [--radius R] [--threads T]
//               [--model FILE] [--random-rotation SEED] [--quiet]
#include <pcl_sgsoft/eval/evaluation.h>
#include <pcl_sgsoft/eval/report.h>

#include <pcl/console/print.h>

#include <filesystem>
#include <fstream>
#include <iostream>
#include <sstream>

#ifdef _OPENMP
#include <omp.h>
#endif

namespace fs = std::filesystem;
using namespace pcl::sgsoft;

namespace {

void
usage ()
{
  std::cerr << "usage: sgsoft_eval --method NAME --dataset DIR [--dataset DIR ...] [--pairs N]\n"
               "                   [--save-maps OUTDIR] [--report OUT.json] [--cache DIR]\n"
               "                   [--split test|train] [--classes a,b,...] [--radius R] [--threads T]\n"
               "                   [--model FILE] [--random-rotation SEED] [--quiet]\n"
               "                   [--refine] [--zoomout FIRST,LAST,STEP] [--zoomout-samples N]\n"
               "                   [--left-right] [--min-orientation S]\n"
               "methods:";
  for (const auto& n : descriptorMethodNames ())
    std::cerr << ' ' << n;
  std::cerr << "\n--report OUT.json also writes OUT.md (table) and OUT.png (error curves).\n"
               "With several --dataset, --save-maps writes into OUTDIR/<dataset>/.\n";
}

std::vector<std::string>
splitCommas (const std::string& s)
{
  std::vector<std::string> out;
  std::stringstream in (s);
  std::string item;
  while (std::getline (in, item, ','))
    if (!item.empty ())
      out.push_back (item);
  return out;
}

} // namespace

int
main (int argc, char** argv)
{
  pcl::console::setVerbosityLevel (pcl::console::L_ERROR);
  std::string method_name, report, maps;
  std::vector<std::string> datasets;
  EvaluationOptions options;
  options.cache_dir = SGSOFT_DEFAULT_CACHE_DIR;
  MethodOptions method_options;
  try
  {
    for (int i = 1; i < argc; ++i)
    {
      const std::string a = argv[i];
      auto value = [&] () -> std::string {
        if (i + 1 >= argc)
          throw std::invalid_argument (a + " needs a value");
        return argv[++i];
      };
      if (a == "--method")
        method_name = value ();
      else if (a == "--dataset")
        datasets.push_back (value ());
      else if (a == "--pairs")
        options.max_pairs = std::stoi (value ());
      else if (a == "--save-maps")
        maps = value ();
      else if (a == "--report")
        report = value ();
      else if (a == "--cache")
        options.cache_dir = value ();
      else if (a == "--split")
      {
        const std::string s = value ();
        if (s != "test" && s != "train")
          throw std::invalid_argument ("--split must be test or train");
        options.training_split = s == "train";
      }
      else if (a == "--classes")
        options.classes = splitCommas (value ());
      else if (a == "--radius")
        method_options.radius = std::stod (value ());
      else if (a == "--model")
        method_options.model_path = value ();
      else if (a == "--threads")
        method_options.threads = std::stoi (value ());
      else if (a == "--random-rotation")
        options.random_rotation_seed = std::stoull (value ());
      else if (a == "--refine")
        options.map.refine = true;
      else if (a == "--left-right")
        options.map.left_right = true;
      else if (a == "--min-orientation")
        options.map.min_orientation = std::stod (value ());
      else if (a == "--zoomout")
      {
        const auto sizes = splitCommas (value ());
        if (sizes.size () != 3)
          throw std::invalid_argument ("--zoomout needs FIRST,LAST,STEP");
        options.map.zoomout.initial_size = std::stoi (sizes[0]);
        options.map.zoomout.final_size = std::stoi (sizes[1]);
        options.map.zoomout.step = std::stoi (sizes[2]);
      }
      else if (a == "--zoomout-descriptors")
        options.map.zoomout.descriptor_weight = std::stod (value ());
      else if (a == "--zoomout-free")
        options.map.zoomout.orthogonal = false;
      else if (a == "--zoomout-samples")
        options.map.zoomout.samples = std::stoi (value ());
      else if (a == "--quiet")
        options.progress = false;
      else if (a == "-h" || a == "--help")
      {
        usage ();
        return 0;
      }
      else
        throw std::invalid_argument ("unknown argument " + a);
    }
    if (method_name.empty () || datasets.empty ())
    {
      usage ();
      return 2;
    }
#ifdef _OPENMP
    omp_set_num_threads (method_options.threads);
#endif
    const auto method = makeDescriptorMethod (method_name, method_options);
    std::vector<DatasetResult> results;
    for (const auto& dir : datasets)
    {
      const auto dataset = BenchmarkDataset::open (dir);
      EvaluationOptions o = options;
      if (!maps.empty ())
        o.save_maps_dir = datasets.size () > 1 ? (fs::path (maps) / dataset.name).string () : maps;
      results.push_back (evaluate (*method, dataset, o));
    }
    const std::string table = markdownTable (results);
    std::cout << table;
    if (!report.empty ())
    {
      if (fs::path (report).has_parent_path ())
        fs::create_directories (fs::path (report).parent_path ());
      writeJsonReport (report, results);
      const fs::path base = fs::path (report).replace_extension ();
      std::ofstream (base.string () + ".md") << "Measured " << machineDescription () << "\n\n" << table;
      writeCurvePlot (base.string () + ".png", results);
      std::cerr << "report: " << report << ", " << base.string () << ".md, " << base.string () << ".png\n";
    }
  }
  catch (const std::exception& e)
  {
    std::cerr << "sgsoft_eval: " << e.what () << "\n";
    return 1;
  }
  return 0;
}
