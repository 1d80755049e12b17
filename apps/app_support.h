// Helpers shared by the command-line apps: model loading, matching two files, and re-running
// under Xvfb for headless screenshots (command lines: cli.h).
#pragma once

#include "described_files.h"

#include <pcl_sgsoft/mesh/surface.h>
#include <pcl_sgsoft/mesh/surface_validation.h>
#include <pcl_sgsoft/model/sgsoft_model.h>
#include <pcl_sgsoft/registration/dense_map.h>

#include <string>
#include <vector>

namespace sgsoft_apps {

/** \a path, or the default model's path (defaultModelPath()) when \a path is empty. */
std::string
modelPathOrDefault (const std::string& path);

/** The model at \a path, or the shipped default when \a path is empty. */
pcl::sgsoft::SGSoftModel::ConstPtr
loadModelOrDefault (const std::string& path);

/** Two shapes and their dense map in both directions. */
struct MatchedShapes
{
  pcl::sgsoft::Surface source, target;
  std::vector<int> source_to_target, target_to_source; // indices into the loaded vertices
  std::vector<float> similarity;                       // cosine similarity of each source match
  pcl::sgsoft::MapChoice choice = pcl::sgsoft::MapChoice::Direct; // what the left-right decision returned
  bool decision_made = false; // the left-right decision ran (asked for, and both are shapes, not descriptor files)
  bool tried_alternative = false;
  double orientation = 0;                                  // mapOrientation() score of source_to_target
  bool consistency_checked = false, repaired = false; // the anchor check ran / replaced the map
  double distortion_before = 0, distortion = 0;      // its distortions of the decided and returned maps
  double backward_distortion = 0;                    // the returned target_to_source map's (when checked)
  double seconds_load = 0, seconds_describe = 0, seconds_match = 0, seconds_refine = 0, seconds_decision = 0, seconds_consistency = 0;
  double seconds_proxy = 0; // building working proxies and lifting descriptors (inside seconds_describe)
  double seconds_lift = 0;  // carrying proxy maps to every vertex
  std::vector<std::string> notes; // what loading repaired or decided, "FILE: note" each
  int source_file_vertices = 0;   // the source file's vertex count (removal rules may drop some)
  std::vector<int> source_file_index, target_file_index; // the file's vertex of each described row
};

/** Which maps an app needs (each refined direction costs its own ZoomOut). */
enum class Directions
{
  Forward,  ///< source_to_target (and similarity)
  Backward, ///< target_to_source
  Both
};

/** Loads both files (meshes or point clouds; descriptor files too when
 * \a accept_descriptor_files), one network pass per shape file, exact cosine matching, then what
 * \a options ask for (refinement and the left-right decision), in the \a directions asked for; a
 * map not asked for is left empty. The surfaces of descriptor files are left empty. */
MatchedShapes
matchFiles (const std::string& source_path, const std::string& target_path, const LazyModel& model,
            const pcl::sgsoft::DenseMapOptions& options, Directions directions,
            const ShapeLoadOptions& load_options = ShapeLoadOptions (),
            bool accept_descriptor_files = false);

/** matchFiles() with \a model and again with \a second, returning the match whose forward map
 * keeps the anchors' geodesic distances better (MatchedShapes::distortion, map_consistency.h; the
 * backward map's for Directions::Backward),
 * with a note saying which model it came from. The anchor check runs on both maps; it repairs
 * them only when \a options ask for it. Two model files trained differently fail on different
 * one-view scans, and a wrong map distorts distances more (docs/BENCHMARKS.md). Both files must
 * be shape files (descriptor files carry one model's descriptors). */
MatchedShapes
matchFilesWithTwoModels (const std::string& source_path, const std::string& target_path, const LazyModel& model,
                         const LazyModel& second, const pcl::sgsoft::DenseMapOptions& options, Directions directions,
                         const ShapeLoadOptions& load_options = ShapeLoadOptions ());

struct MapFlags;

/** matchFiles() with the options \a flags ask for, or matchFilesWithTwoModels() when they name a
 * second model (which takes shape files only). */
MatchedShapes
matchFilesAsAsked (const std::string& source_path, const std::string& target_path, const LazyModel& model,
                   const MapFlags& flags, Directions directions, bool accept_descriptor_files = false);

/** matchFiles() for shapes already described (the --pairs mode describes each shape once). */
MatchedShapes
matchDescribed (const DescribedFile& source, const DescribedFile& target, const LazyModel& model,
                const pcl::sgsoft::DenseMapOptions& options, Directions directions);

/** The forward map with one line per source file vertex naming target file vertices (-1 for a
 * vertex a removal rule dropped). */
std::vector<int>
mapInFileNumbering (const MatchedShapes& m);

/** A map file read as each target vertex's source vertex (what 'sgsoft_match TARGET SOURCE
 * --map' writes), refused with a one-line error naming the file unless it has one line per
 * target vertex, each naming one of the source's vertices. */
std::vector<int>
readTargetToSourceMap (const std::string& path, int target_vertices, int source_vertices);

/** Mean geodesic error (x1, in units of sqrt(target area)) and the per-line errors of a map
 * under ground-truth files (.vts, 1-based, line k of one corresponds to line k of the other);
 * with \a sample > 0, only that many evenly spaced lines. */
std::vector<double>
groundTruthErrors (const MatchedShapes& shapes, const std::string& source_vts, const std::string& target_vts,
                   int sample = 0);

/** When there is no X display but xvfb-run exists, runs this program again under it (does not
 * return on success). Returns false when no display can be had. */
bool
ensureDisplay (int argc, char** argv);

} // namespace sgsoft_apps
