// Per-vertex input descriptors: invariant to rigid motion and scale; the local-frame ones are not mirror-blind.
#include "support/test_shapes.h"

#include <pcl_sgsoft/descriptors/local_frame_descriptors.h>
#include <pcl_sgsoft/descriptors/orientation_descriptors.h>
#include <pcl_sgsoft/descriptors/laplacian.h>
#include <pcl_sgsoft/descriptors/spectral_descriptors.h>
#include <pcl_sgsoft/mesh/surface_properties.h>

#include <Eigen/Eigenvalues>

#include <gtest/gtest.h>

using namespace pcl::sgsoft;

using sgsoft_test::relativeDifference;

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

TEST (Laplacian, EigenpairsBeyondOneBandMatchADenseSolve)
{
  // 150 eigenpairs come in three bands (64, 64, 22): none may be missed or repeated at a band's
  // edge, so every eigenvalue must match the dense solver's, and every pair must solve L phi = lambda M phi.
  Surface s = sgsoft_test::makeBumpyShape (700);
  normalizeToUnitArea (s);
  const Laplacian l = surfaceLaplacian (s);
  const int count = 150;
  const Eigenpairs e = smallestEigenpairs (l, count);
  ASSERT_EQ (e.values.size (), count);
  const Eigen::VectorXd root_inverse_mass = l.mass.cwiseSqrt ().cwiseInverse ();
  const Eigen::MatrixXd standard =
      root_inverse_mass.asDiagonal () * Eigen::MatrixXd (l.stiffness) * root_inverse_mass.asDiagonal ();
  const Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> dense (standard);
  for (int k = 1; k < count; ++k)
    EXPECT_NEAR (e.values[k], dense.eigenvalues ()[k], 1e-6 * dense.eigenvalues ()[k]) << "eigenvalue " << k;
  const Eigen::MatrixXd gram = e.vectors.transpose () * e.mass.asDiagonal () * e.vectors;
  EXPECT_LT ((gram - Eigen::MatrixXd::Identity (count, count)).cwiseAbs ().maxCoeff (), 1e-6);
  const Eigen::MatrixXd residual = l.stiffness * e.vectors - l.mass.asDiagonal () * e.vectors * e.values.asDiagonal ();
  EXPECT_LT (residual.colwise ().norm ().maxCoeff (), 1e-6 * e.values[count - 1]);
}

