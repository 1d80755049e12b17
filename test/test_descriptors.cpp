// Per-vertex input descriptors: invariant to rigid motion and scale; the local-frame ones are not mirror-blind.
#include "support/test_shapes.h"

#include <pcl_sgsoft/descriptors/local_frame_descriptors.h>
#include <pcl_sgsoft/descriptors/spectral_descriptors.h>

#include <gtest/gtest.h>

using namespace pcl::sgsoft;

namespace {

double
relativeDifference (const DescriptorMatrix& a, const DescriptorMatrix& b)
{
  return (a - b).norm () / a.norm ();
}

} // namespace

TEST (Laplacian, EigenpairsAreMassOrthonormalAndStartAtZero)
{
  const Surface s = sgsoft_test::makeBumpyShape (1500);
  const Eigenpairs e = unitAreaEigenpairs (s, 32);
  ASSERT_EQ (e.values.size (), 32);
  EXPECT_NEAR (e.values[0], 0.0, 1e-6);
  for (int k = 1; k < 32; ++k)
    EXPECT_GE (e.values[k], e.values[k - 1]);
  const Eigen::MatrixXd gram = e.vectors.transpose () * e.mass.asDiagonal () * e.vectors;
  EXPECT_LT ((gram - Eigen::MatrixXd::Identity (32, 32)).cwiseAbs ().maxCoeff (), 1e-6);
}

TEST (Laplacian, UnitSphereSpectrumMatchesSphericalHarmonics)
{
  // On the unit sphere lambda_l = l (l + 1) with multiplicity 2l + 1; scaled to unit area by (4 pi).
  const Eigenpairs e = unitAreaEigenpairs (sgsoft_test::makeSphere (3000), 9);
  for (int k = 1; k <= 3; ++k)
    EXPECT_NEAR (e.values[k], 2.0 * 4.0 * M_PI, 0.02 * 8.0 * M_PI);
  for (int k = 4; k <= 8; ++k)
    EXPECT_NEAR (e.values[k], 6.0 * 4.0 * M_PI, 0.02 * 24.0 * M_PI);
}

TEST (SpectralDescriptors, InvariantToRigidMotionAndScale)
{
  const Surface s = sgsoft_test::makeBumpyShape (2000);
  const Surface moved = sgsoft_test::rigidlyMoved (s, 2.5);
  const SpectralOptions o;
  const Eigenpairs a = unitAreaEigenpairs (s, o.eigenpairs), b = unitAreaEigenpairs (moved, o.eigenpairs);
  EXPECT_LT (relativeDifference (heatKernelSignature (a, o), heatKernelSignature (b, o)), 1e-4);
  EXPECT_LT (relativeDifference (waveKernelSignature (a, o), waveKernelSignature (b, o)), 1e-4);
  EXPECT_EQ (heatKernelSignature (a, o).cols (), o.hks_scales);
  EXPECT_TRUE (waveKernelSignature (a, o).allFinite ());
}

TEST (LocalFrameDescriptors, InvariantToRigidMotionAndScaleButNotToMirroring)
{
  const Surface s = sgsoft_test::makeBumpyShape (3000);
  const DescriptorMatrix d = localFrameDescriptors (s);
  ASSERT_EQ (d.cols (), localFrameDescriptorSize ());
  EXPECT_LT (relativeDifference (d, localFrameDescriptors (sgsoft_test::rigidlyMoved (s, 0.3))), 1e-3);
  // Mirroring keeps vertex order, so vertex i still corresponds to vertex i.
  EXPECT_GT (relativeDifference (d, localFrameDescriptors (sgsoft_test::mirrored (s))), 0.1);
}

TEST (LocalFrameDescriptors, WorkOnPointClouds)
{
  Surface cloud = sgsoft_test::makeBumpyShape (2000);
  cloud.faces.resize (0, 3);
  const DescriptorMatrix d = localFrameDescriptors (cloud);
  EXPECT_EQ (d.rows (), cloud.numVertices ());
  EXPECT_TRUE (d.allFinite ());
  EXPECT_LT (relativeDifference (d, localFrameDescriptors (sgsoft_test::rigidlyMoved (cloud, 4.0))), 1e-3);
}
