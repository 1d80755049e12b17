#include <pcl_sgsoft/descriptors/local_frame_descriptors.h>
#include <pcl_sgsoft/mesh/pcl_conversions.h>
#include <pcl_sgsoft/mesh/surface_properties.h>

#include <pcl/kdtree/kdtree_flann.h>

#include <Eigen/Eigenvalues>

#include <algorithm>
#include <queue>
#include <cmath>

namespace pcl {
namespace sgsoft {
namespace {

using RowMatrix3 = Eigen::Matrix<double, Eigen::Dynamic, 3, Eigen::RowMajor>;

/** PCA normals for a cloud, oriented consistently by propagation (Hoppe et al. 1992): a
 * minimum spanning tree over the k-NN graph weighted by 1 - |n_i . n_j| carries the
 * orientation from the point farthest from the centroid, whose normal is made to point
 * outward. Flipping each normal away from the centroid instead fails wherever the outward
 * direction faces the body's axis (inner thighs, the insides of bent arms). */
RowMatrix3
cloudNormals (const Surface& s, pcl::KdTreeFLANN<pcl::PointXYZ>& tree, const pcl::PointCloud<pcl::PointXYZ>& cloud)
{
  const int count = s.numVertices ();
  RowMatrix3 n (count, 3);
  const Eigen::RowVector3d centroid = s.vertices.colwise ().mean ();
  std::vector<pcl::Indices> neighbours (static_cast<std::size_t> (count));
  std::vector<float> sq;
  for (int i = 0; i < count; ++i)
  {
    pcl::Indices& idx = neighbours[static_cast<std::size_t> (i)];
    tree.nearestKSearch (cloud[static_cast<std::size_t> (i)], 16, idx, sq);
    Eigen::Matrix3d cov = Eigen::Matrix3d::Zero ();
    Eigen::Vector3d mean = Eigen::Vector3d::Zero ();
    for (auto j : idx)
      mean += s.vertices.row (j).transpose ();
    mean /= static_cast<double> (idx.size ());
    for (auto j : idx)
    {
      const Eigen::Vector3d d = s.vertices.row (j).transpose () - mean;
      cov += d * d.transpose ();
    }
    Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> es (cov);
    n.row (i) = es.eigenvectors ().col (0).transpose ();
  }
  std::vector<char> done (static_cast<std::size_t> (count), 0);
  using Edge = std::pair<double, std::pair<int, int>>; // (weight, (from, to))
  std::priority_queue<Edge, std::vector<Edge>, std::greater<Edge>> queue;
  int oriented = 0;
  while (oriented < count)
  {
    // Seed each piece at its point farthest from the centroid, normal pointing outward.
    int seed = -1;
    double far = -1;
    for (int i = 0; i < count; ++i)
      if (!done[static_cast<std::size_t> (i)] && (s.vertices.row (i) - centroid).squaredNorm () > far)
      {
        far = (s.vertices.row (i) - centroid).squaredNorm ();
        seed = i;
      }
    if (n.row (seed).dot (s.vertices.row (seed) - centroid) < 0)
      n.row (seed) *= -1.0;
    queue.push ({0.0, {seed, seed}});
    while (!queue.empty ())
    {
      const auto [w, edge] = queue.top ();
      queue.pop ();
      const int to = edge.second;
      if (done[static_cast<std::size_t> (to)])
        continue;
      if (n.row (to).dot (n.row (edge.first)) < 0)
        n.row (to) *= -1.0;
      done[static_cast<std::size_t> (to)] = 1;
      ++oriented;
      for (auto j : neighbours[static_cast<std::size_t> (to)])
        if (!done[static_cast<std::size_t> (j)])
          queue.push ({1.0 - std::abs (n.row (to).dot (n.row (j))), {to, j}});
    }
  }
  return n;
}

} // namespace

Eigen::Matrix<double, Eigen::Dynamic, 3, Eigen::RowMajor>
pointCloudNormals (const Surface& cloud)
{
  auto pcl_cloud = toPointCloud (cloud);
  pcl::KdTreeFLANN<pcl::PointXYZ> tree;
  tree.setInputCloud (pcl_cloud);
  return cloudNormals (cloud, tree, *pcl_cloud);
}

int
localFrameDescriptorSize (const LocalFrameOptions& options)
{
  return kLocalFrameValuesPerRadius * static_cast<int> (options.radii.size ());
}

namespace {

/** The right-handed frame (x, y, n) of a neighbourhood: x its dominant tangent direction, signed
 * so that the third moment along it is positive. \a d are the neighbours' offsets (scaled by the
 * radius), \a w their surface shares. */
Eigen::Matrix3d
localFrame (const std::vector<Eigen::Vector3d>& d, const std::vector<double>& w, const Eigen::Vector3d& nz)
{
  Eigen::Matrix3d cov = Eigen::Matrix3d::Zero ();
  for (std::size_t j = 0; j < d.size (); ++j)
  {
    const Eigen::Vector3d t = d[j] - d[j].dot (nz) * nz;
    cov += w[j] * t * t.transpose ();
  }
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> es (cov);
  Eigen::Vector3d x = es.eigenvectors ().col (2);
  x = (x - x.dot (nz) * nz).normalized ();
  double third = 0;
  for (std::size_t j = 0; j < d.size (); ++j)
    third += w[j] * std::pow (d[j].dot (x), 3);
  if (third < 0)
    x = -x;
  Eigen::Matrix3d frame;
  frame << x, nz.cross (x), nz; // right-handed: (x, y, n)
  return frame;
}

/** The kLocalFrameValuesPerRadius moments of the offsets in their local frame, into \a f. */
void
frameMoments (const std::vector<Eigen::Vector3d>& d, const std::vector<double>& w, double total,
              const Eigen::Vector3d& nz, float* f)
{
  const Eigen::Matrix3d frame = localFrame (d, w, nz);
  const Eigen::Vector3d x = frame.col (0), y = frame.col (1);
  double m[kLocalFrameValuesPerRadius] = {0};
  for (std::size_t j = 0; j < d.size (); ++j)
  {
    const Eigen::Vector3d& v = d[j];
    const double a = v.dot (x), b = v.dot (y), c = v.dot (nz);
    const double wj = w[j] / total;
    m[0] += wj * c;         // height: curvature sign and size
    m[1] += wj * a * a;     // spread along x
    m[2] += wj * b * b;     // spread along y
    m[3] += wj * c * c;
    m[4] += wj * a * c;     // bending along x
    m[5] += wj * a * a * a; // asymmetry along x (>= 0 by the sign rule)
    m[6] += wj * b * c;     // odd in y: changes sign under reflection (kLocalFrameOddMoments)
    m[7] += wj * a * b;     // odd in y
    m[8] += wj * a * b * c; // odd in y
    m[9] += wj * b * b * c;
    m[10] += wj * a * a * c;
    m[11] += wj * b * b * b; // odd in y
  }
  for (int k = 0; k < kLocalFrameValuesPerRadius; ++k)
    f[k] = static_cast<float> (m[k]);
}

} // namespace

DescriptorMatrix
localFrameDescriptors (const Surface& surface, const LocalFrameOptions& options)
{
  const int n = surface.numVertices ();
  auto cloud = toPointCloud (surface);
  pcl::KdTreeFLANN<pcl::PointXYZ> tree;
  tree.setInputCloud (cloud);
  const RowMatrix3 normals = surface.isPointCloud () ? cloudNormals (surface, tree, *cloud) : vertexNormals (surface);
  const double scale = surfaceScale (surface);
  // Each neighbour stands for its share of the surface, so the moments approximate surface
  // integrals and do not depend on how densely (or unevenly) the surface is sampled.
  const Eigen::VectorXd share =
      surface.isPointCloud () || !options.area_weighted ? Eigen::VectorXd::Ones (n) : vertexAreas (surface);

  DescriptorMatrix out (n, localFrameDescriptorSize (options));
  out.setZero ();
  // One search at the largest radius per vertex; smaller radii take prefixes of its sorted result.
  double largest = 0;
  for (double r : options.radii)
    largest = std::max (largest, r * scale);
  pcl::Indices idx;
  std::vector<float> sq;
  std::vector<Eigen::Vector3d> d;
  std::vector<double> w;
  for (int i = 0; i < n; ++i)
  {
    tree.radiusSearch ((*cloud)[static_cast<std::size_t> (i)], largest, idx, sq); // sorted by distance
    const Eigen::Vector3d p = surface.vertices.row (i).transpose ();
    const Eigen::Vector3d nz = normals.row (i).transpose ();
    if (nz.squaredNorm () == 0)
      continue;
    for (std::size_t r = 0; r < options.radii.size (); ++r)
    {
      const double radius = options.radii[r] * scale;
      // Offsets scaled by the radius, so every value is scale-free.
      d.clear ();
      w.clear ();
      double total = 0;
      for (std::size_t j = 0; j < idx.size () && sq[j] <= radius * radius; ++j)
        if (idx[j] != i)
        {
          d.push_back ((surface.vertices.row (idx[j]).transpose () - p) / radius);
          w.push_back (share[idx[j]]);
          total += share[idx[j]];
        }
      if (d.size () < 3 || !(total > 0))
        continue;
      frameMoments (d, w, total, nz, out.row (i).data () + kLocalFrameValuesPerRadius * r);
    }
  }
  return out;
}

} // namespace sgsoft
} // namespace pcl
