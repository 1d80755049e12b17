// Command lines of the apps: CLI11 parses them and generates --help; this runs an app's body
// with the project's exit codes and one-line errors.
#pragma once

#include "described_files.h"

#include <pcl_sgsoft/mesh/surface_validation.h>
#include <pcl_sgsoft/registration/dense_map.h>

#include <CLI/CLI.hpp>

#include <functional>
#include <string>
#include <vector>

namespace sgsoft_apps {

/** Parses \a argv with \a app, then runs \a body. Exit codes: 0 on success and for --help (the
 * generated help on stdout); 2 for a usage error (one line naming it, and a pointer to --help);
 * 1 when \a body throws (one line, "APP: what"). */
int
runApp (CLI::App& app, int argc, char** argv, const std::function<void ()>& body);

/** What the matching apps share: --raw, --zoomout F L S, --[no-]left-right, --min-orientation S, --[no-]consistency, --largest-component,
 * --max-vertices N, --working-resolution N. */
struct MapFlags
{
  bool raw = false;
  bool left_right = true; ///< on by default: it changes only maps that reverse orientation (docs/BENCHMARKS.md)
  double min_orientation = pcl::sgsoft::DenseMapOptions ().min_orientation;
  bool consistency = pcl::sgsoft::ConsistencyOptions ().enabled; ///< the anchor check (map_consistency.h)
  std::vector<int> zoomout; ///< first, last, step; empty = the defaults
  bool largest_component = false;
  std::size_t max_vertices = pcl::sgsoft::kDefaultMaxVertices;
  int working_resolution = pcl::sgsoft::WorkingResolutionOptions ().vertices;
  std::string second_model; ///< --second-model (addSecondModelOption); empty: one model
};

/** Adds the MapFlags options to \a app, in an option group of their own. */
void
addMapOptions (CLI::App& app, MapFlags& flags);

/** Adds --second-model FILE (MapFlags::second_model), for the apps that match two shape files
 * (matchFilesAsAsked()). */
void
addSecondModelOption (CLI::App& app, MapFlags& flags);

/** Adds only the loading options of MapFlags (--largest-component, --max-vertices, --working-resolution). */
void
addLoadOptions (CLI::App& app, MapFlags& flags);

/** The dense-map options \a flags ask for. */
pcl::sgsoft::DenseMapOptions
mapOptions (const MapFlags& flags);

/** ZoomOutOptions' default basis sizes as --zoomout takes them ("first last step"), for help texts. */
std::string
zoomOutDefaults ();

/** How the matching apps load shapes: several connected components are matched as a whole
 * (the largest described, the rest through their nearest vertices, with a note), or with
 * --largest-component only the largest is kept; files claiming more than --max-vertices are refused;
 * shapes above --working-resolution are described through a proxy. */
ShapeLoadOptions
loadOptions (const MapFlags& flags);

} // namespace sgsoft_apps
