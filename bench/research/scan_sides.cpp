// scan_sides MODEL DATA_DIR SRC:TGT...: what kind of error a one-view scan's map makes. For each
// FAUST_r pair, the source's one-view scan (as sgsoft_eval --partial-views 1 makes it) is matched
// by plain nearest descriptors onto the target's whole mesh. Each ground-truth scan point is then
// put in one class: right (error under 0.1 sqrt(area)), mirrored (under 0.1 from the left-right
// mirrored ground truth), other face (the matched target vertex's normal points against the right
// one's: front matched to back, or a limb turned round), or elsewhere. Printed per pair: the mean
// error (x100) and the share of each class.
#include <pcl_sgsoft/descriptors/descriptor_matching.h>
#include <pcl_sgsoft/eval/benchmark_dataset.h>
#include <pcl_sgsoft/eval/evaluation.h>
#include <pcl_sgsoft/eval/geodesic_error.h>
#include <pcl_sgsoft/mesh/surface_io.h>
#include <pcl_sgsoft/mesh/surface_properties.h>
#include <pcl_sgsoft/model/sgsoft_model.h>
#include <pcl_sgsoft/registration/map_orientation.h>
#include <pcl_sgsoft/synth/virtual_scanner.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <iomanip>
#include <iostream>
#include <numeric>
#include <random>
#include <string>
#include <vector>

using namespace pcl::sgsoft;

