// Loaders round-trip, polygons are triangulated, and every bad input gets an error naming the problem.
#include "support/test_shapes.h"

#include <pcl_sgsoft/mesh/pcl_conversions.h>
#include <pcl_sgsoft/mesh/surface_io.h>

#include <pcl/io/pcd_io.h>

#include <gtest/gtest.h>

using namespace pcl::sgsoft;
using sgsoft_test::freshDirectory;
using sgsoft_test::writeText;

namespace {

std::string
errorOf (const std::string& path, const ValidationOptions& options = ValidationOptions ())
{
  try
  {
    loadSurface (path, options);
  }
  catch (const SurfaceError& e)
  {
    return e.what ();
  }
  return "";
}

const char* kTwoTriangles = "OFF\n4 2 0\n0 0 0\n1 0 0\n1 1 0\n0 1 0\n3 0 1 2\n3 0 2 3\n";

} // namespace

TEST (SurfaceIo, OffObjPlyRoundTrip)
{
  const std::string dir = freshDirectory ("io_roundtrip");
  const Surface sphere = sgsoft_test::makeSphere (300);
  saveOff (dir + "/s.off", sphere);
  savePly (dir + "/s.ply", sphere);
  for (const std::string name : {"s.off", "s.ply"})
  {
    const Surface back = loadSurface (dir + "/" + name);
    ASSERT_EQ (back.numVertices (), sphere.numVertices ()) << name;
    ASSERT_EQ (back.numFaces (), sphere.numFaces ()) << name;
    EXPECT_LT ((back.vertices - sphere.vertices).cwiseAbs ().maxCoeff (), 1e-6) << name;
    EXPECT_EQ (back.faces, sphere.faces) << name;
  }
}

TEST (SurfaceIo, ObjQuadsAndPolygonsAreTriangulated)
{
  const std::string dir = freshDirectory ("io_obj");
  // A unit cube with quads written v/vt/vn style, one face with negative (relative) indices.
  const std::string obj = "# cube\nv 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nv 0 0 1\nv 1 0 1\nv 1 1 1\nv 0 1 1\n"
                          "vt 0 0\nvn 0 0 1\n"
                          "f 1/1/1 4/1/1 3/1/1 2/1/1\nf 5//1 6//1 7//1 8//1\nf 1 2 6 5\nf 2 3 7 6\nf 3 4 8 7\n"
                          "f -4 -1 -5 -8\n";
  const Surface cube = loadSurface (writeText (dir + "/cube.obj", obj));
  EXPECT_EQ (cube.numVertices (), 8);
  EXPECT_EQ (cube.numFaces (), 12);
  // A pentagon in OFF becomes three triangles.
  const Surface pent = loadSurface (
      writeText (dir + "/pent.off", "OFF\n5 1 0\n0 0 0\n1 0 0\n1.5 1 0\n0.5 1.5 0\n-0.5 1 0\n5 0 1 2 3 4\n"));
  EXPECT_EQ (pent.numFaces (), 3);
}

TEST (SurfaceIo, PointCloudsFromPcdAndFacelessPly)
{
  const std::string dir = freshDirectory ("io_clouds");
  pcl::PointCloud<pcl::PointXYZ> cloud;
  for (int i = 0; i < 50; ++i)
    cloud.push_back (pcl::PointXYZ (0.1f * i, 0.2f * i, 0.3f));
  pcl::io::savePCDFileBinary (dir + "/c.pcd", cloud);
  const Surface from_pcd = loadSurface (dir + "/c.pcd");
  EXPECT_TRUE (from_pcd.isPointCloud ());
  EXPECT_EQ (from_pcd.numVertices (), 50);
  EXPECT_NEAR (from_pcd.vertices (49, 1), 0.2 * 49, 1e-5);
  // binary_compressed as PCL writes it (LZF, unpacked here by liblzf, not PCL's io).
  pcl::io::savePCDFileBinaryCompressed (dir + "/lzf.pcd", cloud);
  const Surface from_lzf = loadSurface (dir + "/lzf.pcd");
  ASSERT_EQ (from_lzf.numVertices (), 50);
  EXPECT_TRUE (from_lzf.vertices.isApprox (from_pcd.vertices, 1e-12));

  Surface cloud_surface = from_pcd;
  savePly (dir + "/c.ply", cloud_surface);
  const Surface from_ply = loadSurface (dir + "/c.ply");
  EXPECT_TRUE (from_ply.isPointCloud ());
  EXPECT_EQ (from_ply.numVertices (), 50);
}

TEST (SurfaceIo, PolygonMeshConversionRoundTrip)
{
  const Surface sphere = sgsoft_test::makeSphere (200);
  const Surface back = fromPolygonMesh (toPolygonMesh (sphere));
  EXPECT_EQ (back.faces, sphere.faces);
  EXPECT_LT ((back.vertices - sphere.vertices).cwiseAbs ().maxCoeff (), 1e-6);
}

