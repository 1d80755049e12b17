#include <pcl_sgsoft/mesh/surface_properties.h>

#include <pcl_sgsoft/mesh/local_triangulation.h>
#include <pcl_sgsoft/mesh/pcl_conversions.h>

#include <pcl/kdtree/kdtree_flann.h>

#include <Eigen/Geometry>

#include <cmath>

namespace pcl {
namespace sgsoft {
namespace {

Eigen::Vector3d
corner (const Surface& s, int f, int k)
{
  return s.vertices.row (s.faces (f, k)).transpose ();
}

} // namespace

Eigen::VectorXd
faceAreas (const Surface& s)
{
  Eigen::VectorXd a (s.numFaces ());
  for (int f = 0; f < s.numFaces (); ++f)
    a[f] = 0.5 * (corner (s, f, 1) - corner (s, f, 0)).cross (corner (s, f, 2) - corner (s, f, 0)).norm ();
  return a;
}

double
totalArea (const Surface& s)
{
  return faceAreas (s).sum ();
}

Eigen::VectorXd
vertexAreas (const Surface& s)
{
  const Eigen::VectorXd fa = faceAreas (s);
  Eigen::VectorXd a = Eigen::VectorXd::Zero (s.numVertices ());
  for (int f = 0; f < s.numFaces (); ++f)
    for (int k = 0; k < 3; ++k)
      a[s.faces (f, k)] += fa[f] / 3.0;
  return a;
}

Eigen::Matrix<double, Eigen::Dynamic, 3, Eigen::RowMajor>
vertexNormals (const Surface& s)
{
  Eigen::Matrix<double, Eigen::Dynamic, 3, Eigen::RowMajor> n =
      Eigen::Matrix<double, Eigen::Dynamic, 3, Eigen::RowMajor>::Zero (s.numVertices (), 3);
  for (int f = 0; f < s.numFaces (); ++f)
  {
    // The unnormalised cross product weights each face by twice its area.
    const Eigen::Vector3d fn = (corner (s, f, 1) - corner (s, f, 0)).cross (corner (s, f, 2) - corner (s, f, 0));
    for (int k = 0; k < 3; ++k)
      n.row (s.faces (f, k)) += fn.transpose ();
  }
  for (int i = 0; i < s.numVertices (); ++i)
  {
    const double len = n.row (i).norm ();
    if (len > 0)
      n.row (i) /= len;
  }
  return n;
}

Eigen::VectorXd
meanCurvatureMagnitude (const Surface& s)
{
  // Cotangent Laplacian applied to positions gives the mean-curvature normal 2 H n A_i.
  Eigen::Matrix<double, Eigen::Dynamic, 3, Eigen::RowMajor> lx =
      Eigen::Matrix<double, Eigen::Dynamic, 3, Eigen::RowMajor>::Zero (s.numVertices (), 3);
  for (int f = 0; f < s.numFaces (); ++f)
    for (int k = 0; k < 3; ++k)
    {
      const int i = s.faces (f, k), j = s.faces (f, (k + 1) % 3), o = s.faces (f, (k + 2) % 3);
      const Eigen::Vector3d u = s.vertices.row (i) - s.vertices.row (o);
      const Eigen::Vector3d v = s.vertices.row (j) - s.vertices.row (o);
      const double cross = u.cross (v).norm ();
      if (cross <= 0)
        continue;
      const double cot = u.dot (v) / cross;
      const Eigen::RowVector3d d = s.vertices.row (j) - s.vertices.row (i);
      lx.row (i) += 0.5 * cot * d;
      lx.row (j) -= 0.5 * cot * d;
    }
  const Eigen::VectorXd area = vertexAreas (s);
  Eigen::VectorXd h (s.numVertices ());
  for (int i = 0; i < s.numVertices (); ++i)
    h[i] = area[i] > 0 ? lx.row (i).norm () / (2.0 * area[i]) : 0.0;
  return h;
}

double
normalizeToUnitArea (Surface& s)
{
  const double area = s.isPointCloud () ? std::pow (surfaceScale (s), 2) : totalArea (s);
  Eigen::RowVector3d centre;
  if (s.isPointCloud () || area <= 0)
    centre = s.vertices.colwise ().mean ();
  else
  {
    const Eigen::VectorXd w = vertexAreas (s);
    centre = (s.vertices.array ().colwise () * w.array ()).colwise ().sum () / w.sum ();
  }
  s.vertices.rowwise () -= centre;
  if (!(area > 0))
    return 1.0;
  const double scale = 1.0 / std::sqrt (area);
  s.vertices *= scale;
  return scale;
}

double
surfaceScale (const Surface& surface)
{
  if (!surface.isPointCloud ())
    return std::sqrt (totalArea (surface));
  // A cloud: the area of its umbrella triangles, each counted once per fan it belongs to.
  const Surface soup = localTriangulation (surface);
  return std::sqrt (totalArea (soup) / kLocalTriangulationMultiplicity);
}

} // namespace sgsoft
} // namespace pcl
