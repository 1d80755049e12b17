// Bare point clouds: areas, Laplacian, oriented normals, bridged graph geodesics, network inputs.
#include "support/test_shapes.h"

#include <pcl_sgsoft/descriptors/local_frame_descriptors.h>
#include <pcl_sgsoft/descriptors/spectral_descriptors.h>
#include <pcl_sgsoft/geodesics/geodesic_solver.h>
#include <pcl_sgsoft/geodesics/graph_geodesics.h>
#include <pcl_sgsoft/mesh/local_triangulation.h>
#include <pcl_sgsoft/mesh/surface_error.h>
#include <pcl_sgsoft/mesh/surface_properties.h>
#include <pcl_sgsoft/model/shape_inputs.h>
#include <pcl_sgsoft/synth/human_generator.h>
#include <pcl_sgsoft/synth/virtual_scanner.h>

#include <gtest/gtest.h>

#include <cmath>
#include <random>

using namespace pcl::sgsoft;

namespace {

Surface
withoutFaces (Surface s)
{
  s.faces.resize (0, 3);
  return s;
}

/** Random points on a torus (radii 2 and 0.7) and their outward normals. */
Surface
torusCloud (int n, Eigen::Matrix<double, Eigen::Dynamic, 3, Eigen::RowMajor>& normals)
{
  std::mt19937_64 rng (9);
  std::uniform_real_distribution<double> u (0.0, 2.0 * M_PI);
  Surface s;
  s.origin = "torus";
  s.vertices.resize (n, 3);
  normals.resize (n, 3);
  for (int i = 0; i < n; ++i)
  {
    const double a = u (rng), b = u (rng);
    const Eigen::RowVector3d centre (2.0 * std::cos (a), 2.0 * std::sin (a), 0.0);
    const Eigen::RowVector3d out (std::cos (b) * std::cos (a), std::cos (b) * std::sin (a), std::sin (b));
    s.vertices.row (i) = centre + 0.7 * out;
    normals.row (i) = out;
  }
  return s;
}

} // namespace

TEST (LocalTriangulation, AreaOfASphereCloud)
{
  const Surface cloud = withoutFaces (sgsoft_test::makeSphere (3000, 2.0));
  const Surface soup = localTriangulation (cloud);
  EXPECT_GT (soup.numFaces (), 2 * cloud.numVertices ());
  EXPECT_NEAR (totalArea (soup) / kLocalTriangulationMultiplicity, 4.0 * M_PI * 4.0, 0.03 * 16.0 * M_PI);
  EXPECT_NEAR (surfaceScale (cloud), std::sqrt (16.0 * M_PI), 0.02 * std::sqrt (16.0 * M_PI));
  EXPECT_THROW (localTriangulation (withoutFaces (sgsoft_test::makeSphere (8))), SurfaceError);
}

TEST (LocalTriangulation, CoincidentPointsMakeNoDegenerateTriangles)
{
  // A cloud with repeated points (repeated scan returns): every triangle bounds area, the
  // Laplacian is finite and its eigenpairs can be had (a zero-area triangle made them fail).
  Surface cloud = withoutFaces (sgsoft_test::makeSphere (1500, 2.0));
  const Eigen::Index n = cloud.vertices.rows ();
  cloud.vertices.conservativeResize (n + 3, 3);
  for (Eigen::Index r = 0; r < 3; ++r)
    cloud.vertices.row (n + r) = cloud.vertices.row (100 * r);
  const Surface soup = localTriangulation (cloud);
  EXPECT_GT (faceAreas (soup).minCoeff (), 0.0);
  EXPECT_NEAR (totalArea (soup) / kLocalTriangulationMultiplicity, 4.0 * M_PI * 4.0, 0.03 * 16.0 * M_PI);
  const Eigenpairs e = unitAreaEigenpairs (cloud, 9);
  EXPECT_NEAR (e.values[0], 0.0, 1e-6);
  EXPECT_NEAR (e.values[1], 8.0 * M_PI, 0.1 * 8.0 * M_PI);
}

