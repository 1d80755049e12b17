// Deformation transfer: a source's deformation carried onto a target through a correspondence.
#include "support/test_shapes.h"

#include <pcl_sgsoft/mesh/surface_properties.h>
#include <pcl_sgsoft/registration/deformation_transfer.h>
#include <pcl_sgsoft/synth/human_generator.h>

#include <gtest/gtest.h>

#include <Eigen/Geometry>

#include <random>

using namespace pcl::sgsoft;

namespace {

/** Mean distance between corresponding rows once their centroids coincide (a transfer says
 * nothing about where the body stands), in units of sqrt(area) of \a reference. */
double
meanDistance (const Eigen::Matrix<double, Eigen::Dynamic, 3, Eigen::RowMajor>& a, const Surface& reference)
{
  const Eigen::RowVector3d shift = reference.vertices.colwise ().mean () - a.colwise ().mean ();
  return ((a.rowwise () + shift) - reference.vertices).rowwise ().norm ().mean () / std::sqrt (totalArea (reference));
}

} // namespace

TEST (DeformationTransfer, ALinearDeformationReachesAnotherShapeWhole)
{
  // A rotation and uniform scale of the source is the same gradient on every triangle, so any
  // map gives the target rotated and scaled the same way (up to where it is placed).
  const Surface source = sgsoft_test::makeBumpyShape (1500);
  const Eigen::Matrix3d linear = 1.7 * Eigen::AngleAxisd (0.8, Eigen::Vector3d (1, 2, 3).normalized ()).toRotationMatrix ();
  Surface posed = source;
  posed.vertices = (source.vertices * linear.transpose ()).rowwise () + Eigen::RowVector3d (0.3, -2.0, 1.0);
  const Surface target = sgsoft_test::makeSphere (900, 0.6);
  std::mt19937 rng (3);
  std::vector<int> map (static_cast<std::size_t> (target.numVertices ()));
  for (int& s : map)
    s = static_cast<int> (rng () % static_cast<unsigned> (source.numVertices ()));

  const auto moved = transferDeformation (source, posed, target, map);
  const Eigen::Matrix<double, Eigen::Dynamic, 3, Eigen::RowMajor> expected = target.vertices * linear.transpose ();
  const Eigen::Matrix<double, Eigen::Dynamic, 3, Eigen::RowMajor> offset = moved - expected;
  const Eigen::RowVector3d shift = offset.colwise ().mean ();
  EXPECT_LT ((offset.rowwise () - shift).cwiseAbs ().maxCoeff (), 1e-4);
}

TEST (DeformationTransfer, APoseCarriesOntoAnotherBody)
{
  // Two MakeHuman bodies share the template's vertices, so the identity is the true map: body
  // A's pose carried onto body B comes close to B posed directly, far closer than B at rest.
  const auto assets = std::make_shared<const MakeHumanAssets> (SGSOFT_TEST_MAKEHUMAN_DIR);
  const HumanGenerator generator (assets);
  std::mt19937_64 rng (11);
  const HumanShape a = HumanGenerator::randomShape (rng), b = HumanGenerator::randomShape (rng);
  const HumanPose pose = HumanGenerator::randomPose (rng);
  const Surface a_rest = generator.generate (a), a_posed = generator.generate (a, pose);
  const Surface b_rest = generator.generate (b), b_posed = generator.generate (b, pose);
  std::vector<int> identity (static_cast<std::size_t> (b_rest.numVertices ()));
  for (std::size_t i = 0; i < identity.size (); ++i)
    identity[i] = static_cast<int> (i);

  const auto moved = transferDeformation (a_rest, a_posed, b_rest, identity);
  const double transferred = meanDistance (moved, b_posed), unmoved = meanDistance (b_rest.vertices, b_posed);
  EXPECT_LT (transferred, 0.02) << "at rest " << unmoved;
  EXPECT_LT (transferred, 0.25 * unmoved) << "transferred " << transferred << ", at rest " << unmoved;
}

TEST (DeformationTransfer, ShapesAndMapsThatDoNotFitAreRefused)
{
  const Surface source = sgsoft_test::makeSphere (400), target = sgsoft_test::makeSphere (300);
  const std::vector<int> map (static_cast<std::size_t> (target.numVertices ()), 0);
  EXPECT_THROW (transferDeformation (source, sgsoft_test::makeSphere (500), target, map), std::invalid_argument);
  EXPECT_THROW (transferDeformation (source, source, target, std::vector<int> (5, 0)), std::invalid_argument);
  std::vector<int> outside = map;
  outside.back () = source.numVertices ();
  EXPECT_THROW (transferDeformation (source, source, target, outside), std::invalid_argument);
}
