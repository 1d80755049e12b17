// Helpers shared by the command-line apps: argument parsing, model loading, matching two
// files, and re-running under Xvfb for headless screenshots.
#pragma once

#include <pcl_sgsoft/mesh/surface.h>
#include <pcl_sgsoft/model/sgsoft_model.h>

#include <map>
#include <string>
#include <vector>

namespace sgsoft_apps {

/** Positional arguments and "--name value..." options; unknown options are an error. */
struct Arguments
{
  std::vector<std::string> positional;
  std::map<std::string, std::vector<std::string>> options; // name -> its values (flags: none)
  bool has (const std::string& name) const { return options.count (name) > 0; }
  std::string get (const std::string& name, const std::string& fallback = "") const;
};

/** \a arity: option name -> number of values it takes (0 for a flag). */
Arguments
parseArguments (int argc, char** argv, const std::map<std::string, int>& arity);

/** The model at \a path, or the shipped default when \a path is empty. */
pcl::sgsoft::SGSoftModel::ConstPtr
loadModelOrDefault (const std::string& path);

/** Two shapes and their dense map in both directions. */
struct MatchedShapes
{
  pcl::sgsoft::Surface source, target;
  std::vector<int> source_to_target, target_to_source; // indices into the loaded vertices
  std::vector<float> similarity;                       // cosine similarity of each source match
  double seconds_load = 0, seconds_describe = 0, seconds_match = 0;
};

/** Loads both files (meshes or point clouds), one network pass each, exact cosine matching. */
MatchedShapes
matchFiles (const std::string& source_path, const std::string& target_path, const pcl::sgsoft::SGSoftModel& model);

/** Mean geodesic error (x1, in units of sqrt(target area)) and the per-line errors of a map
 * under ground-truth files (.vts, 1-based, line k of one corresponds to line k of the other). */
std::vector<double>
groundTruthErrors (const MatchedShapes& shapes, const std::string& source_vts, const std::string& target_vts);

/** When there is no X display but xvfb-run exists, runs this program again under it (does not
 * return on success). Returns false when no display can be had. */
bool
ensureDisplay (int argc, char** argv);

} // namespace sgsoft_apps