namespace {

/** Ground-truth pairs (scan point, target vertex) of the scanned source's vertices \a source_lines
 * against the target's \a target_lines. */
void
carryToScan (const std::vector<int>& point_of, const std::vector<int>& source_lines, const std::vector<int>& target_lines,
             std::vector<int>& scan_points, std::vector<int>& targets)
{
  for (std::size_t k = 0; k < source_lines.size () && k < target_lines.size (); ++k)
    if (point_of[static_cast<std::size_t> (source_lines[k])] >= 0)
    {
      scan_points.push_back (point_of[static_cast<std::size_t> (source_lines[k])]);
      targets.push_back (target_lines[k]);
    }
}

/** The scan's descriptors averaged over \a orders descriptions, each of the cloud with its points
 * listed in another order (the first patch centre follows the first point), then made unit length. */
DescriptorMatrix
describeInOrders (const SGSoftModel& model, const Surface& cloud, int orders)
{
  const ShapeInputOptions& options = model.config ().inputs;
  DescriptorMatrix sum = model.describe (computeShapeInputs (cloud, options));
  std::mt19937 random (17);
  for (int k = 1; k < orders; ++k)
  {
    std::vector<int> order (static_cast<std::size_t> (cloud.numVertices ()));
    std::iota (order.begin (), order.end (), 0);
    std::shuffle (order.begin (), order.end (), random);
    Surface shuffled = cloud;
    for (std::size_t i = 0; i < order.size (); ++i)
      shuffled.vertices.row (static_cast<Eigen::Index> (i)) = cloud.vertices.row (order[i]);
    const DescriptorMatrix d = model.describe (computeShapeInputs (shuffled, options));
    for (std::size_t i = 0; i < order.size (); ++i)
      sum.row (order[i]) += d.row (static_cast<Eigen::Index> (i));
  }
  sum.rowwise ().normalize ();
  return sum;
}

/** The scan matched only onto the target vertices a sensor sees from one of \a headings headings
 * round the body: the heading whose matches are most similar on average. Prints each heading's
 * error (by \a error) and mean similarity. */
template <typename Error> std::vector<int>
matchOntoVisibleSide (const DescriptorMatrix& scan_d, const DescriptorMatrix& target_d, const Surface& target,
                      int headings, const Error& error)
{
  std::vector<int> best_map;
  double best = -2;
  std::cout << "   headings";
  for (int h = 0; h < headings; ++h)
  {
    const double heading = 2 * M_PI * h / headings;
    VirtualScanOptions o;
    o.direction = Eigen::Vector3d (std::sin (heading), 0.0, -std::cos (heading));
    o.noise = 0.0;
    std::vector<int> seen = virtualScan (target, o).source_vertex;
    std::sort (seen.begin (), seen.end ());
    seen.erase (std::unique (seen.begin (), seen.end ()), seen.end ());
    DescriptorMatrix visible (static_cast<Eigen::Index> (seen.size ()), target_d.cols ());
    for (std::size_t i = 0; i < seen.size (); ++i)
      visible.row (static_cast<Eigen::Index> (i)) = target_d.row (seen[i]);
    const auto nearest = exactNearestNeighbours (scan_d, visible, DescriptorMetric::Cosine);
    std::vector<int> candidate;
    double similarity = 0;
    for (std::size_t i = 0; i < nearest.index.size (); ++i)
    {
      candidate.push_back (seen[static_cast<std::size_t> (nearest.index[i])]);
      similarity += nearest.score[i];
    }
    similarity /= static_cast<double> (nearest.index.size ());
    std::cout << " " << h * 360 / headings << ":" << error (candidate) << "/" << similarity;
    if (similarity > best)
    {
      best = similarity;
      best_map = candidate;
    }
  }
  std::cout << "\n";
  return best_map;
}

/** The map followed by the target's own left-right symmetry (each of its descriptors \a target_d
 * matched onto those of its mirror image): the alternative a mirrored map needs, whatever the scan's
 * descriptors make of handedness. Returned when it keeps orientation better than \a map. Prints
 * both orientation scores and errors (by \a error). */
template <typename Error> std::vector<int>
withTargetSymmetryIfOrientedBetter (const SGSoftModel& model, const Surface& scan, const Surface& target,
                                    const DescriptorMatrix& target_d, const std::vector<int>& map, const Error& error)
{
  const ShapeInputOptions& options = model.config ().inputs;
  ShapeInputs mirrored = computeShapeInputs (target, options);
  mirrorShapeInputs (options, mirrored);
  const std::vector<int> symmetry =
      exactNearestNeighbours (target_d, model.describe (mirrored), DescriptorMetric::Cosine).index;
  std::vector<int> alternative (map.size ());
  for (std::size_t i = 0; i < map.size (); ++i)
    alternative[i] = symmetry[static_cast<std::size_t> (map[i])];
  const double direct = mapOrientation (scan, target, map).score (), other = mapOrientation (scan, target, alternative).score ();
  std::cout << "   orientation " << direct << " / symmetric " << other << "  errors " << error (map) << " / "
            << error (alternative) << "\n";
  return other > direct ? alternative : map;
}

} // namespace

