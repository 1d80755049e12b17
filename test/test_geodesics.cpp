// Heat-method and graph geodesics against closed-form distances.
#include "support/test_shapes.h"

#include <pcl_sgsoft/geodesics/graph_geodesics.h>
#include <pcl_sgsoft/geodesics/heat_method.h>
#include <pcl_sgsoft/mesh/cgal_conversions.h>
#include <pcl_sgsoft/mesh/surface_error.h>

#include <CGAL/Heat_method_3/Surface_mesh_geodesic_distances_3.h>

#include <gtest/gtest.h>

#include <cmath>

using namespace pcl::sgsoft;

namespace {

/** Mean of |d - exact| / exact over vertices with exact distance above \a min_distance. */
template <typename Exact> double
meanRelativeError (const Eigen::VectorXd& d, const Surface& s, Exact exact, double min_distance)
{
  double sum = 0;
  int n = 0;
  for (int i = 0; i < s.numVertices (); ++i)
  {
    const double e = exact (i);
    if (e < min_distance)
      continue;
    sum += std::abs (d[i] - e) / e;
    ++n;
  }
  return sum / n;
}

} // namespace

/** CGAL's own heat method from the same sources (the library reuses its formulas with every
 * per-surface quantity computed once). */
template <typename Mode> Eigen::VectorXd
cgalHeatDistances (const Surface& s, const std::vector<int>& sources)
{
  const CgalMesh mesh = toCgalMesh (s);
  CGAL::Heat_method_3::Surface_mesh_geodesic_distances_3<CgalMesh, Mode> cgal (mesh);
  for (int v : sources)
    cgal.add_source (CgalMesh::Vertex_index (static_cast<CgalMesh::size_type> (v)));
  auto distance = const_cast<CgalMesh&> (mesh).add_property_map<CgalMesh::Vertex_index, double> ("v:d", 0.0).first;
  cgal.estimate_geodesic_distances (distance);
  Eigen::VectorXd d (s.numVertices ());
  for (auto v : mesh.vertices ())
    d[v.idx ()] = distance[v];
  return d;
}

TEST (HeatMethod, AgreesWithCgalToRounding)
{
  // A bumpy closed shape (whose triangles the intrinsic Delaunay step flips) and an open grid
  // (border edges weigh in the time step), from one source and from two.
  for (const Surface& s : {sgsoft_test::makeBumpyShape (3000), sgsoft_test::makeGrid (30, 20, 0.05)})
    for (const std::vector<int>& sources : {std::vector<int>{7}, std::vector<int>{3, 250}})
    {
      HeatMethodOptions direct;
      direct.intrinsic_delaunay = false;
      const Eigen::VectorXd idt = HeatMethodGeodesics (s).distancesFrom (sources);
      const Eigen::VectorXd plain = HeatMethodGeodesics (s, direct).distancesFrom (sources);
      const Eigen::VectorXd cgal_idt = cgalHeatDistances<CGAL::Heat_method_3::Intrinsic_Delaunay> (s, sources);
      const Eigen::VectorXd cgal_plain = cgalHeatDistances<CGAL::Heat_method_3::Direct> (s, sources);
      EXPECT_LT ((idt - cgal_idt).cwiseAbs ().maxCoeff (), 1e-9 * cgal_idt.maxCoeff ());
      EXPECT_LT ((plain - cgal_plain).cwiseAbs ().maxCoeff (), 1e-9 * cgal_plain.maxCoeff ());
      EXPECT_GT ((idt - plain).cwiseAbs ().maxCoeff (), 1e-6 * cgal_idt.maxCoeff ()) << "the two modes should differ";
    }
}

TEST (HeatMethod, SphereMatchesGreatCircleDistances)
{
  const Surface s = sgsoft_test::makeSphere (5000);
  const HeatMethodGeodesics heat (s);
  for (int source : {0, 1234, 4321})
  {
    const Eigen::RowVector3d p = s.vertices.row (source);
    const Eigen::VectorXd d = heat.distancesFrom (source);
    const double err = meanRelativeError (
        d, s, [&] (int i) { return std::acos (std::clamp (p.dot (s.vertices.row (i)), -1.0, 1.0)); }, 0.1);
    EXPECT_LT (err, 0.02) << "source " << source;
  }
}

TEST (HeatMethod, FlatGridMatchesEuclidean)
{
  const Surface g = sgsoft_test::makeGrid (60, 60, 1.0 / 59);
  for (bool idt : {true, false})
  {
    HeatMethodOptions o;
    o.intrinsic_delaunay = idt;
    const HeatMethodGeodesics heat (g, o);
    const int source = 30 * 60 + 30;
    const Eigen::VectorXd d = heat.distancesFrom (source);
    const double err = meanRelativeError (
        d, g, [&] (int i) { return (g.vertices.row (i) - g.vertices.row (source)).norm (); }, 0.1);
    EXPECT_LT (err, 0.02) << "intrinsic Delaunay " << idt;
  }
}

TEST (HeatMethod, MultiSourceIsNearestSource)
{
  const Surface s = sgsoft_test::makeSphere (2000);
  const HeatMethodGeodesics heat (s);
  const Eigen::VectorXd a = heat.distancesFrom (10), b = heat.distancesFrom (1500);
  const Eigen::VectorXd both = heat.distancesFrom (std::vector<int>{10, 1500});
  // The heat method smooths distances near the two sources' Voronoi boundary, hence 5%.
  const Eigen::VectorXd exact = a.cwiseMin (b);
  EXPECT_LT ((both - exact).cwiseAbs ().mean () / exact.mean (), 0.05);
  const DistanceMatrix m = heat.distanceMatrix ({10, 1500});
  EXPECT_NEAR (m (1, 7), b[7], 1e-5);
}

