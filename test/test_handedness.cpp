// Handedness: whether a map keeps orientation, and the inputs of a mirror image.
#include "support/test_shapes.h"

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
