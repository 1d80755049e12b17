// sgsoft_match SRC TGT [--model FILE] [--map OUT.map] [--scores OUT.txt] [--colors OUTDIR]
//              [--gt SRC.vts TGT.vts] [--raw] [--zoomout F L S] [--left-right]   (--help lists them)
// Dense correspondence between two shapes (meshes or point clouds): one network pass per
// shape, then each source vertex goes to the target vertex with the most similar descriptor,
// and the map is refined with the shapes' Laplacian eigenbases (ZoomOut; --raw skips it).
//   --map     one line per source vertex: the 0-based index of its target vertex, nothing else
//   --scores  one line per source vertex: the cosine similarity of that match
//   --colors  OUTDIR/source.ply and OUTDIR/target.ply, the target coloured through the map
//   --gt      prints the mean geodesic error (x100, units of sqrt(target area)) under ground truth
#include "app_support.h"
#include <pcl_sgsoft/atomic_file.h>
#include "cli.h"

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
  CLI::App app{"Dense correspondence between two shapes (meshes or point clouds): one network pass per shape, "
               "nearest descriptors, then spectral refinement.",
               "sgsoft_match"};
  std::string source_path, target_path, model_path, map_path, scores_path, colors_dir;
  std::vector<std::string> gt;
  sgsoft_apps::MapFlags map_flags;
  app.add_option ("SRC", source_path, "Source shape (OFF, OBJ, PLY, PCD)")->required ();
  app.add_option ("TGT", target_path, "Target shape")->required ();
  app.add_option ("--model", model_path, "Model file (default: the shipped default model)");
  app.add_option ("--map", map_path, "Write the map: one line per source vertex, its 0-based target vertex");
  app.add_option ("--scores", scores_path, "Write the cosine similarity of each source vertex's match");
  app.add_option ("--colors", colors_dir, "Write OUTDIR/source.ply and OUTDIR/target.ply, coloured through the map");
  app.add_option ("--gt", gt, "Ground truth SRC.vts TGT.vts: print the mean geodesic error (x100)")->expected (2);
  sgsoft_apps::addMapOptions (app, map_flags);
  return sgsoft_apps::runApp (app, argc, argv, [&] {
    const auto model = sgsoft_apps::loadModelOrDefault (model_path);
    const auto m = sgsoft_apps::matchFiles (source_path, target_path, *model, sgsoft_apps::mapOptions (map_flags),
                                   !colors_dir.empty () ? sgsoft_apps::Directions::Both
                                                                 : sgsoft_apps::Directions::Forward,
                                            sgsoft_apps::loadOptions (map_flags));
    std::cout << "model " << sgsoft_apps::modelPathOrDefault (model_path) << "\n"
              << "source " << source_path << ": " << m.source.numVertices () << " vertices"
              << (m.source.isPointCloud () ? " (point cloud)" : "") << "\n"
              << "target " << target_path << ": " << m.target.numVertices () << " vertices"
              << (m.target.isPointCloud () ? " (point cloud)" : "") << "\n"
              << "time: load " << m.seconds_load << " s, descriptors " << m.seconds_describe << " s, matching "
              << m.seconds_match << " s, refinement " << m.seconds_refine << " s, left-right " << m.seconds_decision
              << " s\n";
    for (const auto& note : m.notes)
      std::cout << "note: " << note << "\n";
    if (m.tried_alternative)
      std::cout << "left-right decision: "
                << (m.choice == MapChoice::Direct ? "direct map" : m.choice == MapChoice::Mirrored ? "mirrored map" : "combined map")
                << " (orientation score " << m.orientation << ")\n";

    if (!map_path.empty ())
    {
      // Lines follow the source file's vertices and name target file vertices; a vertex that a
      // removal rule (--largest-component) dropped gets -1.
      std::vector<int> map (static_cast<std::size_t> (std::max<int> (m.source_file_vertices, m.source.numVertices ())), -1);
      for (std::size_t i = 0; i < m.source_to_target.size (); ++i)
      {
        const std::size_t file_vertex = m.source.original_index.empty () ? i : static_cast<std::size_t> (m.source.original_index[i]);
        if (file_vertex >= map.size ())
          map.resize (file_vertex + 1, -1);
        const int t = m.source_to_target[i];
        map[file_vertex] = m.target.original_index.empty () ? t : m.target.original_index[static_cast<std::size_t> (t)];
      }
      writeMap (map_path, map);
      std::cout << "map: " << map_path << "\n";
    }
    if (!scores_path.empty ())
    {
      writeFileAtomically (scores_path, [&] (std::ostream& out) {
        for (float s : m.similarity)
          out << s << "\n";
      });
      std::cout << "scores: " << scores_path << "\n";
    }
    if (!colors_dir.empty ())
    {
      const fs::path dir = colors_dir;
      fs::create_directories (dir);
      const VertexColours source_colours = coordinateColours (m.source);
      VertexColours target_colours (m.target.numVertices (), 3);
      for (int t = 0; t < m.target.numVertices (); ++t)
        target_colours.row (t) = source_colours.row (m.target_to_source[static_cast<std::size_t> (t)]);
      savePly ((dir / "source.ply").string (), m.source, source_colours);
      savePly ((dir / "target.ply").string (), m.target, target_colours);
      std::cout << "colours: " << (dir / "source.ply").string () << ", " << (dir / "target.ply").string () << "\n";
    }
    if (!gt.empty ())
    {
      const auto errors = sgsoft_apps::groundTruthErrors (m, gt[0], gt[1]);
      std::cout << "mean geodesic error x100: " << 100.0 * mean (errors) << " (median " << 100.0 * median (errors)
                << ", " << errors.size () << " ground-truth points)\n";
    }
  });
}
