// Areas, normals and curvature against closed forms on a sphere and a plane.
#include "support/test_shapes.h"

#include <pcl_sgsoft/mesh/surface_properties.h>
#include <pcl_sgsoft/mesh/vertex_split.h>

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

using namespace pcl::sgsoft;

TEST (SurfaceProperties, SphereAreaNormalsCurvature)
{
  const double r = 2.0;
  const Surface s = sgsoft_test::makeSphere (3000, r);
  EXPECT_NEAR (totalArea (s), 4 * M_PI * r * r, 0.01 * 4 * M_PI * r * r);
  EXPECT_NEAR (vertexAreas (s).sum (), totalArea (s), 1e-9);
  const auto n = vertexNormals (s);
  double worst = 1.0;
  for (int i = 0; i < s.numVertices (); ++i)
    worst = std::min (worst, n.row (i).dot (s.vertices.row (i)) / r);
  EXPECT_GT (worst, 0.99) << "normals point outwards";
  Eigen::VectorXd h = meanCurvatureMagnitude (s);
  std::sort (h.data (), h.data () + h.size ());
  EXPECT_NEAR (h[h.size () / 2], 1.0 / r, 0.03 / r);
}

TEST (SurfaceProperties, FlatGridHasZeroCurvatureInside)
{
  const Surface g = sgsoft_test::makeGrid (10, 10, 0.5);
  EXPECT_NEAR (totalArea (g), 4.5 * 4.5, 1e-9);
  const Eigen::VectorXd h = meanCurvatureMagnitude (g);
  EXPECT_LT (h[5 * 10 + 5], 1e-9);
}

TEST (SurfaceProperties, NormalizeToUnitArea)
{
  Surface s = sgsoft_test::makeSphere (500, 3.0);
  s.vertices.rowwise () += Eigen::RowVector3d (5, -2, 1);
  normalizeToUnitArea (s);
  EXPECT_NEAR (totalArea (s), 1.0, 1e-9);
  EXPECT_LT (s.vertices.colwise ().mean ().norm (), 1e-3);
}

TEST (VertexSplit, BowtieVertexGetsOneCopyPerFan)
{
  // Two triangles meeting only at vertex 0.
  Surface s;
  s.vertices.resize (5, 3);
  s.vertices << 0, 0, 0, 1, 0, 0, 1, 1, 0, -1, 0, 0, -1, -1, 0;
  s.faces.resize (2, 3);
  s.faces << 0, 1, 2, 0, 3, 4;
  std::vector<int> original;
  const Surface split = splitNonManifoldVertices (s, original);
  EXPECT_EQ (split.numVertices (), 6);
  EXPECT_EQ (original.back (), 0);
  EXPECT_NE (split.faces (0, 0), split.faces (1, 0));
}
