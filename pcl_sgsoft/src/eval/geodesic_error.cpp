#include <pcl_sgsoft/eval/geodesic_error.h>

#include <pcl_sgsoft/mesh/surface_properties.h>

#include <algorithm>
#include <map>
#include <numeric>
#include <stdexcept>
#include <string>

namespace pcl {
namespace sgsoft {

std::vector<double>
geodesicErrors (const DistanceMatrix& target_distances, double target_sqrt_area, const std::vector<int>& map,
                const std::vector<int>& source_gt, const std::vector<int>& target_gt)
{
  if (source_gt.size () != target_gt.size ())
    throw std::invalid_argument ("geodesicErrors: ground truths differ in length (" + std::to_string (source_gt.size ()) +
                                 " vs " + std::to_string (target_gt.size ()) + ")");
  const auto n_target = static_cast<int> (target_distances.cols ());
  std::vector<double> errors (source_gt.size ());
  for (std::size_t k = 0; k < source_gt.size (); ++k)
  {
    const int s = source_gt[k], t = target_gt[k];
    if (s < 0 || s >= static_cast<int> (map.size ()))
      throw std::out_of_range ("geodesicErrors: source ground-truth vertex " + std::to_string (s) +
                               " is outside the map of " + std::to_string (map.size ()) + " vertices");
    if (t < 0 || t >= n_target || map[static_cast<std::size_t> (s)] < 0 || map[static_cast<std::size_t> (s)] >= n_target)
      throw std::out_of_range ("geodesicErrors: target vertex out of range (target has " + std::to_string (n_target) +
                               " vertices)");
    // Distances from the true target vertex; the heat method leaves a tiny value at the source itself.
    const int p = map[static_cast<std::size_t> (s)];
    errors[k] = p == t ? 0.0 : std::max (0.0f, target_distances (t, p)) / target_sqrt_area;
  }
  return errors;
}

std::vector<double>
geodesicErrorsOnSurface (const Surface& target, const std::vector<int>& map, const std::vector<int>& source_gt,
                         const std::vector<int>& target_gt)
{
  if (source_gt.size () != target_gt.size ())
    throw std::invalid_argument ("ground truths differ in length (" + std::to_string (source_gt.size ()) + " vs " +
                                 std::to_string (target_gt.size ()) + " lines)");
  const auto solver = makeGeodesicSolver (target);
  const double scale = surfaceScale (target);
  std::map<int, Eigen::VectorXd> from;
  std::vector<double> errors (source_gt.size ());
  for (std::size_t k = 0; k < source_gt.size (); ++k)
  {
    const int s = source_gt[k], t = target_gt[k];
    if (s < 0 || s >= static_cast<int> (map.size ()) || t < 0 || t >= target.numVertices ())
      throw std::out_of_range ("ground-truth line " + std::to_string (k + 1) + " names a vertex outside the shapes");
    const int p = map[static_cast<std::size_t> (s)];
    if (p < 0 || p >= target.numVertices ())
      throw std::out_of_range ("the map sends source vertex " + std::to_string (s) + " outside the target");
    if (p == t)
      continue;
    auto it = from.find (t);
    if (it == from.end ())
      it = from.emplace (t, solver->distancesFrom (t)).first;
    errors[k] = std::max (0.0, it->second[p]) / scale;
  }
  return errors;
}

double
mean (const std::vector<double>& values)
{
  return values.empty () ? 0.0 : std::accumulate (values.begin (), values.end (), 0.0) / static_cast<double> (values.size ());
}

double
median (std::vector<double> values)
{
  if (values.empty ())
    return 0.0;
  const auto mid = values.begin () + static_cast<long> (values.size () / 2);
  std::nth_element (values.begin (), mid, values.end ());
  if (values.size () % 2 == 1)
    return *mid;
  return 0.5 * (*mid + *std::max_element (values.begin (), mid));
}

std::vector<double>
errorCurve (const std::vector<double>& errors, const std::vector<double>& thresholds)
{
  std::vector<double> sorted = errors;
  std::sort (sorted.begin (), sorted.end ());
  std::vector<double> curve;
  for (double t : thresholds)
  {
    const auto below = std::upper_bound (sorted.begin (), sorted.end (), t) - sorted.begin ();
    curve.push_back (sorted.empty () ? 0.0 : static_cast<double> (below) / static_cast<double> (sorted.size ()));
  }
  return curve;
}

std::vector<double>
defaultCurveThresholds ()
{
  std::vector<double> t;
  for (int i = 0; i <= 50; ++i)
    t.push_back (0.005 * i);
  return t;
}

} // namespace sgsoft
} // namespace pcl
