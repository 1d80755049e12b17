// Exact nearest neighbours and the benchmark metric.
#include "support/test_shapes.h"

#include <pcl_sgsoft/eval/geodesic_error.h>
#include <pcl_sgsoft/geodesics/heat_method.h>
#include <pcl_sgsoft/mesh/surface_properties.h>
#include <pcl_sgsoft/descriptors/descriptor_matching.h>

#include <Eigen/Geometry>
#include <gtest/gtest.h>

#include <cmath>
#include <numeric>
#include <random>

using namespace pcl::sgsoft;

TEST (ExactNearestNeighbours, AgreesWithBruteForceForBothMetrics)
{
  std::mt19937 rng (7);
  std::normal_distribution<float> normal;
  DescriptorMatrix q (300, 17), r (450, 17);
  for (int i = 0; i < q.size (); ++i)
    q.data ()[i] = normal (rng);
  for (int i = 0; i < r.size (); ++i)
    r.data ()[i] = normal (rng);
  for (auto metric : {DescriptorMetric::Euclidean, DescriptorMetric::Cosine})
  {
    const auto nn = exactNearestNeighbours (q, r, metric, 64); // several blocks, last one partial
    for (int i = 0; i < q.rows (); ++i)
    {
      int best = 0;
      float best_score = metric == DescriptorMetric::Euclidean ? 1e30f : -1e30f;
      for (int j = 0; j < r.rows (); ++j)
      {
        const float s = metric == DescriptorMetric::Euclidean
                            ? (q.row (i) - r.row (j)).squaredNorm ()
                            : q.row (i).normalized ().dot (r.row (j).normalized ());
        if (metric == DescriptorMetric::Euclidean ? s < best_score : s > best_score)
        {
          best_score = s;
          best = j;
        }
      }
      ASSERT_EQ (nn.index[i], best) << "row " << i;
      EXPECT_NEAR (nn.score[i], best_score, 1e-3f);
    }
  }
}

TEST (ExactNearestNeighbours, WrongDescriptorSizeIsAnError)
{
  DescriptorMatrix a (3, 8), b (3, 9);
  a.setOnes ();
  b.setOnes ();
  try
  {
    exactNearestNeighbours (a, b, DescriptorMetric::Cosine);
    FAIL ();
  }
  catch (const std::invalid_argument& e)
  {
    EXPECT_NE (std::string (e.what ()).find ("8 vs 9"), std::string::npos);
  }
}

TEST (GeodesicErrorMetric, ZeroOnGroundTruthAndKnownOnShiftedMap)
{
  const Surface s = sgsoft_test::makeSphere (3000);
  const HeatMethodGeodesics heat (s);
  const DistanceMatrix all = heat.allPairs ();
  const double sqrt_area = std::sqrt (totalArea (s));
  std::vector<int> gt (s.numVertices ());
  std::iota (gt.begin (), gt.end (), 0);

  EXPECT_EQ (mean (geodesicErrors (all, sqrt_area, gt, gt, gt)), 0.0);

  // Shift: each vertex maps to the vertex nearest its rotation by 0.3 rad about z.
  // The expected error is the great-circle distance between a vertex and its image.
  const double angle = 0.3;
  const Eigen::Matrix3d rot = Eigen::AngleAxisd (angle, Eigen::Vector3d::UnitZ ()).toRotationMatrix ();
  std::vector<int> shifted (s.numVertices ());
  double expected = 0;
  for (int i = 0; i < s.numVertices (); ++i)
  {
    const Eigen::RowVector3d target = (rot * s.vertices.row (i).transpose ()).transpose ();
    Eigen::Index j;
    (s.vertices.rowwise () - target).rowwise ().squaredNorm ().minCoeff (&j);
    shifted[i] = static_cast<int> (j);
    expected += std::acos (std::clamp (s.vertices.row (i).dot (s.vertices.row (j)), -1.0, 1.0));
  }
  expected /= s.numVertices () * sqrt_area;
  const double measured = mean (geodesicErrors (all, sqrt_area, shifted, gt, gt));
  EXPECT_NEAR (measured, expected, 0.02 * expected);
}

TEST (GeodesicErrorMetric, CurveMedianAndBadInput)
{
  const std::vector<double> e{0.0, 0.01, 0.02, 0.5};
  EXPECT_EQ (errorCurve (e, {0.0, 0.015, 1.0}), (std::vector<double>{0.25, 0.5, 1.0}));
  EXPECT_DOUBLE_EQ (median (e), 0.015);
  const DistanceMatrix d = DistanceMatrix::Zero (3, 3);
  EXPECT_THROW (geodesicErrors (d, 1.0, {0, 1, 2}, {0, 1}, {0}), std::invalid_argument);
  EXPECT_THROW (geodesicErrors (d, 1.0, {0, 1, 5}, {2}, {0}), std::out_of_range);
}
