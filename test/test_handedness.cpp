// Handedness: whether a map keeps orientation, and the inputs of a mirror image.
#include "support/test_shapes.h"

#include <pcl_sgsoft/mesh/surface_properties.h>
#include <pcl_sgsoft/model/shape_inputs.h>
#include <pcl_sgsoft/registration/map_orientation.h>

#include <gtest/gtest.h>

#include <Eigen/Geometry>

using namespace pcl::sgsoft;

namespace {

/** Each vertex to the vertex nearest to its image under \a transform. */
std::vector<int>
nearestVertexMap (const Surface& s, const Eigen::Matrix3d& transform)
{
  std::vector<int> map (static_cast<std::size_t> (s.numVertices ()));
  for (int i = 0; i < s.numVertices (); ++i)
  {
    const Eigen::RowVector3d image = (transform * s.vertices.row (i).transpose ()).transpose ();
    (s.vertices.rowwise () - image).rowwise ().squaredNorm ().minCoeff (&map[static_cast<std::size_t> (i)]);
  }
  return map;
}

const Eigen::Matrix3d kReflectX = Eigen::Vector3d (-1, 1, 1).asDiagonal ();

Eigen::Matrix3d
rotationAboutZ (double radians)
{
  return Eigen::AngleAxisd (radians, Eigen::Vector3d::UnitZ ()).toRotationMatrix ();
}

} // namespace

TEST (MapOrientation, RotationsKeepOrientationAndReflectionsReverseIt)
{
  // A sphere's self-maps: a rotation is orientation-preserving, a reflection reversing, on a
  // mesh and on the same points as a bare cloud.
  const Surface mesh = sgsoft_test::makeSphere (800);
  Surface cloud = mesh;
  cloud.faces.resize (0, 3);
  for (const Surface* s : {&mesh, static_cast<const Surface*> (&cloud)})
  {
    SCOPED_TRACE (s->isPointCloud () ? "cloud" : "mesh");
    std::vector<int> identity (static_cast<std::size_t> (s->numVertices ()));
    for (int i = 0; i < s->numVertices (); ++i)
      identity[static_cast<std::size_t> (i)] = i;
    EXPECT_EQ (mapOrientation (*s, *s, identity).score (), 1.0);
    EXPECT_GT (mapOrientation (*s, *s, nearestVertexMap (*s, rotationAboutZ (0.5))).score (), 0.8);
    EXPECT_LT (mapOrientation (*s, *s, nearestVertexMap (*s, kReflectX)).score (), -0.8);
    EXPECT_LT (mapOrientation (*s, *s, nearestVertexMap (*s, rotationAboutZ (0.5) * kReflectX)).score (), -0.8);
  }
}

TEST (MapOrientation, RefusesAMapOfTheWrongSizeOrRange)
{
  const Surface s = sgsoft_test::makeSphere (100);
  EXPECT_THROW (mapOrientation (s, s, std::vector<int> (50, 0)), std::invalid_argument);
  std::vector<int> map (static_cast<std::size_t> (s.numVertices ()), 0);
  map[7] = s.numVertices ();
  EXPECT_THROW (mapOrientation (s, s, map), std::invalid_argument);
}

TEST (ShapeInputs, MirroredInputsAreTheMirrorImagesInputs)
{
  const Surface s = sgsoft_test::makeBumpyShape (1500);
  for (bool odd_moments : {true, false})
  {
    SCOPED_TRACE (odd_moments ? "with odd moments" : "without odd moments");
    auto o = sgsoft_test::smallModelConfig ().inputs;
    o.local.odd_moments = odd_moments;
    ASSERT_FALSE (o.orientation.pairs.empty ());
    ShapeInputs in = computeShapeInputs (s, o);
    const DescriptorMatrix before = in.features;
    mirrorShapeInputs (o, in);
    const DescriptorMatrix mirror = computeShapeInputs (sgsoft_test::mirrored (s), o).features;
    EXPECT_LT (sgsoft_test::relativeDifference (mirror, in.features), 1e-3);
    EXPECT_GT (sgsoft_test::relativeDifference (before, in.features), 0.05) << "some channels do change";
    mirrorShapeInputs (o, in);
    EXPECT_TRUE (in.features == before) << "mirroring twice gives the inputs back";
  }
  auto o = sgsoft_test::smallModelConfig ().inputs;
  ShapeInputs in = computeShapeInputs (s, o);
  o.orientation.pairs.pop_back ();
  EXPECT_THROW (mirrorShapeInputs (o, in), std::invalid_argument);
}

namespace {

/** Centres spread over \a s (every \a stride-th vertex) and their Euclidean distances. */
std::pair<std::vector<int>, DistanceMatrix>
centresWithEuclideanDistances (const Surface& s, int stride)
{
  std::vector<int> centres;
  for (int v = 0; v < s.numVertices (); v += stride)
    centres.push_back (v);
  const auto g = static_cast<Eigen::Index> (centres.size ());
  DistanceMatrix d (g, g);
  for (Eigen::Index a = 0; a < g; ++a)
    for (Eigen::Index b = 0; b < g; ++b)
      d (a, b) = static_cast<float> ((s.vertices.row (centres[a]) - s.vertices.row (centres[b])).norm ());
  return {centres, d};
}

} // namespace

