#include <pcl_sgsoft/descriptors/local_frame_descriptors.h>
#include <pcl_sgsoft/mesh/pcl_conversions.h>
#include <pcl_sgsoft/mesh/surface_properties.h>

#include <pcl/kdtree/kdtree_flann.h>

#include <Eigen/Eigenvalues>

#include "local_frame_work.h"
#include "../parallel_for.h"

#include <atomic>

#include <algorithm>
#include <numeric>
#include <queue>
#include <cmath>

namespace pcl {
namespace sgsoft {
namespace {

using RowMatrix3 = Eigen::Matrix<double, Eigen::Dynamic, 3, Eigen::RowMajor>;

/** PCA normals for a cloud, oriented consistently by propagation (Hoppe et al. 1992): a
 * minimum spanning tree over the k-NN graph weighted by 1 - |n_i . n_j| carries one
 * orientation over each piece, and each piece then takes the sign for which its normals point
 * away from the centroid on the whole (the sum of n . (p - centroid) is positive: outward for a
 * closed surface, and towards the sensor for a one-sided scan of a body). Flipping each normal
 * away from the centroid instead fails wherever the outward direction faces the body's axis
 * (inner thighs, the insides of bent arms); orienting a piece by its point farthest from the
 * centroid alone fails on one-sided scans, where that point's normal (a foot's, seen from the
 * front) is nearly at right angles to the direction away from the centroid. */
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
  std::vector<int> piece;
  while (oriented < count)
  {
    // Each piece is seeded at its point farthest from the centroid; its sign is settled below.
    int seed = -1;
    double far = -1;
    for (int i = 0; i < count; ++i)
      if (!done[static_cast<std::size_t> (i)] && (s.vertices.row (i) - centroid).squaredNorm () > far)
      {
        far = (s.vertices.row (i) - centroid).squaredNorm ();
        seed = i;
      }
    piece.clear ();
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
      piece.push_back (to);
      ++oriented;
      for (auto j : neighbours[static_cast<std::size_t> (to)])
        if (!done[static_cast<std::size_t> (j)])
          queue.push ({1.0 - std::abs (n.row (to).dot (n.row (j))), {to, j}});
    }
    double outward = 0;
    for (int i : piece)
      outward += n.row (i).dot (s.vertices.row (i) - centroid);
    if (outward < 0)
      for (int i : piece)
        n.row (i) *= -1.0;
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

/** Weighted power sums of a neighbourhood's offsets v (from the centre vertex): sum w, sum w v,
 * sum w v v^T and sum w v (x) v (x) v. Every value of a radius is a contraction of these with the
 * frame's axes, so one pass over the neighbours gives the frame and all its moments. */
struct OffsetMoments
{
  double weight = 0;
  int count = 0;
  Eigen::Vector3d first = Eigen::Vector3d::Zero ();
  Eigen::Matrix3d second = Eigen::Matrix3d::Zero ();
  double third[3][3][3] = {};

  void
  add (const Eigen::Vector3d& v, double w)
  {
    weight += w;
    ++count;
    first += w * v;
    second.noalias () += (w * v) * v.transpose ();
    // Only the 10 distinct entries i <= j <= k are summed; symmetrise() fills in the rest.
    for (int i = 0; i < 3; ++i)
      for (int j = i; j < 3; ++j)
      {
        const double wij = w * v[i] * v[j];
        for (int k = j; k < 3; ++k)
          third[i][j][k] += wij * v[k];
      }
  }

  void
  add (const OffsetMoments& o)
  {
    weight += o.weight;
    count += o.count;
    first += o.first;
    second += o.second;
    for (int i = 0; i < 3; ++i)
      for (int j = i; j < 3; ++j)
        for (int k = j; k < 3; ++k)
          third[i][j][k] += o.third[i][j][k];
  }

  /** The full symmetric third-order tensor from its distinct entries. */
  void
  symmetrise ()
  {
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j)
        for (int k = 0; k < 3; ++k)
        {
          int s[3] = {i, j, k};
          std::sort (s, s + 3);
          third[i][j][k] = third[s[0]][s[1]][s[2]];
        }
  }

  double
  contract (const Eigen::Vector3d& a, const Eigen::Vector3d& b, const Eigen::Vector3d& c) const
  {
    double sum = 0;
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j)
        for (int k = 0; k < 3; ++k)
          sum += third[i][j][k] * a[i] * b[j] * c[k];
    return sum;
  }
};

/** The kLocalFrameValuesPerRadius moments, into \a f, of a neighbourhood of radius \a radius
 * whose (symmetrised) power sums are \a s, in its right-handed frame (x, y, n): x is the dominant
 * tangent direction, signed so that the third moment along it is positive. Offsets are taken
 * in units of the radius, so every value is scale-free; the weights are normalised to sum 1. */
void
frameMoments (const OffsetMoments& s, double radius, const Eigen::Vector3d& n, float* f)
{
  const double r1 = 1.0 / (radius * s.weight), r2 = r1 / radius, r3 = r2 / radius;
  const Eigen::Matrix3d tangent = Eigen::Matrix3d::Identity () - n * n.transpose ();
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> es (tangent * s.second * tangent);
  Eigen::Vector3d x = es.eigenvectors ().col (2);
  x = (x - x.dot (n) * n).normalized ();
  if (s.contract (x, x, x) < 0)
    x = -x;
  const Eigen::Vector3d y = n.cross (x);
  const auto second = [&] (const Eigen::Vector3d& a, const Eigen::Vector3d& b) { return r2 * a.dot (s.second * b); };
  const auto third = [&] (const Eigen::Vector3d& a, const Eigen::Vector3d& b, const Eigen::Vector3d& c) {
    return r3 * s.contract (a, b, c);
  };
  const double m[kLocalFrameValuesPerRadius] = {
      r1 * s.first.dot (n), // height: curvature sign and size
      second (x, x),        // spread along x
      second (y, y),        // spread along y
      second (n, n),
      second (x, n),        // bending along x
      third (x, x, x),      // asymmetry along x (>= 0 by the sign rule)
      second (y, n),        // odd in y: changes sign under reflection (kLocalFrameOddMoments)
      second (x, y),        // odd in y
      third (x, y, n),      // odd in y
      third (y, y, n),
      third (x, x, n),
      third (y, y, y)};     // odd in y
  for (int k = 0; k < kLocalFrameValuesPerRadius; ++k)
    f[k] = static_cast<float> (m[k]);
}

} // namespace