TEST (Laplacian, BandsFollowOnThroughRepeatedEigenvalues)
{
  // The sphere's eigenvalues l (l + 1) repeat 2l + 1 times, and the first band ends where the
  // cluster l = 8 (eigenpairs 64 to 80) begins. Each eigenvalue must sit in its own cluster
  // (neighbouring clusters are 20-30% apart here; the mesh's own error is a few percent).
  const Eigenpairs e = unitAreaEigenpairs (sgsoft_test::makeSphere (3000), 100);
  for (int l = 7; l <= 9; ++l)
    for (int k = l * l; k < std::min ((l + 1) * (l + 1), 100); ++k)
      EXPECT_NEAR (e.values[k], l * (l + 1) * 4.0 * M_PI, 0.06 * l * (l + 1) * 4.0 * M_PI) << "eigenvalue " << k;
  const Eigen::MatrixXd gram = e.vectors.transpose () * e.mass.asDiagonal () * e.vectors;
  EXPECT_LT ((gram - Eigen::MatrixXd::Identity (100, 100)).cwiseAbs ().maxCoeff (), 1e-6);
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

TEST (LocalFrameDescriptors, AReflectionNegatesExactlyTheOddMoments)
{
  const Surface s = sgsoft_test::makeBumpyShape (3000);
  const DescriptorMatrix d = localFrameDescriptors (s), m = localFrameDescriptors (sgsoft_test::mirrored (s));
  DescriptorMatrix expected = d;
  for (int r = 0; r < static_cast<int> (LocalFrameOptions ().radii.size ()); ++r)
    for (int k : kLocalFrameOddMoments)
      expected.col (kLocalFrameValuesPerRadius * r + k) *= -1.0f;
  EXPECT_LT (relativeDifference (expected, m), 1e-3);
  EXPECT_GT (relativeDifference (d, m), 0.1); // the odd moments are not all near zero
}

TEST (LocalFrameDescriptors, MomentsOfASphereMatchTheirClosedForms)
{
  // On a sphere of radius R the surface within chord distance d of a point has area pi d^2, and a
  // point at chord distance d lies d^2 / (2R) below the tangent plane. Over a neighbourhood of
  // radius rho, in units of rho: mean height -rho / (4R), mean squared height rho^2 / (12 R^2),
  // mean squared offset 1/2 (spread along x and y plus the squared height).
  const double radius = 2.0;
  const Surface s = sgsoft_test::makeSphere (20000, radius);
  const LocalFrameOptions o;
  const DescriptorMatrix d = localFrameDescriptors (s, o);
  const double scale = std::sqrt (4.0 * M_PI) * radius; // sqrt of the area
  for (std::size_t r = 0; r < o.radii.size (); ++r)
  {
    const double rho = o.radii[r] * scale;
    const int at = kLocalFrameValuesPerRadius * static_cast<int> (r);
    const Eigen::VectorXf height = d.col (at), squared_height = d.col (at + 3),
                          spread = d.col (at + 1) + d.col (at + 2) + d.col (at + 3);
    EXPECT_NEAR (height.mean (), -rho / (4.0 * radius), 0.05 * rho / (4.0 * radius)) << "radius " << o.radii[r];
    EXPECT_NEAR (squared_height.mean (), rho * rho / (12.0 * radius * radius), 0.1 * rho * rho / (12.0 * radius * radius))
        << "radius " << o.radii[r];
    EXPECT_NEAR (spread.mean (), 0.5, 0.05) << "radius " << o.radii[r];
  }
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

TEST (OrientationDescriptors, GradientOfALinearFunctionIsExact)
{
  // f = 2x - y on a flat grid: every vertex gradient is (2, -1, 0), boundary vertices included.
  const Surface grid = sgsoft_test::makeGrid (12, 9, 0.1);
  DescriptorMatrix f (grid.numVertices (), 1);
  for (int i = 0; i < grid.numVertices (); ++i)
    f (i, 0) = static_cast<float> (2.0 * grid.vertices (i, 0) - grid.vertices (i, 1));
  Eigen::Matrix<double, Eigen::Dynamic, 3, Eigen::RowMajor> normals (grid.numVertices (), 3);
  normals.rowwise () = Eigen::RowVector3d (0, 0, 1);
  const auto g = vertexGradients (grid, f, normals);
  ASSERT_EQ (g.size (), 1u);
  for (int i = 0; i < grid.numVertices (); ++i)
    EXPECT_LT ((g[0].row (i) - Eigen::RowVector3d (2, -1, 0)).norm (), 1e-5) << "vertex " << i;
}

TEST (OrientationDescriptors, ChangeSignUnderMirroringOnly)
{
  const Surface s = sgsoft_test::makeBumpyShape (3000);
  const SpectralOptions o;
  const Eigenpairs e = unitAreaEigenpairs (s, o.eigenpairs);
  DescriptorMatrix spectral (s.numVertices (), o.hks_scales + o.wks_energies);
  spectral << heatKernelSignature (e, o).array ().log ().matrix (), waveKernelSignature (e, o).array ().log ().matrix ();
  const OrientationOptions pairs = defaultOrientationPairs (o.hks_scales, o.wks_energies);
  const DescriptorMatrix d = orientationDescriptors (s, spectral, pairs);
  ASSERT_EQ (d.cols (), static_cast<Eigen::Index> (pairs.pairs.size ()));
  EXPECT_GT (d.cwiseAbs ().mean (), 0.1); // not trivially zero
  EXPECT_LE (d.cwiseAbs ().maxCoeff (), 1.0f);
  // The spectral channels are the same for moved and mirrored copies (intrinsic); only the
  // extrinsic orientation changes: rigid motion and scale keep the values, a reflection negates them.
  EXPECT_LT (relativeDifference (d, orientationDescriptors (sgsoft_test::rigidlyMoved (s, 3.0), spectral, pairs)), 1e-4);
  EXPECT_LT (relativeDifference (-d, orientationDescriptors (sgsoft_test::mirrored (s), spectral, pairs)), 1e-4);
  // A bare cloud of the same points (local triangulation, propagated normals) agrees in sign.
  Surface cloud = s;
  cloud.faces.resize (0, 3);
  const DescriptorMatrix dc = orientationDescriptors (cloud, spectral, pairs);
  EXPECT_GT ((d.array () * dc.array ()).sum () / (d.norm () * dc.norm ()), 0.8);
}

TEST (OrientationDescriptors, RejectAPairOutsideTheSpectralChannels)
{
  const Surface s = sgsoft_test::makeBumpyShape (500);
  OrientationOptions bad;
  bad.pairs = {{0, 40}};
  try
  {
    orientationDescriptors (s, DescriptorMatrix::Ones (s.numVertices (), 32), bad);
    FAIL () << "expected an error";
  }
  catch (const std::invalid_argument& e)
  {
    EXPECT_NE (std::string (e.what ()).find ("channel 40"), std::string::npos) << e.what ();
  }
}
