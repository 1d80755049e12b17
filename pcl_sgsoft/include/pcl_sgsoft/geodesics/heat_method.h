/**
 * \file heat_method.h
 * \brief Surface geodesics by CGAL's heat method, factorised once per surface.
 */
#pragma once

#include <pcl_sgsoft/geodesics/geodesic_solver.h>

#include <memory>

namespace pcl {
namespace sgsoft {

/** \brief Options of the heat method. */
struct HeatMethodOptions
{
  /** \brief Solve on the intrinsic Delaunay triangulation (robust on poor
   * triangulations, as in remeshed benchmark shapes); false uses the input triangles. */
  bool intrinsic_delaunay = true;
};

/** \brief Geodesic distances with the heat method (Crane et al.) as implemented by CGAL.
 *
 * The constructor builds and factorises the Laplacian and heat operators; each
 * query is then two back-substitutions. The surface must be a validated
 * triangle mesh (see validateSurface()).
 */
class HeatMethodGeodesics : public GeodesicSolver
{
public:
  using Ptr = std::shared_ptr<HeatMethodGeodesics>;

  explicit HeatMethodGeodesics (const Surface& surface, const HeatMethodOptions& options = HeatMethodOptions ());
  ~HeatMethodGeodesics () override;

  int
  numVertices () const override;

  using GeodesicSolver::distancesFrom;
  Eigen::VectorXd
  distancesFrom (const std::vector<int>& sources) const override;

private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

} // namespace sgsoft
} // namespace pcl