TEST (PointCloudLaplacian, SphereSpectrumMatchesSphericalHarmonics)
{
  // Unit area: lambda_l = 4 pi l (l + 1), multiplicity 2l + 1 (as for the mesh, within 10%).
  const Eigenpairs e = unitAreaEigenpairs (withoutFaces (sgsoft_test::makeSphere (3000)), 9);
  EXPECT_NEAR (e.values[0], 0.0, 1e-6);
  for (int k = 1; k <= 3; ++k)
    EXPECT_NEAR (e.values[k], 8.0 * M_PI, 0.1 * 8.0 * M_PI);
  for (int k = 4; k <= 8; ++k)
    EXPECT_NEAR (e.values[k], 24.0 * M_PI, 0.1 * 24.0 * M_PI);
}

TEST (PointCloudNormals, OrientedOutwardEvenWhereTheCentroidRuleFails)
{
  // On a torus the inner ring's outward normals point at the centroid.
  Eigen::Matrix<double, Eigen::Dynamic, 3, Eigen::RowMajor> truth;
  const Surface cloud = torusCloud (6000, truth);
  const auto n = pointCloudNormals (cloud);
  int agree = 0, inner = 0;
  for (int i = 0; i < cloud.numVertices (); ++i)
  {
    agree += n.row (i).dot (truth.row (i)) > 0.5;
    inner += cloud.vertices.row (i).head<2> ().norm () < 2.0;
  }
  EXPECT_GT (inner, 1000);
  EXPECT_GE (agree, 0.99 * cloud.numVertices ());
}

TEST (PointCloudNormals, AOneSidedScanOfABodyFacesTheSensor)
{
  // A single view sees an open sheet: its outward normals face the sensor, whatever the heading.
  const auto assets = std::make_shared<const MakeHumanAssets> (SGSOFT_TEST_MAKEHUMAN_DIR);
  const HumanGenerator generator (assets);
  std::mt19937_64 rng (5);
  const Surface body = generator.generate (HumanGenerator::randomShape (rng), HumanGenerator::randomPose (rng));
  const auto truth = vertexNormals (body);
  for (const double heading : {0.0, 0.9, M_PI / 2, 2.4, M_PI, 4.2})
  {
    VirtualScanOptions o;
    o.direction = Eigen::Vector3d (std::sin (heading), -0.2, -std::cos (heading));
    const VirtualScan scan = virtualScan (body, o);
    const auto n = pointCloudNormals (scan.surface);
    int agree = 0;
    for (int i = 0; i < scan.surface.numVertices (); ++i)
      agree += n.row (i).dot (truth.row (scan.source_vertex[static_cast<std::size_t> (i)])) > 0;
    // Front and back views agree at 99%; a side view, where an arm lies against the torso, at
    // 79% (orienting each piece by its point farthest from the centroid agreed at 0.4-9%).
    EXPECT_GE (agree, 0.75 * scan.surface.numVertices ()) << "heading " << heading;
  }
}

TEST (GraphGeodesics, BridgedPiecesAreReachable)
{
  Surface cloud = withoutFaces (sgsoft_test::makeGrid (5, 10, 0.1));
  cloud.vertices.bottomRows (25).rowwise () += Eigen::RowVector3d (3.0, 0.0, 0.0);
  EXPECT_THROW (GraphGeodesics (cloud, 3), SurfaceError);
  const GraphGeodesics bridged (cloud, 3, true);
  const Eigen::VectorXd d = bridged.distancesFrom (0);
  EXPECT_TRUE (d.allFinite ());
  EXPECT_GT (d.maxCoeff (), 2.6) << "crossing the gap costs at least its width";
  EXPECT_TRUE (makeGeodesicSolver (cloud)->distancesFrom (0).allFinite ()) << "clouds get bridged solvers";
}

TEST (PointCloudInputs, InvariantToRigidMotionAndScale)
{
  ShapeInputOptions o;
  o.centres = 32;
  o.group_size = 16;
  o.spectral.eigenpairs = 16;
  const Surface cloud = withoutFaces (sgsoft_test::makeBumpyShape (1500));
  const ShapeInputs a = computeShapeInputs (cloud, o);
  const ShapeInputs b = computeShapeInputs (sgsoft_test::rigidlyMoved (cloud, 3.0), o);
  ASSERT_TRUE (a.features.allFinite ());
  EXPECT_EQ (a.features.rows (), cloud.numVertices ());
  EXPECT_LT ((a.features - b.features).norm () / a.features.norm (), 1e-3);
  EXPECT_EQ (a.centres, b.centres);
}
