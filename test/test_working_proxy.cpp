// Working-resolution proxies (mesh/working_proxy.h) and maps lifted through them
// (registration/lifted_map.h), on generated shapes.
#include "support/test_shapes.h"

#include <pcl_sgsoft/mesh/surface_error.h>
#include <pcl_sgsoft/mesh/working_proxy.h>
#include <pcl_sgsoft/registration/lifted_map.h>

#include <gtest/gtest.h>

#include <numeric>

using namespace pcl::sgsoft;
using sgsoft_test::makeBumpyShape;
using sgsoft_test::makeGrid;

namespace {

WorkingResolutionOptions
atMost (int vertices)
{
  WorkingResolutionOptions o;
  o.vertices = vertices;
  return o;
}

/** Every original vertex has three valid anchors with non-negative weights that sum to 1, the first the largest. */
void
expectValidTracing (const WorkingProxy& proxy, int original_vertices)
{
  ASSERT_EQ (proxy.originalVertices (), original_vertices);
  ASSERT_EQ (static_cast<int> (proxy.neighbours.size ()), proxy.surface.numVertices ());
  for (int i = 0; i < original_vertices; ++i)
  {
    for (int a = 0; a < 3; ++a)
    {
      ASSERT_GE (proxy.anchors (i, a), 0);
      ASSERT_LT (proxy.anchors (i, a), proxy.surface.numVertices ());
      ASSERT_GE (proxy.weights (i, a), 0.0f);
    }
    ASSERT_NEAR (proxy.weights.row (i).sum (), 1.0f, 1e-5f);
    ASSERT_GE (proxy.weights (i, 0), proxy.weights (i, 1));
    ASSERT_GE (proxy.weights (i, 1), proxy.weights (i, 2));
  }
}

/** The largest distance from an original vertex to its blended anchor position, over the proxy's mean edge. */
double
worstTracingDistance (const Surface& original, const WorkingProxy& proxy)
{
  double edges = 0;
  long count = 0;
  for (std::size_t v = 0; v < proxy.neighbours.size (); ++v)
    for (int n : proxy.neighbours[v])
    {
      edges += (proxy.surface.vertices.row (static_cast<Eigen::Index> (v)) - proxy.surface.vertices.row (n)).norm ();
      ++count;
    }
  const double mean_edge = edges / static_cast<double> (count);
  double worst = 0;
  for (int i = 0; i < original.numVertices (); ++i)
  {
    Eigen::RowVector3d blended = Eigen::RowVector3d::Zero ();
    for (int a = 0; a < 3; ++a)
      blended += static_cast<double> (proxy.weights (i, a)) * proxy.surface.vertices.row (proxy.anchors (i, a));
    worst = std::max (worst, (blended - original.vertices.row (i)).norm () / mean_edge);
  }
  return worst;
}

/** Unit rows that tell the vertices of a bumpy shape apart: its centred position and a constant. */
DescriptorMatrix
positionDescriptors (const Surface& s)
{
  const Eigen::RowVector3d centre = s.vertices.colwise ().mean ();
  DescriptorMatrix d (s.numVertices (), 4);
  for (int i = 0; i < s.numVertices (); ++i)
  {
    d.row (i).head<3> () = (s.vertices.row (i) - centre).cast<float> ();
    d (i, 3) = 0.2f;
    d.row (i).normalize ();
  }
  return d;
}

std::vector<int>
identityMap (int n)
{
  std::vector<int> map (static_cast<std::size_t> (n));
  std::iota (map.begin (), map.end (), 0);
  return map;
}

} // namespace

TEST (WorkingProxy, ShapesAtOrBelowTheResolutionAreTheirOwnProxy)
{
  const Surface s = makeBumpyShape (1500);
  EXPECT_FALSE (needsWorkingProxy (s, atMost (s.numVertices ())));
  EXPECT_TRUE (needsWorkingProxy (s, atMost (s.numVertices () - 1)));
  EXPECT_FALSE (needsWorkingProxy (s, atMost (0))); // 0 turns proxies off
  const WorkingProxy p = buildWorkingProxy (s, atMost (s.numVertices ()));
  EXPECT_TRUE (p.identity);
  EXPECT_EQ (p.surface.numVertices (), s.numVertices ());
  expectValidTracing (p, s.numVertices ());
  for (int i = 0; i < s.numVertices (); ++i)
    ASSERT_EQ (p.anchors (i, 0), i);
}

TEST (WorkingProxy, MeshProxyHasAboutTheRequestedSizeAndTracesEveryVertexNearby)
{
  const Surface s = makeBumpyShape (20000);
  const WorkingProxy p = buildWorkingProxy (s, atMost (2000));
  EXPECT_FALSE (p.identity);
  EXPECT_FALSE (p.surface.isPointCloud ());
  EXPECT_GT (p.surface.numVertices (), 1800);
  EXPECT_LT (p.surface.numVertices (), 2200);
  expectValidTracing (p, s.numVertices ());
  // Every vertex sits on the proxy near where it is: within one proxy edge of its blended anchors.
  EXPECT_LT (worstTracingDistance (s, p), 1.0);
}

TEST (WorkingProxy, MeshWithABorderKeepsItsShape)
{
  const Surface grid = makeGrid (150, 100, 0.01);
  const WorkingProxy p = buildWorkingProxy (grid, atMost (1500));
  expectValidTracing (p, grid.numVertices ());
  EXPECT_LT (worstTracingDistance (grid, p), 1.0);
  // The corners stay corners (a border is not eaten away).
  const Eigen::RowVector3d lo = p.surface.vertices.colwise ().minCoeff (), hi = p.surface.vertices.colwise ().maxCoeff ();
  EXPECT_NEAR (lo.x (), 0.0, 0.02);
  EXPECT_NEAR (hi.x (), 1.49, 0.02);
  EXPECT_NEAR (hi.y (), 0.99, 0.02);
}

