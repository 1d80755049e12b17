// sgsoft_transfer_labels SRC SRC_LABELS TGT OUT_LABELS [--model FILE] [--colors OUT.ply] (--help: all options)
// Per-vertex labels (one integer per line, one line per source vertex) carried onto the
// target: each target vertex takes the label of the source vertex whose descriptor is most
// similar. --colors writes the target with one colour per label.
#include "app_support.h"
#include <pcl_sgsoft/atomic_file.h>
#include "cli.h"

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
  CLI::App app{"Carries per-vertex integer labels (one per line) from a labelled source onto a target: each target "
               "vertex takes the label of the source vertex it is matched to.",
               "sgsoft_transfer_labels"};
  std::string source_path, labels_path, target_path, out_path, model_path, colors_path;
  sgsoft_apps::MapFlags map_flags;
  app.add_option ("SRC", source_path, "Source shape")->required ();
  app.add_option ("SRC_LABELS", labels_path, "Labels of the source's vertices, one integer per line")->required ();
  app.add_option ("TGT", target_path, "Target shape")->required ();
  app.add_option ("OUT_LABELS", out_path, "Labels of the target's vertices, written one per line")->required ();
  app.add_option ("--model", model_path, "Model file (default: the shipped default model)");
  app.add_option ("--colors", colors_path, "Write the target as PLY with one colour per label");
  sgsoft_apps::addMapOptions (app, map_flags);
  return sgsoft_apps::runApp (app, argc, argv, [&] {
    const auto raw = readIntegerFile (labels_path, "labels");
    const sgsoft_apps::LazyModel model (model_path);
    const auto m = sgsoft_apps::matchFiles (source_path, target_path, model, sgsoft_apps::mapOptions (map_flags),
                                   sgsoft_apps::Directions::Backward, sgsoft_apps::loadOptions (map_flags));
    if (static_cast<int> (raw.size ()) != m.source.numVertices ())
      throw std::runtime_error (labels_path + ": " + std::to_string (raw.size ()) + " labels for a source with " +
                                std::to_string (m.source.numVertices ()) + " vertices (one label per vertex is needed)");
    std::map<long, int> counts;
    std::vector<long> target_labels (static_cast<std::size_t> (m.target.numVertices ()));
    for (int t = 0; t < m.target.numVertices (); ++t)
    {
      target_labels[static_cast<std::size_t> (t)] = raw[static_cast<std::size_t> (m.target_to_source[static_cast<std::size_t> (t)])];
      ++counts[target_labels[static_cast<std::size_t> (t)]];
    }
    pcl::sgsoft::writeFileAtomically (out_path, [&] (std::ostream& out) {
      for (long label : target_labels)
        out << label << "\n";
    });
    std::cout << "labels: " << out_path << " (" << m.target.numVertices () << " target vertices, "
              << counts.size () << " distinct labels)\n";
    if (!colors_path.empty ())
    {
      Eigen::Matrix<unsigned char, Eigen::Dynamic, 3, Eigen::RowMajor> rgb (m.target.numVertices (), 3);
      for (int t = 0; t < m.target.numVertices (); ++t)
      {
        // A fixed pseudo-random colour per label value.
        const unsigned long h = static_cast<unsigned long> (target_labels[static_cast<std::size_t> (t)]) * 2654435761ul;
        rgb.row (t) << static_cast<unsigned char> (60 + (h & 0xff) % 180), static_cast<unsigned char> (60 + ((h >> 8) & 0xff) % 180),
            static_cast<unsigned char> (60 + ((h >> 16) & 0xff) % 180);
      }
      savePly (colors_path, m.target, rgb);
      std::cout << "colours: " << colors_path << "\n";
    }
  });
}
