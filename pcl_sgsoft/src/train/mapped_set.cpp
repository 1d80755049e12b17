#include <pcl_sgsoft/train/mapped_set.h>

#include <pcl_sgsoft/eval/distance_cache.h>
#include <pcl_sgsoft/mesh/surface_io.h>
#include <pcl_sgsoft/mesh/surface_properties.h>
#include <pcl_sgsoft/synth/human_template.h>
#include <pcl_sgsoft/train/synthetic_set.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <set>
#include <stdexcept>

namespace fs = std::filesystem;

namespace pcl {
namespace sgsoft {

std::vector<int>
readTemplateMap (const std::string& path, int source_vertices, int target_vertices)
{
  std::ifstream in (path);
  if (!in)
    throw std::runtime_error (path + ": cannot open template map");
  std::vector<int> map;
  for (long v; in >> v;)
  {
    if (v < -1 || v >= target_vertices)
      throw std::runtime_error (path + ": line " + std::to_string (map.size () + 1) + " names vertex " + std::to_string (v) +
                                ", outside the target template's " + std::to_string (target_vertices) + " vertices");
    map.push_back (static_cast<int> (v));
  }
  if (!in.eof ())
    throw std::runtime_error (path + ": line " + std::to_string (map.size () + 1) + " is not a vertex index");
  if (static_cast<int> (map.size ()) != source_vertices)
    throw std::runtime_error (path + ": " + std::to_string (map.size ()) + " lines for a source template of " +
                              std::to_string (source_vertices) + " vertices");
  return map;
}

int
keepCycleConsistent (std::vector<int>& map, const std::vector<int>& inverse, const DistanceMatrix& source_geodesics,
                     double radius)
{
  int kept = 0;
  for (std::size_t x = 0; x < map.size (); ++x)
  {
    if (map[x] < 0)
      continue;
    const int back = inverse[static_cast<std::size_t> (map[x])];
    if (back < 0 || source_geodesics (static_cast<Eigen::Index> (x), back) > radius)
      map[x] = -1;
    else
      ++kept;
  }
  return kept;
}

double
mirrorInconsistency (const std::vector<int>& map, const std::vector<int>& source_symmetry,
                     const std::vector<int>& target_symmetry, const DistanceMatrix& target_geodesics, double target_sqrt_area)
{
  double sum = 0;
  int count = 0;
  for (std::size_t x = 0; x < map.size () && x < source_symmetry.size (); ++x)
  {
    const int mx = source_symmetry[x];
    if (map[x] < 0 || mx < 0 || mx >= static_cast<int> (map.size ()) || map[static_cast<std::size_t> (mx)] < 0)
      continue;
    const int mirrored_target = target_symmetry[static_cast<std::size_t> (map[x])];
    if (mirrored_target < 0)
      continue;
    sum += target_geodesics (map[static_cast<std::size_t> (mx)], mirrored_target);
    ++count;
  }
  if (count == 0)
    throw std::runtime_error ("mirrorInconsistency: no vertex has a known mirror on both templates");
  return sum / count / target_sqrt_area;
}

std::vector<AnchoredShape>
loadMappedSet (const MappedSetOptions& o, const ShapeInputOptions& input_options, const TrainingTemplate& tmpl)
{
  // The set's template is built with the set: make sure the set exists before reading it
  // (inputs are read, or computed, shape by shape by loadSyntheticShapesOnto()).
  const auto files = buildSyntheticSet (o.set);
  const HumanTemplate h = loadHumanTemplate (o.set.directory);
  const int source_vertices = static_cast<int> (h.body_vertex.size ());
  auto map = readTemplateMap (o.template_map, source_vertices, tmpl.surface.numVertices ());
  if (!o.inverse_map.empty ())
  {
    const auto inverse = readTemplateMap (o.inverse_map, tmpl.surface.numVertices (), source_vertices);
    const std::string template_path = (fs::path (o.set.directory) / "template.off").string ();
    const Surface source = loadSurface (template_path);
    const auto geodesics = GeodesicDistanceCache (o.cache_dir).allPairs (template_path, source);
    const int kept = keepCycleConsistent (map, inverse, *geodesics, o.cycle_radius * std::sqrt (totalArea (source)));
    std::cerr << "template map: " << kept << " of " << source_vertices << " vertices come back within "
              << o.cycle_radius << " through " << o.inverse_map << "\n";
  }
  std::set<int> hit (map.begin (), map.end ());
  hit.erase (-1);
  std::cerr << "template map " << o.template_map << ": covers " << std::fixed << std::setprecision (1)
            << 100.0 * static_cast<double> (hit.size ()) / tmpl.surface.numVertices () << "% of " << tmpl.name
            << "; mirror inconsistency x100 = " << std::setprecision (2)
            << 100.0 * mirrorInconsistency (map, h.symmetry, tmpl.symmetry, *tmpl.geodesics, tmpl.sqrt_area) << std::defaultfloat
            << "\n";
  return loadSyntheticShapesOnto (files, input_options, o.cache_dir, map);
}

} // namespace sgsoft
} // namespace pcl