TEST (WorkingProxy, CloudProxyIsACloudOfInputPoints)
{
  Surface cloud = makeBumpyShape (30000);
  cloud.faces.resize (0, 3);
  const WorkingProxy p = buildWorkingProxy (cloud, atMost (2000));
  EXPECT_TRUE (p.surface.isPointCloud ());
  EXPECT_NEAR (p.surface.numVertices (), 2000, 2000 * 0.05);
  expectValidTracing (p, cloud.numVertices ());
  EXPECT_LT (worstTracingDistance (cloud, p), 1.0);
  // Proxy points are input points.
  const WorkingProxy self = identityProxy (cloud);
  for (int v = 0; v < p.surface.numVertices (); v += 97)
  {
    double nearest = 1e9;
    for (int i = 0; i < cloud.numVertices (); ++i)
      nearest = std::min (nearest, (cloud.vertices.row (i) - p.surface.vertices.row (v)).norm ());
    ASSERT_EQ (nearest, 0.0);
  }
  EXPECT_EQ (self.neighbours[0].size (), 8u);
}

TEST (WorkingProxy, TooSmallAResolutionIsRefused)
{
  EXPECT_THROW (buildWorkingProxy (makeBumpyShape (3000), atMost (50)), SurfaceError);
}

TEST (LiftRows, BlendsAnchorsAndRenormalises)
{
  const Surface s = makeBumpyShape (12000);
  const WorkingProxy p = buildWorkingProxy (s, atMost (1500));
  DescriptorMatrix constant (p.surface.numVertices (), 3);
  constant.rowwise () = Eigen::RowVector3f (3, 0, 4);
  const auto lifted = liftRows (p, constant, false);
  ASSERT_EQ (lifted.rows (), s.numVertices ());
  EXPECT_LT ((lifted.rowwise () - Eigen::RowVector3f (3, 0, 4)).cwiseAbs ().maxCoeff (), 1e-5f);
  const auto unit = liftRows (p, positionDescriptors (p.surface), true);
  for (int i = 0; i < unit.rows (); ++i)
    ASSERT_NEAR (unit.row (i).norm (), 1.0f, 1e-5f);
  EXPECT_THROW (liftRows (p, constant.topRows (10), false), std::invalid_argument);
}

TEST (LiftedMap, SelfMatchThroughTheProxyFindsEveryVertexItself)
{
  const Surface s = makeBumpyShape (15000);
  const WorkingProxy p = buildWorkingProxy (s, atMost (1500));
  const LiftedShape shape{&p, positionDescriptors (s), &s};
  const auto identity = identityMap (p.surface.numVertices ());
  // Coarse to fine by descriptors: each vertex's own descriptor is among its candidates.
  const auto by_descriptor = liftedMap (shape, shape, identity);
  int same = 0;
  for (int i = 0; i < s.numVertices (); ++i)
    same += by_descriptor.index[static_cast<std::size_t> (i)] == i;
  EXPECT_EQ (same, s.numVertices ());
  EXPECT_DOUBLE_EQ (liftedSearchRecall (shape, shape, by_descriptor.index, 500), 1.0);
  // By position: the blended image of a vertex lies on the proxy beside it, nearest to itself
  // or to a vertex next to it.
  const auto by_position = liftedMapByPosition (shape, shape, identity);
  int near = 0;
  double spacing = 0;
  for (int f = 0; f < s.numFaces (); ++f)
    spacing += (s.vertices.row (s.faces (f, 0)) - s.vertices.row (s.faces (f, 1))).norm ();
  spacing /= s.numFaces ();
  for (int i = 0; i < s.numVertices (); ++i)
    near += (s.vertices.row (by_position.index[static_cast<std::size_t> (i)]) - s.vertices.row (i)).norm () < 1.5 * spacing;
  EXPECT_GT (near, 0.97 * s.numVertices ());
}

TEST (LiftedMap, SmallShapeAgainstAProxiedOne)
{
  const Surface big = makeBumpyShape (15000), small = makeBumpyShape (1200);
  const WorkingProxy pb = buildWorkingProxy (big, atMost (1200)), ps = identityProxy (small);
  const LiftedShape b{&pb, positionDescriptors (big), &big}, s{&ps, positionDescriptors (small), &small};
  // The proxy-level map: exact nearest neighbours between the proxies' descriptors.
  const auto proxy_map =
      exactNearestNeighbours (positionDescriptors (pb.surface), positionDescriptors (small), DescriptorMetric::Cosine).index;
  const auto lifted = liftedMap (b, s, proxy_map);
  ASSERT_EQ (static_cast<int> (lifted.index.size ()), big.numVertices ());
  // Against exact search over every small-shape vertex, the coarse-to-fine search agrees almost always.
  EXPECT_GT (liftedSearchRecall (b, s, lifted.index, 1000), 0.95);
  EXPECT_THROW (liftedMap (b, s, std::vector<int> (3, 0)), std::invalid_argument);
  const std::vector<int> outside (static_cast<std::size_t> (pb.surface.numVertices ()), small.numVertices ());
  EXPECT_THROW (liftedMap (b, s, outside), std::invalid_argument);
  EXPECT_THROW (liftedMapByPosition (b, s, outside), std::invalid_argument);
}
