#include "heat_operators.h"

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace pcl {
namespace sgsoft {
namespace {

/** Cotangent of the angle at `at` between the edges to a and b (0 for a degenerate corner, as CGAL). */
double
cotangentAt (const Eigen::Vector3d& at, const Eigen::Vector3d& a, const Eigen::Vector3d& b)
{
  const Eigen::Vector3d u = b - at, v = a - at;
  const double length = u.cross (v).norm ();
  return length != 0.0 ? u.dot (v) / length : 0.0;
}

} // namespace

PrefactoredHeatMethod::PrefactoredHeatMethod (int vertices, const std::vector<HeatFace>& faces,
                                              double mean_edge_length)
  : vertices_ (vertices)
{
  std::vector<Eigen::Triplet<double>> cotangent, mass;
  cotangent.reserve (faces.size () * 15);
  mass.reserve (faces.size () * 3);
  faces_.reserve (faces.size ());
  for (const HeatFace& f : faces)
  {
    const int i = f.vertex[0], j = f.vertex[1], k = f.vertex[2];
    const Eigen::Vector3d &pi = f.point[0], &pj = f.point[1], &pk = f.point[2];
    const double cot_i = cotangentAt (pi, pj, pk), cot_j = cotangentAt (pj, pi, pk), cot_k = cotangentAt (pk, pi, pj);
    const auto edge = [&] (int a, int b, double w) {
      cotangent.emplace_back (a, b, -0.5 * w);
      cotangent.emplace_back (b, a, -0.5 * w);
      cotangent.emplace_back (a, a, 0.5 * w);
      cotangent.emplace_back (b, b, 0.5 * w);
    };
    edge (j, k, cot_i);
    edge (i, k, cot_j);
    edge (i, j, cot_k);
    const Eigen::Vector3d cross = (pj - pi).cross (pk - pi);
    const double twice_area = cross.norm ();
    for (int c : f.vertex)
    {
      mass.emplace_back (c, c, twice_area / 6.0);
      cotangent.emplace_back (c, c, 1e-8);
    }

    FaceOperators op;
    op.vertex = f.vertex;
    const Eigen::Vector3d normal = cross / twice_area;
    op.gradient = {normal.cross (pk - pj), normal.cross (pi - pk), normal.cross (pj - pi)};
    op.divergence = {0.5 * ((pj - pi) * cot_k + (pk - pi) * cot_j), 0.5 * ((pk - pj) * cot_i + (pi - pj) * cot_k),
                     0.5 * ((pi - pk) * cot_j + (pj - pk) * cot_i)};
    faces_.push_back (op);
  }
  Eigen::SparseMatrix<double> laplacian (vertices, vertices), lumped_mass (vertices, vertices);
  laplacian.setFromTriplets (cotangent.begin (), cotangent.end ());
  lumped_mass.setFromTriplets (mass.begin (), mass.end ());
  const double time_step = mean_edge_length * mean_edge_length;
  heat_.compute (lumped_mass + time_step * laplacian);
  poisson_.compute (laplacian);
  if (heat_.info () != Eigen::Success || poisson_.info () != Eigen::Success)
    throw std::runtime_error ("the heat method's factorisation failed");
}

Eigen::VectorXd
PrefactoredHeatMethod::distancesFrom (const std::vector<int>& sources) const
{
  Eigen::VectorXd delta = Eigen::VectorXd::Zero (vertices_);
  for (int s : sources)
    delta[s] = 1.0;
  const Eigen::VectorXd heat = heat_.solve (delta);

  Eigen::VectorXd divergence = Eigen::VectorXd::Zero (vertices_);
  for (const FaceOperators& f : faces_)
  {
    double u[3];
    for (int c = 0; c < 3; ++c)
      u[c] = std::abs (heat[f.vertex[c]]);
    // Scaled to unit size first (as CGAL does): far from the source the heat is tiny.
    const double largest = std::max ({u[0], u[1], u[2]});
    const double scale = largest > 0.0 ? 1.0 / largest : 1.0;
    Eigen::Vector3d field = scale * (u[0] * f.gradient[0] + u[1] * f.gradient[1] + u[2] * f.gradient[2]);
    field /= field.norm ();
    for (int c = 0; c < 3; ++c)
      divergence[f.vertex[c]] += field.dot (f.divergence[c]);
  }
  const Eigen::VectorXd phi = poisson_.solve (divergence);

  Eigen::VectorXd distance (vertices_);
  for (int v = 0; v < vertices_; ++v)
  {
    double nearest = std::numeric_limits<double>::max ();
    for (int s : sources)
      nearest = phi[s] == phi[v] ? 0.0 : std::min (nearest, std::abs (phi[v] - phi[s]));
    distance[v] = nearest;
  }
  return distance;
}

} // namespace sgsoft
} // namespace pcl
