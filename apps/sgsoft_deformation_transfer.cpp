// sgsoft_deformation_transfer SRC_REST SRC_POSED TGT_REST OUT [--model FILE] [--map TGT_TO_SRC.map]
//                             (--help: all options)
// Carries a source's deformation (SRC_REST -> SRC_POSED, the same mesh moved) onto a target:
// the target takes the source's pose and keeps its own proportions. The correspondence is made
// here (the target's vertices matched to the rest source's), or read from a map that
// 'sgsoft_match TGT_REST SRC_REST --map' wrote. OUT is the target's mesh, moved (OFF, or PLY).
#include "app_support.h"
#include "cli.h"

#include <pcl_sgsoft/mesh/surface_io.h>
#include <pcl_sgsoft/registration/deformation_transfer.h>

#include <pcl/console/print.h>

#include <filesystem>
#include <iostream>

using namespace pcl::sgsoft;

namespace {

/** Whether the output is PLY (else OFF); any other extension is refused before any work. */
bool
writesPly (const std::string& path)
{
  const std::string extension = std::filesystem::path (path).extension ().string ();
  if (extension != ".ply" && extension != ".off")
    throw std::runtime_error (path + ": the output is written as .off or .ply");
  return extension == ".ply";
}

} // namespace

int
main (int argc, char** argv)
{
  pcl::console::setVerbosityLevel (pcl::console::L_ERROR);
  CLI::App app{"Carries a source's deformation (rest to posed, the same mesh moved) onto a target, which takes the "
               "source's pose and keeps its own proportions.",
               "sgsoft_deformation_transfer"};
  std::string source_rest_path, source_posed_path, target_path, out_path, model_path, map_path;
  sgsoft_apps::MapFlags map_flags;
  app.add_option ("SRC_REST", source_rest_path, "Source mesh at rest")->required ();
  app.add_option ("SRC_POSED", source_posed_path, "The same mesh, deformed (same vertices and faces)")->required ();
  app.add_option ("TGT_REST", target_path, "Target mesh at rest")->required ();
  app.add_option ("OUT", out_path, "The target, deformed (.off or .ply)")->required ();
  app.add_option ("--model", model_path, "Model file (default: the shipped default model)");
  app.add_option ("--map", map_path,
                  "Take the correspondence from this map instead of making it: one line per target vertex naming its "
                  "source vertex, as 'sgsoft_match TGT_REST SRC_REST --map FILE' writes it");
  sgsoft_apps::addMapOptions (app, map_flags);
  sgsoft_apps::addSecondModelOption (app, map_flags);
  return sgsoft_apps::runApp (app, argc, argv, [&] {
    const bool ply = writesPly (out_path);
    const Surface source_rest = loadSurface (source_rest_path), source_posed = loadSurface (source_posed_path);
    if (source_posed.numVertices () != source_rest.numVertices () || source_posed.numFaces () != source_rest.numFaces () ||
        source_posed.faces != source_rest.faces)
      throw std::runtime_error (source_posed_path + ": not the mesh of " + source_rest_path + " moved (" +
                                std::to_string (source_posed.numVertices ()) + " vertices and " +
                                std::to_string (source_posed.numFaces ()) + " faces against " +
                                std::to_string (source_rest.numVertices ()) + " and " +
                                std::to_string (source_rest.numFaces ()) + ", or other faces)");
    Surface target;
    std::vector<int> target_to_source;
    if (!map_path.empty ())
    {
      target = loadSurface (target_path);
      target_to_source = sgsoft_apps::readTargetToSourceMap (map_path, target.numVertices (), source_rest.numVertices ());
    }
    else
    {
      const sgsoft_apps::LazyModel model (model_path);
      auto m = sgsoft_apps::matchFilesAsAsked (source_rest_path, target_path, model, map_flags,
                                               sgsoft_apps::Directions::Backward);
      for (const auto& note : m.notes)
        std::cout << "note: " << note << "\n";
      // The map indexes the source as matchFiles loaded it: a loading option that removed
      // vertices would make it name other vertices of the rest and posed meshes read here.
      if (m.source.numVertices () != source_rest.numVertices ())
        throw std::runtime_error (source_rest_path + ": the loading options kept " + std::to_string (m.source.numVertices ()) +
                                  " of its " + std::to_string (source_rest.numVertices ()) +
                                  " vertices; deformation transfer needs every vertex of the source");
      target = std::move (m.target);
      target_to_source = std::move (m.target_to_source);
    }
    if (target.isPointCloud ())
      throw std::runtime_error (target_path + ": deformation transfer needs a triangle mesh, got a point cloud");
    target.vertices = transferDeformation (source_rest, source_posed, target, target_to_source);
    if (ply)
      savePly (out_path, target);
    else
      saveOff (out_path, target);
    std::cout << "deformed: " << out_path << " (" << target.numVertices () << " vertices)\n";
  });
}
