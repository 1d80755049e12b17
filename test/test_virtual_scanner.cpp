// The virtual scanner: what one viewpoint sees of a mesh, with each return's source vertex; the
// free space its sensor saw (examples/free_space.h), and the check that scan registration chooses
// motions by (examples/scan_registration_pipeline.h).
#include "support/test_shapes.h"

#include <pcl_sgsoft/mesh/pcl_conversions.h>
#include <pcl_sgsoft/mesh/surface_properties.h>
#include <pcl_sgsoft/synth/virtual_scanner.h>

#include "../examples/scan_registration_pipeline.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <random>

using namespace pcl::sgsoft;

TEST (VirtualScanner, SeesTheNearHemisphereOfASphere)
{
  const double radius = 2.0;
  const Surface sphere = sgsoft_test::makeSphere (3000, radius);
  VirtualScanOptions o;
  o.noise = 0.0;
  o.direction = Eigen::Vector3d (0, 0, -1); // looking down from +z
  const VirtualScan scan = virtualScan (sphere, o);
  ASSERT_EQ (scan.source_vertex.size (), static_cast<std::size_t> (scan.surface.numVertices ()));
  EXPECT_TRUE (scan.surface.isPointCloud ());
  // About pi/4 of the rays that cover the silhouette's square hit the disc.
  EXPECT_NEAR (scan.surface.numVertices () / double (o.rows * o.cols), M_PI / 4, 0.02);
  const double edge = std::sqrt (totalArea (sphere) / sphere.numVertices ()) * 1.6;
  for (int i = 0; i < scan.surface.numVertices (); ++i)
  {
    const Eigen::RowVector3d p = scan.surface.vertices.row (i);
    EXPECT_NEAR (p.norm (), radius, 0.01 * radius);
    EXPECT_GT (p.z (), -0.05 * radius); // the far side is hidden
    EXPECT_LT ((sphere.vertices.row (scan.source_vertex[static_cast<std::size_t> (i)]) - p).norm (), edge);
  }
}

TEST (VirtualScanner, NoiseAndDropoutAreReproducible)
{
  const Surface sphere = sgsoft_test::makeSphere (2000);
  VirtualScanOptions o;
  o.dropout = 0.5;
  const VirtualScan a = virtualScan (sphere, o), b = virtualScan (sphere, o);
  EXPECT_EQ (a.surface.vertices, b.surface.vertices);
  o.dropout = 0.0;
  const VirtualScan full = virtualScan (sphere, o);
  EXPECT_NEAR (a.surface.numVertices () / double (full.surface.numVertices ()), 0.5, 0.03);
  // Noise runs along the rays (0.002 sqrt(area)); off the sphere it is that times the cosine
  // between ray and normal, whose mean square over the disc the rays cover is 1/2.
  double spread = 0;
  for (int i = 0; i < full.surface.numVertices (); ++i)
    spread += std::pow (full.surface.vertices.row (i).norm () - 1.0, 2);
  EXPECT_NEAR (std::sqrt (spread / full.surface.numVertices ()), 0.002 * std::sqrt (4 * M_PI) / std::sqrt (2.0), 0.0005);
}

TEST (VirtualScanner, RangeImageTrianglesJoinNeighbouringReturns)
{
  const Surface sphere = sgsoft_test::makeSphere (2000);
  VirtualScanOptions o;
  o.triangulate_depth_jump = 3.0;
  const VirtualScan scan = virtualScan (sphere, o);
  ASSERT_GT (scan.surface.numFaces (), scan.surface.numVertices ()); // about two per return
  const double spacing = 2.0 / o.cols;
  for (int f = 0; f < scan.surface.numFaces (); ++f)
    for (int c = 0; c < 3; ++c)
      EXPECT_LT ((scan.surface.vertices.row (scan.surface.faces (f, c)) - scan.surface.vertices.row (scan.surface.faces (f, (c + 1) % 3))).norm (),
                 6 * spacing);
}

TEST (VirtualScanner, ViewsAroundTheBodyAndBadInputs)
{
  const auto two = aroundTheBody (2);
  ASSERT_EQ (two.size (), 2u);
  EXPECT_NEAR (two[0].dot (two[1]), -1.0, 1e-12);
  EXPECT_NEAR (std::abs (aroundTheBody (4)[2].dot (two[0])), 0.0, 1e-12);
  Surface cloud = sgsoft_test::makeSphere (500);
  cloud.faces.resize (0, 3);
  EXPECT_THROW (virtualScan (cloud), std::invalid_argument);
  VirtualScanOptions o;
  o.direction.setZero ();
  EXPECT_THROW (virtualScan (sgsoft_test::makeSphere (500), o), std::invalid_argument);
}

