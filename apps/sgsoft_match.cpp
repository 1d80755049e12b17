// sgsoft_match SRC TGT [--model FILE] [--map OUT.map] [--scores OUT.txt] [--colors OUTDIR]
//              [--gt SRC.vts TGT.vts] [--raw] [--zoomout F L S] [--left-right]
// Dense correspondence between two shapes (meshes or point clouds): one network pass per
// shape, then each source vertex goes to the target vertex with the most similar descriptor,
// and the map is refined with the shapes' Laplacian eigenbases (ZoomOut; --raw skips it).
//   --map     one line per source vertex: the 0-based index of its target vertex, nothing else
//   --scores  one line per source vertex: the cosine similarity of that match
//   --colors  OUTDIR/source.ply and OUTDIR/target.ply, the target coloured through the map
//   --gt      prints the mean geodesic error (x100, units of sqrt(target area)) under ground truth
#include "app_support.h"

#include <pcl_sgsoft/eval/evaluation.h>
#include <pcl_sgsoft/eval/geodesic_error.h>
#include <pcl_sgsoft/mesh/surface_io.h>
#include <pcl_sgsoft/vis/shape_scene.h>

#include <pcl/console/print.h>

#include <filesystem>
#include <fstream>
#include <iostream>

namespace fs = std::filesystem;
using namespace pcl::sgsoft;

int
main (int argc, char** argv)
{
  pcl::console::setVerbosityLevel (pcl::console::L_ERROR);
  const char* usage = "usage: sgsoft_match SRC TGT [--model FILE] [--map OUT.map] [--scores OUT.txt] [--colors OUTDIR]\n"
                      "                    [--gt SRC.vts TGT.vts] [--raw] [--zoomout F L S] [--left-right]\n";
  try
  {
    auto arity = sgsoft_apps::mapOptionArity ();
    arity.insert ({{"--model", 1}, {"--map", 1}, {"--scores", 1}, {"--colors", 1}, {"--gt", 2}, {"--help", 0}});
    const auto args = sgsoft_apps::parseArguments (argc, argv, arity);
    if (args.has ("--help"))
    {
      std::cout << usage << sgsoft_apps::kMapOptionsUsage;
      return 0;
    }
    if (args.positional.size () != 2)
    {
      std::cerr << usage;
      return 2;
    }
    const auto model = sgsoft_apps::loadModelOrDefault (args.get ("--model"));
    const auto m = sgsoft_apps::matchFiles (args.positional[0], args.positional[1], *model, sgsoft_apps::mapOptions (args),
                                   args.has ("--colors") ? sgsoft_apps::Directions::Both : sgsoft_apps::Directions::Forward);
    std::cout << "source " << args.positional[0] << ": " << m.source.numVertices () << " vertices"
              << (m.source.isPointCloud () ? " (point cloud)" : "") << "\n"
              << "target " << args.positional[1] << ": " << m.target.numVertices () << " vertices"
              << (m.target.isPointCloud () ? " (point cloud)" : "") << "\n"
              << "time: load " << m.seconds_load << " s, descriptors " << m.seconds_describe << " s, matching "
              << m.seconds_match << " s, refinement " << m.seconds_refine << " s, left-right " << m.seconds_decision
              << " s\n";
    if (m.tried_alternative)
      std::cout << "left-right decision: "
                << (m.choice == MapChoice::Direct ? "direct map" : m.choice == MapChoice::Mirrored ? "mirrored map" : "combined map")
                << " (orientation score " << m.orientation << ")\n";

    if (args.has ("--map"))
    {
      // Lines follow the source file's vertices and name target file vertices.
      std::vector<int> map (m.source.original_index.empty () ? m.source_to_target.size () : 0);
      for (std::size_t i = 0; i < m.source_to_target.size (); ++i)
      {
        const std::size_t file_vertex = m.source.original_index.empty () ? i : static_cast<std::size_t> (m.source.original_index[i]);
        if (file_vertex >= map.size ())
          map.resize (file_vertex + 1, -1);
        const int t = m.source_to_target[i];
        map[file_vertex] = m.target.original_index.empty () ? t : m.target.original_index[static_cast<std::size_t> (t)];
      }
      writeMap (args.get ("--map"), map);
      std::cout << "map: " << args.get ("--map") << "\n";
    }
    if (args.has ("--scores"))
    {
      std::ofstream out (args.get ("--scores"));
      for (float s : m.similarity)
        out << s << "\n";
      if (!out)
        throw std::runtime_error (args.get ("--scores") + ": cannot write");
      std::cout << "scores: " << args.get ("--scores") << "\n";
    }
    if (args.has ("--colors"))
    {
      const fs::path dir = args.get ("--colors");
      fs::create_directories (dir);
      const VertexColours source_colours = coordinateColours (m.source);
      VertexColours target_colours (m.target.numVertices (), 3);
      for (int t = 0; t < m.target.numVertices (); ++t)
        target_colours.row (t) = source_colours.row (m.target_to_source[static_cast<std::size_t> (t)]);
      savePly ((dir / "source.ply").string (), m.source, source_colours);
      savePly ((dir / "target.ply").string (), m.target, target_colours);
      std::cout << "colours: " << (dir / "source.ply").string () << ", " << (dir / "target.ply").string () << "\n";
    }
    if (args.has ("--gt"))
    {
      const auto& gt = args.options.at ("--gt");
      const auto errors = sgsoft_apps::groundTruthErrors (m, gt[0], gt[1]);
      std::cout << "mean geodesic error x100: " << 100.0 * mean (errors) << " (median " << 100.0 * median (errors)
                << ", " << errors.size () << " ground-truth points)\n";
    }
  }
  catch (const std::exception& e)
  {
    std::cerr << "sgsoft_match: " << e.what () << "\n";
    return 1;
  }
  return 0;
}
