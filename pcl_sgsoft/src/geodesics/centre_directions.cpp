#include <pcl_sgsoft/descriptors/local_frame_descriptors.h>
#include <pcl_sgsoft/geodesics/centre_directions.h>
#include <pcl_sgsoft/mesh/surface_properties.h>

#include <Eigen/Dense>

#include <algorithm>
#include <cmath>
#include <iterator>
#include <numeric>
#include <stdexcept>
#include <string>

namespace pcl {
namespace sgsoft {
namespace {

/** Neighbouring centres a gradient at a centre is fitted over (a ring and a little more). */
constexpr int kFitNeighbours = 8;

/** Least-squares gradient fit at one centre: gradient = fit * (f(neighbours) - f(centre)),
 * as 2-vectors in a right-handed tangent basis (e1, e2, n). */
struct TangentFit
{
  std::vector<int> neighbours;
  Eigen::Matrix<double, 2, Eigen::Dynamic> fit;
};

TangentFit
tangentFit (const Surface& s, const Eigen::Vector3d& normal, const std::vector<int>& centres, const DistanceMatrix& d, int a)
{
  const int g = static_cast<int> (centres.size ());
  std::vector<int> order (static_cast<std::size_t> (g));
  std::iota (order.begin (), order.end (), 0);
  const int k = std::min (kFitNeighbours, g - 1);
  std::partial_sort (order.begin (), order.begin () + k + 1, order.end (),
                     [&] (int x, int y) { return d (a, x) < d (a, y) || (d (a, x) == d (a, y) && x < y); });
  TangentFit t;
  for (int i = 0; i <= k && static_cast<int> (t.neighbours.size ()) < k; ++i)
    if (order[static_cast<std::size_t> (i)] != a)
      t.neighbours.push_back (order[static_cast<std::size_t> (i)]);

  // Any tangent basis will do: the angles measured in it do not depend on the choice.
  Eigen::Vector3d e1 = normal.unitOrthogonal ();
  const Eigen::Vector3d e2 = normal.cross (e1);
  Eigen::Matrix<double, Eigen::Dynamic, 2> u (static_cast<Eigen::Index> (t.neighbours.size ()), 2);
  const Eigen::Vector3d pa = s.vertices.row (centres[static_cast<std::size_t> (a)]).transpose ();
  for (std::size_t i = 0; i < t.neighbours.size (); ++i)
  {
    const Eigen::Vector3d step = s.vertices.row (centres[static_cast<std::size_t> (t.neighbours[i])]).transpose () - pa;
    u.row (static_cast<Eigen::Index> (i)) << step.dot (e1), step.dot (e2);
  }
  // Ridge term relative to the spread, so that a degenerate ring gives a small gradient, not NaN.
  const Eigen::Matrix2d normal_matrix = u.transpose () * u;
  const double ridge = 1e-6 * normal_matrix.trace () + 1e-300;
  t.fit = (normal_matrix + ridge * Eigen::Matrix2d::Identity ()).ldlt ().solve (u.transpose ());
  return t;
}

Eigen::Vector2d
gradientAt (const TangentFit& t, const Eigen::VectorXd& f, int a)
{
  Eigen::VectorXd delta (static_cast<Eigen::Index> (t.neighbours.size ()));
  for (std::size_t i = 0; i < t.neighbours.size (); ++i)
    delta (static_cast<Eigen::Index> (i)) = f (t.neighbours[i]) - f (a);
  return t.fit * delta;
}

/** Distance-weighted means of each centre's (cosine, sine) over the others, each column scaled
 * to unit root mean square over the centres: the raw means are small (the sines' about 0.03 to
 * 0.12 on a human) and differ by scale. The scale is the same for a shape and its mirror image. */
DistanceMatrix
directionMeans (const DistanceMatrix& cosines, const DistanceMatrix& sines, const DistanceMatrix& d)
{
  const Eigen::Index g = d.rows ();
  const Eigen::Index scales = static_cast<Eigen::Index> (std::size (kCentreDirectionScales));
  DistanceMatrix means = DistanceMatrix::Zero (g, 2 * scales);
  for (Eigen::Index s = 0; s < scales; ++s)
    for (Eigen::Index a = 0; a < g; ++a)
    {
      double total = 0, cosine = 0, sine = 0;
      for (Eigen::Index b = 0; b < g; ++b)
      {
        if (b == a)
          continue;
        const double w = std::exp (-static_cast<double> (d (a, b)) / kCentreDirectionScales[s]);
        total += w;
        cosine += w * cosines (a, b);
        sine += w * sines (a, b);
      }
      if (total > 0)
      {
        means (a, 2 * s) = static_cast<float> (cosine / total);
        means (a, 2 * s + 1) = static_cast<float> (sine / total);
      }
    }
  for (Eigen::Index col = 0; col < means.cols (); ++col)
  {
    const double rms = std::sqrt (means.col (col).cast<double> ().squaredNorm () / static_cast<double> (g));
    if (rms > 0)
      means.col (col) /= static_cast<float> (rms);
  }
  return means;
}

void
setMeans (CentreDirections& c, const DistanceMatrix& d)
{
  c.means = directionMeans (c.cosine, c.sine, d);
  c.seen_means = directionMeans (c.cosine.transpose (), c.sine.transpose (), d);
}

} // namespace

void
CentreDirections::mirror ()
{
  sine *= -1.0f;
  for (DistanceMatrix* m : {&means, &seen_means})
    for (Eigen::Index s = 1; s < m->cols (); s += 2)
      m->col (s) *= -1.0f;
}

CentreDirections
centreDirections (const Surface& surface, const std::vector<int>& centres, const DistanceMatrix& d)
{
  const int g = static_cast<int> (centres.size ());
  if (d.rows () != g || d.cols () != g)
    throw std::invalid_argument ("centreDirections: " + std::to_string (g) + " centres but a " + std::to_string (d.rows ()) +
                                 " x " + std::to_string (d.cols ()) + " distance matrix");
  for (int c : centres)
    if (c < 0 || c >= surface.numVertices ())
      throw std::invalid_argument ("centreDirections: centre " + std::to_string (c) + " is not a vertex of the surface");
  CentreDirections out;
  out.cosine = DistanceMatrix::Zero (g, g);
  out.sine = DistanceMatrix::Zero (g, g);
  if (g < 3)
  {
    setMeans (out, d);
    return out; // no tangent fit from fewer than two neighbours
  }

  const auto normals = surface.isPointCloud () ? pointCloudNormals (surface) : vertexNormals (surface);
  const Eigen::MatrixXd distances = d.cast<double> ();
  const Eigen::VectorXd eccentricity = distances.rowwise ().mean ();

  std::vector<TangentFit> fits;
  std::vector<Eigen::Vector2d> reference (static_cast<std::size_t> (g));
  std::vector<double> reference_norm (static_cast<std::size_t> (g));
  for (int a = 0; a < g; ++a)
  {
    fits.push_back (tangentFit (surface, normals.row (centres[static_cast<std::size_t> (a)]).transpose (), centres, d, a));
    reference[static_cast<std::size_t> (a)] = gradientAt (fits.back (), eccentricity, a);
    reference_norm[static_cast<std::size_t> (a)] = reference[static_cast<std::size_t> (a)].norm ();
  }
  std::vector<double> sorted = reference_norm;
  std::nth_element (sorted.begin (), sorted.begin () + g / 2, sorted.end ());
  const double median = std::max (sorted[static_cast<std::size_t> (g / 2)], 1e-300);

  for (int a = 0; a < g; ++a)
  {
    const Eigen::Vector2d r = reference[static_cast<std::size_t> (a)];
    const double rn = reference_norm[static_cast<std::size_t> (a)];
    if (!(rn > 0.0))
      continue;
    const double reliability = rn / (rn + median);
    for (int b = 0; b < g; ++b)
    {
      if (b == a)
        continue;
      const Eigen::Vector2d towards = -gradientAt (fits[static_cast<std::size_t> (a)], distances.col (b), a);
      const double tn = towards.norm ();
      if (!(tn > 0.0))
        continue;
      out.cosine (a, b) = static_cast<float> (reliability * r.dot (towards) / (rn * tn));
      out.sine (a, b) = static_cast<float> (reliability * (r.x () * towards.y () - r.y () * towards.x ()) / (rn * tn));
    }
  }
  setMeans (out, d);
  return out;
}

} // namespace sgsoft
} // namespace pcl