struct LocalFrameWork::Impl
{
  Impl (const Surface& s, const LocalFrameOptions& options)
    : surface (s), cloud (toPointCloud (s)), radii (static_cast<int> (options.radii.size ())),
      out (DescriptorMatrix::Zero (s.numVertices (), localFrameDescriptorSize (options)))
  {
    const int n = s.numVertices ();
    tree.setInputCloud (cloud);
    normals = s.isPointCloud () ? cloudNormals (s, tree, *cloud) : vertexNormals (s);
    const double scale = surfaceScale (s);
    // Each neighbour stands for its share of the surface, so the moments approximate surface
    // integrals and do not depend on how densely (or unevenly) the surface is sampled.
    share = s.isPointCloud () || !options.area_weighted ? Eigen::VectorXd::Ones (n) : vertexAreas (s);
    // Radii from the smallest: each neighbour is summed into the shell of the smallest radius that
    // holds it, and a radius's sums are those of its shell and every smaller one.
    by_size.resize (static_cast<std::size_t> (radii));
    std::iota (by_size.begin (), by_size.end (), 0);
    std::sort (by_size.begin (), by_size.end (), [&] (int a, int b) { return options.radii[a] < options.radii[b]; });
    for (int r : by_size)
      squared_radius.push_back (options.radii[r] * scale * options.radii[r] * scale);
    tree.setSortedResults (false);
  }

  void
  vertices (long begin, long end)
  {
    pcl::Indices idx;
    std::vector<float> sq;
    std::vector<OffsetMoments> shells (static_cast<std::size_t> (radii));
    for (long i = begin; i < end; ++i)
    {
      const Eigen::Vector3d nz = normals.row (i).transpose ();
      if (nz.squaredNorm () == 0)
        continue;
      tree.radiusSearch ((*cloud)[static_cast<std::size_t> (i)], std::sqrt (squared_radius.back ()), idx, sq);
      const Eigen::Vector3d p = surface.vertices.row (i).transpose ();
      std::fill (shells.begin (), shells.end (), OffsetMoments ());
      for (std::size_t j = 0; j < idx.size (); ++j)
      {
        if (idx[j] == i)
          continue;
        int shell = 0;
        while (shell < radii && sq[j] > squared_radius[static_cast<std::size_t> (shell)])
          ++shell;
        if (shell < radii)
          shells[static_cast<std::size_t> (shell)].add (surface.vertices.row (idx[j]).transpose () - p, share[idx[j]]);
      }
      OffsetMoments within;
      for (int k = 0; k < radii; ++k)
      {
        within.add (shells[static_cast<std::size_t> (k)]);
        if (within.count < 3 || !(within.weight > 0))
          continue;
        OffsetMoments full = within;
        full.symmetrise ();
        const int r = by_size[static_cast<std::size_t> (k)];
        frameMoments (full, std::sqrt (squared_radius[static_cast<std::size_t> (k)]), nz,
                      out.row (i).data () + kLocalFrameValuesPerRadius * r);
      }
    }
  }

  static constexpr long kBlock = 256;
  const Surface& surface;
  pcl::PointCloud<pcl::PointXYZ>::Ptr cloud;
  pcl::KdTreeFLANN<pcl::PointXYZ> tree;
  RowMatrix3 normals;
  Eigen::VectorXd share;
  int radii;
  std::vector<int> by_size;
  std::vector<double> squared_radius;
  DescriptorMatrix out;
  std::atomic<long> next_block{0};
};

LocalFrameWork::LocalFrameWork (const Surface& surface, const LocalFrameOptions& options)
  : impl_ (std::make_unique<Impl> (surface, options))
{
}

LocalFrameWork::~LocalFrameWork () = default;

void
LocalFrameWork::work ()
{
  if (impl_->radii == 0)
    return;
  const long n = impl_->surface.numVertices ();
  for (long b = impl_->next_block++; b * Impl::kBlock < n; b = impl_->next_block++)
    impl_->vertices (b * Impl::kBlock, std::min (n, (b + 1) * Impl::kBlock));
}

DescriptorMatrix
LocalFrameWork::take ()
{
  return std::move (impl_->out);
}

DescriptorMatrix
localFrameDescriptors (const Surface& surface, const LocalFrameOptions& options)
{
  LocalFrameWork work (surface, options);
  const long blocks = (surface.numVertices () + 255) / 256;
  parallelChunks (blocks, [&] (long, long) { work.work (); }, 1); // each thread takes blocks until none is left
  return work.take ();
}

} // namespace sgsoft
} // namespace pcl
