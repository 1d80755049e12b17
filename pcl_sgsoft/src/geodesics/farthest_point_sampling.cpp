#include <pcl_sgsoft/geodesics/farthest_point_sampling.h>

#include <stdexcept>
#include <string>

namespace pcl {
namespace sgsoft {

FarthestPointSamples
farthestPointSampling (const GeodesicSolver& solver, int count, int seed_vertex)
{
  const int n = solver.numVertices ();
  if (count < 1 || count > n)
    throw std::invalid_argument ("farthestPointSampling: asked for " + std::to_string (count) +
                                 " centres on a surface of " + std::to_string (n) + " vertices");
  FarthestPointSamples out;
  out.distances.resize (count, n);
  Eigen::Index first;
  solver.distancesFrom (seed_vertex).maxCoeff (&first);
  int next = static_cast<int> (first);
  Eigen::VectorXd nearest;
  for (int g = 0; g < count; ++g)
  {
    out.centres.push_back (next);
    const Eigen::VectorXd d = solver.distancesFrom (next);
    out.distances.row (g) = d.cast<float> ().transpose ();
    nearest = g == 0 ? d : nearest.cwiseMin (d);
    nearest[next] = 0.0; // the heat method leaves a tiny positive value at the source itself
    Eigen::Index far;
    out.coverage_radius = nearest.maxCoeff (&far);
    next = static_cast<int> (far);
  }
  return out;
}

} // namespace sgsoft
} // namespace pcl
