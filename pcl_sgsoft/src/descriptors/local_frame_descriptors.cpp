#include <pcl_sgsoft/descriptors/local_frame_descriptors.h>
#include <pcl_sgsoft/mesh/pcl_conversions.h>
#include <pcl_sgsoft/mesh/surface_properties.h>

#include <pcl/kdtree/kdtree_flann.h>

#include <Eigen/Eigenvalues>

#include <algorithm>
#include <cmath>

namespace pcl {
namespace sgsoft {
namespace {

using RowMatrix3 = Eigen::Matrix<double, Eigen::Dynamic, 3, Eigen::RowMajor>;

/** PCA normals for a cloud, flipped to point away from the centroid (a heuristic for closed shapes). */
RowMatrix3
cloudNormals (const Surface& s, pcl::KdTreeFLANN<pcl::PointXYZ>& tree, const pcl::PointCloud<pcl::PointXYZ>& cloud)
{
  RowMatrix3 n (s.numVertices (), 3);
  const Eigen::RowVector3d centroid = s.vertices.colwise ().mean ();
  pcl::Indices idx;
  std::vector<float> sq;
  for (int i = 0; i < s.numVertices (); ++i)
  {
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
    Eigen::Vector3d normal = es.eigenvectors ().col (0);
    if (normal.dot ((s.vertices.row (i) - centroid).transpose ()) < 0)
      normal = -normal;
    n.row (i) = normal.transpose ();
  }
  return n;
}

} // namespace

int
localFrameDescriptorSize (const LocalFrameOptions& options)
{
  return kLocalFrameValuesPerRadius * static_cast<int> (options.radii.size ());
}

DescriptorMatrix
localFrameDescriptors (const Surface& surface, const LocalFrameOptions& options)
{
  const int n = surface.numVertices ();
  auto cloud = toPointCloud (surface);
  pcl::KdTreeFLANN<pcl::PointXYZ> tree;
  tree.setInputCloud (cloud);
  const RowMatrix3 normals = surface.isPointCloud () ? cloudNormals (surface, tree, *cloud) : vertexNormals (surface);
  const double scale = surfaceScale (surface);

  DescriptorMatrix out (n, localFrameDescriptorSize (options));
  out.setZero ();
  // One search at the largest radius per vertex; smaller radii take prefixes of its sorted result.
  double largest = 0;
  for (double r : options.radii)
    largest = std::max (largest, r * scale);
  pcl::Indices idx;
  std::vector<float> sq;
  std::vector<Eigen::Vector3d> d;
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
      for (std::size_t j = 0; j < idx.size () && sq[j] <= radius * radius; ++j)
        if (idx[j] != i)
          d.push_back ((surface.vertices.row (idx[j]).transpose () - p) / radius);
      if (d.size () < 3)
        continue;
      float* f = out.row (i).data () + kLocalFrameValuesPerRadius * r;
      // Dominant tangent direction.
      Eigen::Matrix3d cov = Eigen::Matrix3d::Zero ();
      for (const auto& v : d)
      {
        const Eigen::Vector3d t = v - v.dot (nz) * nz;
        cov += t * t.transpose ();
      }
      Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> es (cov);
      Eigen::Vector3d x = es.eigenvectors ().col (2);
      x = (x - x.dot (nz) * nz).normalized ();
      double third = 0;
      for (const auto& v : d)
        third += std::pow (v.dot (x), 3);
      if (third < 0)
        x = -x;
      const Eigen::Vector3d y = nz.cross (x); // right-handed: (x, y, n)
      double m[kLocalFrameValuesPerRadius] = {0};
      for (const auto& v : d)
      {
        const double a = v.dot (x), b = v.dot (y), c = v.dot (nz);
        m[0] += c;         // height: curvature sign and size
        m[1] += a * a;     // spread along x
        m[2] += b * b;     // spread along y
        m[3] += c * c;
        m[4] += a * c;     // bending along x
        m[5] += a * a * a; // asymmetry along x (>= 0 by the sign rule)
        m[6] += b * c;     // odd in y: changes sign under reflection
        m[7] += a * b;     // odd in y
        m[8] += a * b * c; // odd in y
        m[9] += b * b * c;
        m[10] += a * a * c;
        m[11] += b * b * b; // odd in y
      }
      for (int k = 0; k < kLocalFrameValuesPerRadius; ++k)
        f[k] = static_cast<float> (m[k] / static_cast<double> (d.size ()));
    }
  }
  return out;
}

} // namespace sgsoft
} // namespace pcl