TEST (SurfaceIoErrors, MissingEmptyAndUnknownFiles)
{
  const std::string dir = freshDirectory ("io_errors");
  EXPECT_NE (errorOf (dir + "/nope.off").find ("cannot open"), std::string::npos);
  EXPECT_NE (errorOf (writeText (dir + "/empty.off", "")).find ("empty file"), std::string::npos);
  EXPECT_NE (errorOf (writeText (dir + "/x.stl", "solid")).find ("unknown surface format"), std::string::npos);
  EXPECT_NE (errorOf (writeText (dir + "/bad.off", "PLY\n")).find ("not an OFF file"), std::string::npos);
  EXPECT_NE (errorOf (writeText (dir + "/short.off", "OFF\n3 1 0\n0.000 0.000 0.000\n1.000 0.000 0.000\n")).find ("file ends after 2 of 3 vertices"),
             std::string::npos);
  const std::string zero = errorOf (writeText (dir + "/zero.off", "OFF\n0 0 0\n"));
  EXPECT_NE (zero.find ("empty surface"), std::string::npos);
  EXPECT_NE (zero.find ("zero.off"), std::string::npos) << "the message names the file";
}

TEST (SurfaceIoErrors, NanAndOutOfRangeIndices)
{
  const std::string dir = freshDirectory ("io_errors2");
  const std::string nan = errorOf (writeText (dir + "/nan.off", "OFF\n3 1 0\n0 0 0\nnan 0 0\n0 inf 0\n3 0 1 2\n"));
  EXPECT_NE (nan.find ("2 of 3 vertices have NaN or infinite"), std::string::npos) << nan;
  const std::string range = errorOf (writeText (dir + "/range.off", "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 7\n"));
  EXPECT_NE (range.find ("1 face indices out of range"), std::string::npos) << range;
}

TEST (SurfaceValidation, DegenerateAndDuplicateFacesAreDropped)
{
  const std::string dir = freshDirectory ("val_drop");
  // Two good triangles, one with a repeated vertex, one collinear, one duplicate (reordered).
  const std::string off = "OFF\n5 5 0\n0 0 0\n1 0 0\n1 1 0\n0 1 0\n2 0 0\n"
                          "3 0 1 2\n3 0 2 3\n3 0 0 1\n3 0 1 4\n3 1 2 0\n";
  Surface s = readSurfaceUnchecked (writeText (dir + "/d.off", off));
  const auto report = validateSurface (s, [] { ValidationOptions o; o.remove_isolated_vertices = true; return o; } ());
  EXPECT_EQ (report.degenerate_faces_dropped, 2);
  EXPECT_EQ (report.duplicate_faces_dropped, 1);
  EXPECT_EQ (report.isolated_vertices_removed, 1);
  EXPECT_EQ (s.numFaces (), 2);
  EXPECT_EQ (s.numVertices (), 4);

  ValidationOptions strict;
  strict.drop_degenerate_faces = false;
  EXPECT_NE (errorOf (dir + "/d.off", strict).find ("2 degenerate faces"), std::string::npos);
}

TEST (SurfaceValidation, NonManifoldEdgesAreRepairedOrRejected)
{
  const std::string dir = freshDirectory ("val_nm");
  // Three triangles on the edge 0-1: a fin.
  const std::string off = "OFF\n5 3 0\n0 0 0\n1 0 0\n0.5 1 0\n0.5 -1 0\n0.5 0 1\n3 0 1 2\n3 1 0 3\n3 0 1 4\n";
  const std::string path = writeText (dir + "/fin.off", off);
  ValidationOptions strict;
  strict.drop_non_manifold_faces = false;
  EXPECT_NE (errorOf (path, strict).find ("1 non-manifold edges"), std::string::npos);
  Surface s = readSurfaceUnchecked (path);
  const auto report = validateSurface (s);
  EXPECT_EQ (report.non_manifold_faces_dropped, 1);
  EXPECT_EQ (s.numFaces (), 2);
  EXPECT_EQ (report.isolated_vertices_kept, 1) << "vertex 4 lost its only face but keeps its index";
  EXPECT_EQ (s.numVertices (), 5);
}

TEST (SurfaceValidation, InconsistentOrientationIsRejected)
{
  const std::string dir = freshDirectory ("val_orient");
  const std::string msg = errorOf (writeText (dir + "/o.off", "OFF\n4 2 0\n0 0 0\n1 0 0\n1 1 0\n0 1 0\n3 0 1 2\n3 0 3 2\n"));
  EXPECT_NE (msg.find ("inconsistently oriented"), std::string::npos) << msg;
}

TEST (SurfaceValidation, SeveralComponentsRejectedOrLargestKept)
{
  const std::string dir = freshDirectory ("val_cc");
  // A square (two triangles) and a separate triangle.
  const std::string off = "OFF\n7 3 0\n0 0 0\n1 0 0\n1 1 0\n0 1 0\n5 5 5\n6 5 5\n5 6 5\n3 0 1 2\n3 0 2 3\n3 4 5 6\n";
  const std::string path = writeText (dir + "/cc.off", off);
  const std::string msg = errorOf (path);
  EXPECT_NE (msg.find ("2 connected components (3 vertices outside the largest)"), std::string::npos) << msg;
  ValidationOptions keep;
  keep.keep_largest_component = true;
  const Surface s = loadSurface (path, keep);
  EXPECT_EQ (s.numVertices (), 4);
  EXPECT_EQ (s.numFaces (), 2);
  EXPECT_EQ (s.original_index, (std::vector<int>{0, 1, 2, 3}));
}

TEST (SurfaceValidation, ValidMeshPassesUntouched)
{
  const std::string dir = freshDirectory ("val_ok");
  Surface s = readSurfaceUnchecked (writeText (dir + "/ok.off", kTwoTriangles));
  const auto report = validateSurface (s);
  EXPECT_TRUE (report.notes.empty ());
  EXPECT_EQ (report.components, 1);
  EXPECT_EQ (s.numFaces (), 2);
}