TEST (CentreDirections, OnAPlaneTheyAreTheAnglesFromTheMeanDistanceGradient)
{
  // On a plane geodesics are straight: the direction towards b is (x_b - x_a), and the
  // reference is the gradient of the mean distance, sum over c of (x_a - x_c) / |x_a - x_c|.
  const Surface grid = sgsoft_test::makeGrid (31, 29, 0.1);
  const auto [centres, d] = centresWithEuclideanDistances (grid, 7);
  const CentreDirections cd = centreDirections (grid, centres, d);
  const Eigen::Vector3d n = vertexNormals (grid).row (0).transpose ();
  double dot = 0, norm_expected = 0, norm_measured = 0;
  const auto g = static_cast<Eigen::Index> (centres.size ());
  for (Eigen::Index a = 0; a < g; ++a)
  {
    const Eigen::Vector3d xa = grid.vertices.row (centres[a]).transpose ();
    Eigen::Vector3d reference = Eigen::Vector3d::Zero ();
    for (Eigen::Index c = 0; c < g; ++c)
      if (c != a)
        reference += (xa - grid.vertices.row (centres[c]).transpose ()).normalized ();
    for (Eigen::Index b = 0; b < g; ++b)
    {
      if (d (a, b) < 0.5) // the distance to b is a cone near b: its fitted gradient is rough there
        continue;
      const Eigen::Vector3d towards = (grid.vertices.row (centres[b]).transpose () - xa).normalized ();
      const double expected = n.dot (reference.normalized ().cross (towards));
      const double measured = cd.sine (a, b) / std::hypot (cd.sine (a, b), cd.cosine (a, b));
      dot += expected * measured;
      norm_expected += expected * expected;
      norm_measured += measured * measured;
    }
  }
  EXPECT_GT (dot / std::sqrt (norm_expected * norm_measured), 0.97);
  EXPECT_EQ (cd.sine (3, 3), 0.0f);
  EXPECT_EQ (cd.means.cols (), 2 * static_cast<Eigen::Index> (std::size (kCentreDirectionScales)));
}

TEST (CentreDirections, RigidMotionKeepsThemAndAReflectionNegatesTheSines)
{
  const Surface s = sgsoft_test::makeBumpyShape (1500);
  auto o = sgsoft_test::smallModelConfig ().inputs;
  o.centre_directions = true;
  const ShapeInputs in = computeShapeInputs (s, o);
  const CentreDirections& cd = in.centre_directions;
  ASSERT_EQ (cd.sine.rows (), static_cast<Eigen::Index> (in.centres.size ()));
  EXPECT_GT (cd.sine.cwiseAbs ().maxCoeff (), 0.3f) << "the sines are not all near zero";
  const CentreDirections moved = centreDirections (sgsoft_test::rigidlyMoved (s, 2.5), in.centres, in.centre_distances);
  EXPECT_LT (sgsoft_test::relativeDifference (moved.cosine, cd.cosine), 1e-4);
  EXPECT_LT (sgsoft_test::relativeDifference (moved.sine, cd.sine), 1e-4);
  EXPECT_LT (sgsoft_test::relativeDifference (moved.means, cd.means), 1e-4);
  EXPECT_LT (sgsoft_test::relativeDifference (moved.seen_means, cd.seen_means), 1e-4);
  ASSERT_EQ (cd.seen_means.cols (), cd.means.cols ());
  EXPECT_GT (sgsoft_test::relativeDifference (cd.seen_means, cd.means), 0.1) << "seen from the others is not the same";
  CentreDirections mirror = centreDirections (sgsoft_test::mirrored (s), in.centres, in.centre_distances);
  EXPECT_LT (sgsoft_test::relativeDifference (mirror.cosine, cd.cosine), 1e-4);
  EXPECT_LT (sgsoft_test::relativeDifference (mirror.sine, -cd.sine), 1e-4);
  EXPECT_GT (sgsoft_test::relativeDifference (mirror.seen_means, cd.seen_means), 0.1) << "a reflection changes them";
  mirror.mirror ();
  EXPECT_LT (sgsoft_test::relativeDifference (mirror.means, cd.means), 1e-4);
  EXPECT_LT (sgsoft_test::relativeDifference (mirror.seen_means, cd.seen_means), 1e-4);
  EXPECT_THROW (centreDirections (s, in.centres, DistanceMatrix::Zero (3, 3)), std::invalid_argument);
  std::vector<int> outside = in.centres;
  outside.back () = s.numVertices ();
  EXPECT_THROW (centreDirections (s, outside, in.centre_distances), std::invalid_argument);
}

TEST (CentreDirections, MirroredInputsCarryThem)
{
  const Surface s = sgsoft_test::makeBumpyShape (1500);
  auto o = sgsoft_test::smallModelConfig ().inputs;
  o.centre_directions = true;
  ShapeInputs in = computeShapeInputs (s, o);
  const ShapeInputs mirror = computeShapeInputs (sgsoft_test::mirrored (s), o);
  ASSERT_EQ (mirror.centres, in.centres) << "the mirror image has the same centres";
  mirrorShapeInputs (o, in);
  EXPECT_LT (sgsoft_test::relativeDifference (mirror.centre_directions.sine, in.centre_directions.sine), 1e-3);
  EXPECT_LT (sgsoft_test::relativeDifference (mirror.centre_directions.means, in.centre_directions.means), 1e-3);
  EXPECT_LT (sgsoft_test::relativeDifference (mirror.centre_directions.seen_means, in.centre_directions.seen_means), 1e-3);
}
