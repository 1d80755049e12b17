// sgsoft_transfer_labels SRC SRC_LABELS TGT OUT_LABELS [--model FILE] [--colors OUT.ply]
// Per-vertex labels (one integer per line, one line per source vertex) carried onto the
// target: each target vertex takes the label of the source vertex whose descriptor is most
// similar. --colors writes the target with one colour per label.
#include "app_support.h"

#include <pcl_sgsoft/eval/benchmark_dataset.h>
#include <pcl_sgsoft/mesh/surface_io.h>

#include <pcl/console/print.h>

#include <fstream>
#include <iostream>
#include <map>

using namespace pcl::sgsoft;

int
main (int argc, char** argv)
{
  pcl::console::setVerbosityLevel (pcl::console::L_ERROR);
  const char* usage = "usage: sgsoft_transfer_labels SRC SRC_LABELS TGT OUT_LABELS [--model FILE] [--colors OUT.ply]\n"
                      "                              [--raw] [--zoomout F L S] [--left-right]\n";
  try
  {
    auto arity = sgsoft_apps::mapOptionArity ();
    arity.insert ({{"--model", 1}, {"--colors", 1}, {"--help", 0}});
    const auto args = sgsoft_apps::parseArguments (argc, argv, arity);
    if (args.has ("--help"))
    {
      std::cout << usage << sgsoft_apps::kMapOptionsUsage;
      return 0;
    }
    if (args.positional.size () != 4)
    {
      std::cerr << usage;
      return 2;
    }
    const std::string& labels_path = args.positional[1];
    const auto raw = readIntegerFile (labels_path, "labels");
    const auto model = sgsoft_apps::loadModelOrDefault (args.get ("--model"));
    const auto m = sgsoft_apps::matchFiles (args.positional[0], args.positional[2], *model, sgsoft_apps::mapOptions (args),
                                   sgsoft_apps::Directions::Backward);
    if (static_cast<int> (raw.size ()) != m.source.numVertices ())
      throw std::runtime_error (labels_path + ": " + std::to_string (raw.size ()) + " labels for a source with " +
                                std::to_string (m.source.numVertices ()) + " vertices (one label per vertex is needed)");
    std::ofstream out (args.positional[3]);
    std::map<long, int> counts;
    std::vector<long> target_labels (static_cast<std::size_t> (m.target.numVertices ()));
    for (int t = 0; t < m.target.numVertices (); ++t)
    {
      target_labels[static_cast<std::size_t> (t)] = raw[static_cast<std::size_t> (m.target_to_source[static_cast<std::size_t> (t)])];
      out << target_labels[static_cast<std::size_t> (t)] << "\n";
      ++counts[target_labels[static_cast<std::size_t> (t)]];
    }
    if (!out)
      throw std::runtime_error (args.positional[3] + ": cannot write");
    std::cout << "labels: " << args.positional[3] << " (" << m.target.numVertices () << " target vertices, "
              << counts.size () << " distinct labels)\n";
    if (args.has ("--colors"))
    {
      Eigen::Matrix<unsigned char, Eigen::Dynamic, 3, Eigen::RowMajor> rgb (m.target.numVertices (), 3);
      for (int t = 0; t < m.target.numVertices (); ++t)
      {
        // A fixed pseudo-random colour per label value.
        const unsigned long h = static_cast<unsigned long> (target_labels[static_cast<std::size_t> (t)]) * 2654435761ul;
        rgb.row (t) << static_cast<unsigned char> (60 + (h & 0xff) % 180), static_cast<unsigned char> (60 + ((h >> 8) & 0xff) % 180),
            static_cast<unsigned char> (60 + ((h >> 16) & 0xff) % 180);
      }
      savePly (args.get ("--colors"), m.target, rgb);
      std::cout << "colours: " << args.get ("--colors") << "\n";
    }
  }
  catch (const std::exception& e)
  {
    std::cerr << "sgsoft_transfer_labels: " << e.what () << "\n";
    return 1;
  }
  return 0;
}