TEST (HeatMethod, IsolatedVertexIsReachedThroughNearestVertex)
{
  Surface g = sgsoft_test::makeGrid (20, 20, 0.1);
  g.vertices.conservativeResize (g.numVertices () + 1, 3);
  g.vertices.row (g.numVertices () - 1) << 0.0, 0.0, 0.5; // 0.5 above vertex 0, in no face
  const HeatMethodGeodesics heat (g);
  const Eigen::VectorXd d = heat.distancesFrom (19); // far corner of the first row, 1.9 from vertex 0
  EXPECT_NEAR (d[g.numVertices () - 1], d[0] + 0.5, 1e-9);
}

TEST (HeatMethod, FragmentHangingOnANonManifoldVertexIsReached)
{
  // A triangle touching the grid only at vertex 0 (a bowtie): split for CGAL, it is a separate piece.
  Surface g = sgsoft_test::makeGrid (10, 10, 0.1);
  const int n = g.numVertices ();
  g.vertices.conservativeResize (n + 2, 3);
  g.vertices.row (n) << -0.1, -0.05, 0.0;
  g.vertices.row (n + 1) << -0.05, -0.1, 0.0;
  g.faces.conservativeResize (g.numFaces () + 1, 3);
  g.faces.row (g.numFaces () - 1) << 0, n + 1, n;
  const HeatMethodGeodesics heat (g);
  const Eigen::VectorXd d = heat.distancesFrom (99);
  EXPECT_TRUE (d.allFinite ());
  EXPECT_GT (d[n], d[0]);
  EXPECT_LT (d[n], d[0] + 0.15);
}

TEST (HeatMethod, RejectsPointClouds)
{
  Surface cloud = sgsoft_test::makeSphere (100);
  cloud.faces.resize (0, 3);
  EXPECT_THROW (HeatMethodGeodesics heat (cloud), SurfaceError);
}

TEST (HeatMethod, SourceOutOfRangeThrows)
{
  const HeatMethodGeodesics heat (sgsoft_test::makeGrid (5, 5));
  EXPECT_THROW (heat.distancesFrom (25), std::out_of_range);
  EXPECT_THROW (heat.distancesFrom (std::vector<int>{}), std::invalid_argument);
}

TEST (GraphGeodesics, PlaneCloudIsCloseToEuclidean)
{
  Surface cloud = sgsoft_test::makeGrid (40, 40, 1.0 / 39);
  cloud.faces.resize (0, 3);
  const GraphGeodesics graph (cloud, 8);
  const int source = 20 * 40 + 20;
  const Eigen::VectorXd d = graph.distancesFrom (source);
  const double err = meanRelativeError (
      d, cloud, [&] (int i) { return (cloud.vertices.row (i) - cloud.vertices.row (source)).norm (); }, 0.1);
  EXPECT_LT (err, 0.10) << "graph paths overestimate by their zig-zag only";
  EXPECT_GE (d.minCoeff (), 0.0);
}

TEST (GraphGeodesics, DisconnectedCloudIsRejected)
{
  // Two patches far apart: no 3-NN edge joins them.
  Surface cloud = sgsoft_test::makeGrid (5, 10, 0.1);
  cloud.faces.resize (0, 3);
  cloud.vertices.bottomRows (25).rowwise () += Eigen::RowVector3d (100, 100, 100);
  try
  {
    GraphGeodesics graph (cloud, 3);
    FAIL () << "expected an error";
  }
  catch (const SurfaceError& e)
  {
    EXPECT_NE (std::string (e.what ()).find ("disconnected"), std::string::npos) << e.what ();
  }
}

TEST (GraphGeodesics, AlongMeshEdgesFollowsTheEdgesAndLeavesOtherPiecesAtInfinity)
{
  // A unit grid: along the edges, the far corner is 4 + 4 steps away, or fewer through the
  // diagonals the triangles add, and never less than the straight line.
  const Surface grid = sgsoft_test::makeGrid (5, 5);
  const Eigen::VectorXd d = GraphGeodesics::alongMeshEdges (grid).distancesFrom (0);
  EXPECT_DOUBLE_EQ (d[1], 1.0);
  EXPECT_LE (d[24], 8.0);
  EXPECT_GE (d[24], std::sqrt (32.0) - 1e-12);

  // The same grid twice, the copies far apart: the other copy is unreachable.
  Surface two = grid;
  two.vertices.conservativeResize (50, 3);
  two.vertices.bottomRows (25) = grid.vertices.rowwise () + Eigen::RowVector3d (100, 0, 0);
  two.faces.conservativeResize (2 * grid.numFaces (), 3);
  two.faces.bottomRows (grid.numFaces ()) = grid.faces.array () + 25;
  const Eigen::VectorXd d2 = GraphGeodesics::alongMeshEdges (two).distancesFrom (0);
  EXPECT_DOUBLE_EQ (d2[24], d[24]);
  EXPECT_TRUE (std::isinf (d2[25]));
}

TEST (GeodesicSolverFactory, PicksHeatForMeshesAndGraphForClouds)
{
  Surface cloud = sgsoft_test::makeGrid (5, 5);
  cloud.faces.resize (0, 3);
  EXPECT_NE (dynamic_cast<GraphGeodesics*> (makeGeodesicSolver (cloud).get ()), nullptr);
  EXPECT_NE (dynamic_cast<HeatMethodGeodesics*> (makeGeodesicSolver (sgsoft_test::makeGrid (5, 5)).get ()), nullptr);
}
