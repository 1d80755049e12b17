#include <pcl_sgsoft/geodesics/geodesic_solver.h>
#include <pcl_sgsoft/geodesics/graph_geodesics.h>
#include <pcl_sgsoft/geodesics/heat_method.h>

#include <stdexcept>
#include <string>

namespace pcl {
namespace sgsoft {

void
GeodesicSolver::checkSources (const std::vector<int>& sources) const
{
  if (sources.empty ())
    throw std::invalid_argument ("geodesic query without any source vertex");
  for (int s : sources)
    if (s < 0 || s >= numVertices ())
      throw std::out_of_range ("geodesic source vertex " + std::to_string (s) + " out of range [0, " +
                               std::to_string (numVertices ()) + ")");
}

DistanceMatrix
GeodesicSolver::distanceMatrix (const std::vector<int>& sources) const
{
  DistanceMatrix d (static_cast<Eigen::Index> (sources.size ()), numVertices ());
  for (std::size_t s = 0; s < sources.size (); ++s)
    d.row (static_cast<Eigen::Index> (s)) = distancesFrom (sources[s]).cast<float> ().transpose ();
  return d;
}

DistanceMatrix
GeodesicSolver::allPairs () const
{
  std::vector<int> all (static_cast<std::size_t> (numVertices ()));
  for (int i = 0; i < numVertices (); ++i)
    all[static_cast<std::size_t> (i)] = i;
  return distanceMatrix (all);
}

GeodesicSolver::Ptr
makeGeodesicSolver (const Surface& surface)
{
  if (surface.isPointCloud ())
    return std::make_shared<GraphGeodesics> (surface, 10, true); // scans often fall apart into pieces
  return std::make_shared<HeatMethodGeodesics> (surface);
}

} // namespace sgsoft
} // namespace pcl
