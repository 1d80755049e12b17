// The heat method of Crane et al. with every per-surface quantity computed once: the two
// factorisations and, per face, the vectors that turn heat values into a unit gradient and a
// unit field into vertex divergences. A query is then two back-substitutions and two passes
// over the faces. The formulas follow CGAL's Surface_mesh_geodesic_distances_3 (lumped mass,
// time step the squared mean edge length, 1e-8 on the Laplacian's diagonal per face corner,
// distance = |phi - phi(source)|), so the distances agree with CGAL's to rounding; CGAL
// assembles the divergence and its cotangents again on every query, which cost two thirds of
// the time.
#pragma once

#include <Eigen/Core>
#include <Eigen/SparseCholesky>

#include <array>
#include <vector>

namespace pcl {
namespace sgsoft {

/** One triangle as the heat method sees it: its corners' vertex indices and positions (the
 * input's, or a face's own planar layout of an intrinsic triangulation). */
struct HeatFace
{
  std::array<int, 3> vertex;
  std::array<Eigen::Vector3d, 3> point;
};

class PrefactoredHeatMethod
{
public:
  /** \param mean_edge_length gives the time step (its square), as CGAL computes it. Throws
   * std::runtime_error when a factorisation fails. */
  PrefactoredHeatMethod (int vertices, const std::vector<HeatFace>& faces, double mean_edge_length);

  int
  numVertices () const { return vertices_; }

  /** Distances from the nearest of the sources (vertex indices in [0, numVertices ())). */
  Eigen::VectorXd
  distancesFrom (const std::vector<int>& sources) const;

private:
  struct FaceOperators
  {
    std::array<int, 3> vertex;
    std::array<Eigen::Vector3d, 3> gradient;   // heat at corner c times gradient[c], summed: the gradient's direction
    std::array<Eigen::Vector3d, 3> divergence; // unit field dotted with divergence[c]: corner c's share
  };

  int vertices_ = 0;
  std::vector<FaceOperators> faces_;
  Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>> heat_;    // mass + t * cotangent Laplacian
  Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>> poisson_; // cotangent Laplacian
};

} // namespace sgsoft
} // namespace pcl
