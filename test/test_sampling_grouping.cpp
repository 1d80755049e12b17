// Farthest-point sampling, grouping and ungrouping weights.
#include "support/test_shapes.h"

#include <pcl_sgsoft/geodesics/farthest_point_sampling.h>
#include <pcl_sgsoft/geodesics/grouping.h>
#include <pcl_sgsoft/geodesics/heat_method.h>

#include <gtest/gtest.h>

#include <set>

using namespace pcl::sgsoft;

TEST (FarthestPointSampling, CoverageRadiusShrinksAsCentresGrow)
{
  const Surface s = sgsoft_test::makeSphere (2000);
  const HeatMethodGeodesics heat (s);
  double previous = 1e9;
  for (int g : {4, 16, 64, 256})
  {
    const auto fps = farthestPointSampling (heat, g);
    EXPECT_EQ (std::set<int> (fps.centres.begin (), fps.centres.end ()).size (), static_cast<std::size_t> (g));
    EXPECT_LT (fps.coverage_radius, previous) << g << " centres";
    previous = fps.coverage_radius;
    // Evenly spread: on a unit sphere G caps of radius r cover 4 pi, so r is at least ~sqrt(4/G).
    EXPECT_LT (fps.coverage_radius, 2.5 * std::sqrt (4.0 / g)) << g;
  }
}

TEST (FarthestPointSampling, IsDeterministicAndRejectsBadCounts)
{
  const Surface s = sgsoft_test::makeSphere (500);
  const HeatMethodGeodesics heat (s);
  EXPECT_EQ (farthestPointSampling (heat, 20).centres, farthestPointSampling (heat, 20).centres);
  EXPECT_THROW (farthestPointSampling (heat, 0), std::invalid_argument);
  EXPECT_THROW (farthestPointSampling (heat, 501), std::invalid_argument);
}

TEST (Grouping, GroupsAreTheNearestVerticesSorted)
{
  const Surface s = sgsoft_test::makeSphere (1000);
  const HeatMethodGeodesics heat (s);
  const auto fps = farthestPointSampling (heat, 32);
  const IndexMatrix groups = groupVertices (fps.distances, 40);
  ASSERT_EQ (groups.rows (), 32);
  ASSERT_EQ (groups.cols (), 40);
  for (int g = 0; g < 32; ++g)
  {
    EXPECT_EQ (groups (g, 0), fps.centres[g]) << "a centre is its own nearest vertex";
    for (int m = 1; m < 40; ++m)
      EXPECT_LE (fps.distances (g, groups (g, m - 1)), fps.distances (g, groups (g, m)));
    // Nothing outside the group is nearer than the farthest member.
    const float radius = fps.distances (g, groups (g, 39));
    std::set<int> members (groups.row (g).data (), groups.row (g).data () + 40);
    for (int i = 0; i < s.numVertices (); ++i)
      if (!members.count (i))
        EXPECT_GE (fps.distances (g, i), radius);
  }
}

TEST (Ungrouping, WeightsSumToOneAndFavourNearCentres)
{
  const Surface s = sgsoft_test::makeSphere (1000);
  const HeatMethodGeodesics heat (s);
  const auto fps = farthestPointSampling (heat, 32);
  const auto un = ungroupingWeights (fps.distances, 3, 2.0, 1e-6);
  ASSERT_EQ (un.weights.rows (), s.numVertices ());
  for (int i = 0; i < s.numVertices (); ++i)
  {
    EXPECT_NEAR (un.weights.row (i).sum (), 1.0f, 1e-5f);
    EXPECT_GE (un.weights (i, 0), un.weights (i, 1));
    EXPECT_GE (un.weights (i, 1), un.weights (i, 2));
  }
  // A centre takes (almost) all of its own weight.
  EXPECT_GT (un.weights (fps.centres[5], 0), 0.99f);
  EXPECT_EQ (un.centres (fps.centres[5], 0), 5);
  EXPECT_THROW (ungroupingWeights (fps.distances, 33), std::invalid_argument);
}