TEST (VirtualScanner, TrainingScansAreReproducibleAndSeeMoreFromAllRound)
{
  const Surface sphere = sgsoft_test::makeSphere (3000);
  const auto seen = [&] (const VirtualScan& scan) {
    std::vector<char> hit (static_cast<std::size_t> (sphere.numVertices ()), 0);
    for (int v : scan.source_vertex)
    {
      EXPECT_TRUE (v >= 0 && v < sphere.numVertices ());
      hit[static_cast<std::size_t> (v)] = 1;
    }
    return std::count (hit.begin (), hit.end (), 1) / double (sphere.numVertices ());
  };
  std::mt19937_64 a (11), b (11);
  const VirtualScan one = randomTrainingScan (sphere, a), same = randomTrainingScan (sphere, b);
  EXPECT_EQ (one.surface.vertices, same.surface.vertices);
  EXPECT_EQ (one.source_vertex, same.source_vertex);
  // A single sensor sees at most half the sphere; three or four spread around it see most of it.
  TrainingScanOptions single, all_round;
  single.second_sensor = 0.0;
  all_round.all_round = 1.0;
  for (int k = 0; k < 5; ++k)
  {
    std::mt19937_64 rng (k);
    const VirtualScan front = randomTrainingScan (sphere, rng, single);
    EXPECT_LT (seen (front), 0.55);
    EXPECT_GT (front.surface.numVertices (), 1000);
    EXPECT_GT (seen (randomTrainingScan (sphere, rng, all_round)), 0.8);
  }
}

TEST (FreeSpace, AScanIsNotInItsOwnFreeSpaceButACopyMovedTowardsOrAlongItIs)
{
  const double radius = 2.0;
  const Surface sphere = sgsoft_test::makeSphere (3000, radius);
  VirtualScanOptions o;
  o.noise = 0.0;
  o.direction = Eigen::Vector3d (0, 0, -1);
  const auto scan = toPointCloud (virtualScan (sphere, o).surface);
  const scan_registration::SensorDepth view (*scan, Eigen::Vector3f (0, 0, 40), 0.08f);
  const float tolerance = 0.1f;
  const auto moved = [] (float x, float z) {
    Eigen::Matrix4f m = Eigen::Matrix4f::Identity ();
    m (0, 3) = x;
    m (2, 3) = z;
    return m;
  };
  EXPECT_LT (view.violations (*scan, moved (0, 0), tolerance), 0.01);
  // The hidden half lies behind what the sensor saw: it says nothing against a motion.
  pcl::PointCloud<pcl::PointXYZ> far_side;
  for (const auto& p : *toPointCloud (sphere))
    if (p.z < -0.2f)
      far_side.push_back (p);
  EXPECT_LT (view.violations (far_side, moved (0, 0), tolerance), 0.01);
  // Towards the sensor, everything is in front of the surface it saw.
  EXPECT_GT (view.violations (*scan, moved (0, 0.5f), tolerance), 0.95);
  // Slid sideways by a quarter of the radius, the cap stands in front of the sphere or beside it.
  EXPECT_GT (view.violations (*scan, moved (0.5f, 0), tolerance), 0.2);
}

TEST (MotionCheck, ASlideWithinTheInlierDistanceScoresBelowTheTrueMotion)
{
  const Surface sphere = sgsoft_test::makeSphere (3000, 2.0);
  VirtualScanOptions o;
  o.noise = 0.0;
  o.direction = Eigen::Vector3d (0, 0, -1);
  const auto target = toPointCloud (virtualScan (sphere, o).surface);
  o.direction = Eigen::Vector3d (0.15, 0, -1).normalized (); // other rays, nearly the same cap
  const auto source = toPointCloud (virtualScan (sphere, o).surface);
  scan_registration::Scale scale;
  scale.inlier_distance = 0.1f;
  scale.check_distance = 0.025f;
  const scan_registration::MotionCheck check (source, target, scale);
  Eigen::Matrix4f slid = Eigen::Matrix4f::Identity ();
  slid (2, 3) = 0.05f; // towards the sensor, by half the inlier distance
  pcl::KdTreeFLANN<pcl::PointXYZ> tree;
  tree.setInputCloud (target);
  // Counted within the inlier distance, the slid motion lays the scans together as well as the true one.
  EXPECT_GT (scan_registration::overlapFraction (*source, tree, slid, scale.inlier_distance), 0.9);
  EXPECT_GT (check.score (Eigen::Matrix4f::Identity ()), 0.85);
  EXPECT_LT (check.score (slid), 0.6);
}