int
main (int argc, char** argv)
{
  if (argc < 4)
  {
    std::cerr << "usage: scan_sides MODEL DATA_DIR SRC:TGT... (SCAN_ORDERS=K averages K descriptions of each scan; VISIBLE_HEADINGS=H matches onto the side seen from the best of H headings; SECOND_MODEL=FILE joins a second model's descriptors; TARGET_SYMMETRY=1 tries the target's symmetry after the map)\n";
    return 1;
  }
  const auto model = SGSoftModel::load (argv[1]);
  const ShapeInputOptions& options = model->config ().inputs;
  // SECOND_MODEL=FILE: both models' descriptors joined (an ensemble of two).
  const SGSoftModel::ConstPtr second = std::getenv ("SECOND_MODEL") ? SGSoftModel::load (std::getenv ("SECOND_MODEL")) : nullptr;
  const std::string dir = std::string (argv[2]) + "/FAUST_r/vtx_5k/";
  const std::string corres = dir + "corres/";
  std::cout << std::fixed << std::setprecision (2);
  std::cout << "pair  mean  right  mirrored  other-face  elsewhere\n";
  for (int a = 3; a < argc; ++a)
  {
    const std::string arg = argv[a];
    const std::string src = arg.substr (0, arg.find (':')), tgt = arg.substr (arg.find (':') + 1);
    const Surface x = loadSurface (dir + src + ".off"), y = loadSurface (dir + tgt + ".off");
    const auto gx = readVts (corres + src + ".vts"), gy = readVts (corres + tgt + ".vts");
    const auto sx = readVts (corres + src + ".sym.vts");
    const VirtualScan scan = benchmarkScan (x, src, 1);
    std::vector<int> point_of (static_cast<std::size_t> (x.numVertices ()), -1);
    for (std::size_t i = scan.source_vertex.size (); i-- > 0;)
      point_of[static_cast<std::size_t> (scan.source_vertex[i])] = static_cast<int> (i);
    std::vector<int> points, truth, sym_points, sym_truth;
    carryToScan (point_of, gx, gy, points, truth);
    carryToScan (point_of, sx, gy, sym_points, sym_truth);

    const int orders = std::getenv ("SCAN_ORDERS") ? std::atoi (std::getenv ("SCAN_ORDERS")) : 1;
    DescriptorMatrix scan_d = describeInOrders (*model, scan.surface, std::max (1, orders));
    const DescriptorMatrix first_target_d = model->describe (computeShapeInputs (y, options));
    DescriptorMatrix target_d = first_target_d;
    if (second)
    {
      // Both models' descriptors side by side, each unit length: cosine similarity is the mean of
      // the two models' similarities.
      const auto joined = [] (const DescriptorMatrix& a, const DescriptorMatrix& b) {
        DescriptorMatrix j (a.rows (), a.cols () + b.cols ());
        j << a, b;
        return DescriptorMatrix (j / std::sqrt (2.0f));
      };
      scan_d = joined (scan_d, describeInOrders (*second, scan.surface, 1));
      target_d = joined (target_d, second->describe (computeShapeInputs (y, second->config ().inputs)));
    }
    std::vector<int> map = exactNearestNeighbours (scan_d, target_d, DescriptorMetric::Cosine).index;
    if (std::getenv ("VISIBLE_HEADINGS"))
      map = matchOntoVisibleSide (scan_d, target_d, y, std::atoi (std::getenv ("VISIBLE_HEADINGS")),
                                  [&] (const std::vector<int>& m) { return 100.0 * mean (geodesicErrorsOnSurface (y, m, points, truth)); });
    if (std::getenv ("TARGET_SYMMETRY"))
      map = withTargetSymmetryIfOrientedBetter (*model, scan.surface, y, first_target_d, map,
                                                [&] (const std::vector<int>& m) { return 100.0 * mean (geodesicErrorsOnSurface (y, m, points, truth)); });
    const std::vector<double> error = geodesicErrorsOnSurface (y, map, points, truth);
    const std::vector<double> sym_error = geodesicErrorsOnSurface (y, map, sym_points, sym_truth);
    std::vector<double> mirrored_error (scan.source_vertex.size (), 1e9);
    for (std::size_t k = 0; k < sym_points.size (); ++k)
      mirrored_error[static_cast<std::size_t> (sym_points[k])] = sym_error[k];
    const auto normals = vertexNormals (y);
    double right = 0, mirrored = 0, other_face = 0, elsewhere = 0;
    for (std::size_t k = 0; k < points.size (); ++k)
    {
      const int p = points[k];
      if (error[k] < 0.1)
        ++right;
      else if (mirrored_error[static_cast<std::size_t> (p)] < 0.1)
        ++mirrored;
      else if (normals.row (map[static_cast<std::size_t> (p)]).dot (normals.row (truth[k])) < 0.0)
        ++other_face;
      else
        ++elsewhere;
    }
    const double n = static_cast<double> (points.size ());
    std::cout << src << "->" << tgt << "  " << 100.0 * mean (error) << "  " << right / n << "  " << mirrored / n << "  "
              << other_face / n << "  " << elsewhere / n << "\n";
  }
  return 0;
}
