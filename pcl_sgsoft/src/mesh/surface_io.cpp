#include "header_checks.h"
#include "raw_readers.h"

#include <pcl_sgsoft/atomic_file.h>
#include <pcl_sgsoft/mesh/surface_io.h>
#include <pcl_sgsoft/mesh/pcl_conversions.h>


#include <algorithm>
#include <cctype>
#include <cstdlib>
#include <fstream>
#include <sstream>

namespace pcl {
namespace sgsoft {
namespace {

std::string
lowerExtension (const std::string& path)
{
  const auto dot = path.find_last_of ('.');
  if (dot == std::string::npos)
    return "";
  std::string ext = path.substr (dot + 1);
  std::transform (ext.begin (), ext.end (), ext.begin (), [] (unsigned char c) { return std::tolower (c); });
  return ext;
}

std::ifstream
openOrThrow (const std::string& path)
{
  std::ifstream in (path);
  if (!in)
    throw SurfaceError (path + ": cannot open file for reading");
  return in;
}

/** Builds a surface from polygon lists, fan-triangulating anything larger than a triangle. */
Surface
assemble (const std::string& path, const std::vector<Eigen::Vector3d>& points,
          const std::vector<std::vector<long>>& polygons)
{
  Surface s;
  s.origin = path;
  s.vertices.resize (static_cast<Eigen::Index> (points.size ()), 3);
  for (std::size_t i = 0; i < points.size (); ++i)
    s.vertices.row (static_cast<Eigen::Index> (i)) = points[i].transpose ();
  std::vector<Eigen::Vector3i> tris;
  long out_of_range = 0;
  for (const auto& poly : polygons)
  {
    for (long v : poly)
      if (v < 0 || v >= static_cast<long> (points.size ()))
        ++out_of_range;
    for (std::size_t k = 2; k < poly.size (); ++k)
      tris.emplace_back (static_cast<int> (poly[0]), static_cast<int> (poly[k - 1]), static_cast<int> (poly[k]));
  }
  if (out_of_range > 0)
    throw SurfaceError (path + ": " + std::to_string (out_of_range) +
                        " face indices out of range (the file has " + std::to_string (points.size ()) +
                        " vertices)");
  s.faces.resize (static_cast<Eigen::Index> (tris.size ()), 3);
  for (std::size_t f = 0; f < tris.size (); ++f)
    s.faces.row (static_cast<Eigen::Index> (f)) = tris[f].transpose ();
  s.original_index.resize (points.size ());
  for (std::size_t i = 0; i < points.size (); ++i)
    s.original_index[i] = static_cast<int> (i);
  return s;
}

/** Reads three coordinates with strtod, which (unlike iostreams) accepts "nan" and "inf",
 * so such files reach validation and get its clear error instead of a parse error. */
bool
readPoint (const char* text, Eigen::Vector3d& p)
{
  char* end = nullptr;
  for (int k = 0; k < 3; ++k)
  {
    p[k] = std::strtod (text, &end);
    if (end == text)
      return false;
    text = end;
  }
  return true;
}

/** Next line that is not empty and not a comment. */
bool
nextDataLine (std::istream& in, std::string& line)
{
  while (std::getline (in, line))
  {
    const auto hash = line.find ('#');
    if (hash != std::string::npos)
      line.erase (hash);
    if (line.find_first_not_of (" \t\r") != std::string::npos)
      return true;
  }
  return false;
}

Surface
readOff (const std::string& path, std::size_t max_vertices)
{
  auto in = openOrThrow (path);
  std::string line;
  if (!nextDataLine (in, line))
    throw SurfaceError (path + ": empty file");
  std::istringstream header (line);
  std::string magic;
  header >> magic;
  if (magic.size () < 3 || magic.compare (magic.size () - 3, 3, "OFF") != 0)
    throw SurfaceError (path + ": not an OFF file (first token is '" + magic + "')");
  long nv = -1, nf = -1;
  if (!(header >> nv >> nf))
  {
    if (!nextDataLine (in, line))
      throw SurfaceError (path + ": missing vertex and face counts");
    std::istringstream counts (line);
    counts >> nv >> nf;
  }
  if (nv < 0 || nf < 0)
    throw SurfaceError (path + ": invalid vertex/face counts");
  // At least "0 0 0" per vertex and one character per face: a lying header is refused
  // before anything is allocated for it.
  const auto position = static_cast<std::uint64_t> (std::max<std::streamoff> (in.tellg (), 0));
  const auto size = detail::fileSizeOrThrow (path);
  detail::checkClaimedCounts (path, static_cast<std::uint64_t> (nv), static_cast<std::uint64_t> (nf), 5.0, 1.0,
                              size - std::min (position, size), max_vertices);
  std::vector<Eigen::Vector3d> points (static_cast<std::size_t> (nv));
  for (long i = 0; i < nv; ++i)
  {
    if (!nextDataLine (in, line))
      throw SurfaceError (path + ": file ends after " + std::to_string (i) + " of " + std::to_string (nv) +
                          " vertices");
    Eigen::Vector3d p;
    if (!readPoint (line.c_str (), p))
      throw SurfaceError (path + ": vertex " + std::to_string (i) + " does not have three coordinates");
    points[static_cast<std::size_t> (i)] = p;
  }
  std::vector<std::vector<long>> polygons (static_cast<std::size_t> (nf));
  for (long f = 0; f < nf; ++f)
  {
    if (!nextDataLine (in, line))
      throw SurfaceError (path + ": file ends after " + std::to_string (f) + " of " + std::to_string (nf) +
                          " faces");
    // strtol rather than a string stream per line: a stream's construction was most of reading faces.
    const char* text = line.c_str ();
    char* end = nullptr;
    const long n = std::strtol (text, &end, 10);
    auto& poly = polygons[static_cast<std::size_t> (f)];
    for (long k = 0; k < n; ++k)
    {
      text = end;
      const long v = std::strtol (text, &end, 10);
      if (end == text)
        throw SurfaceError (path + ": face " + std::to_string (f) + " lists fewer than " + std::to_string (n) +
                            " vertices");
      poly.push_back (v);
    }
  }
  return assemble (path, points, polygons);
}

/** An OBJ face corner ("v", "v/vt", "v//vn", "v/vt/vn"; negative counts from the end) as a 0-based index. */
long
objVertexIndex (const std::string& path, long line_no, const std::string& token, std::size_t vertices)
{
  const std::string number = token.substr (0, token.find ('/'));
  char* end = nullptr;
  const long idx = std::strtol (number.c_str (), &end, 10);
  if (number.empty () || *end != '\0')
    throw SurfaceError (path + ":" + std::to_string (line_no) + ": face corner '" + token + "' is not a vertex index");
  return idx < 0 ? static_cast<long> (vertices) + idx : idx - 1;
}

Surface
readObj (const std::string& path, std::size_t max_vertices)
{
  auto in = openOrThrow (path);
  std::vector<Eigen::Vector3d> points;
  std::vector<std::vector<long>> polygons;
  std::string line;
  long line_no = 0;
  while (std::getline (in, line))
  {
    ++line_no;
    std::istringstream ls (line);
    std::string tag;
    ls >> tag;
    if (tag == "v")
    {
      Eigen::Vector3d p;
      if (!readPoint (line.c_str () + line.find ('v') + 1, p))
        throw SurfaceError (path + ":" + std::to_string (line_no) + ": vertex without three coordinates");
      points.push_back (p);
      if (points.size () > max_vertices)
        throw SurfaceError (path + ": more than " + std::to_string (max_vertices) +
                            " vertices, the limit (raise it with --max-vertices)");
    }
    else if (tag == "f")
    {
      std::vector<long> poly;
      std::string token;
      while (ls >> token)
        poly.push_back (objVertexIndex (path, line_no, token, points.size ()));
      polygons.push_back (std::move (poly));
    }
  }
  return assemble (path, points, polygons);
}

Surface
readPcd (const std::string& path, std::size_t max_vertices)
{
  const auto raw = detail::readPcdFile (path, max_vertices);
  return assemble (path, raw.points, raw.polygons);
}

Surface
readPly (const std::string& path, std::size_t max_vertices)
{
  const auto raw = detail::readPlyFile (path, max_vertices);
  return assemble (path, raw.points, raw.polygons);
}

} // namespace

Surface
readSurfaceUnchecked (const std::string& path, std::size_t max_vertices)
{
  {
    std::ifstream probe (path);
    if (!probe)
      throw SurfaceError (path + ": cannot open file for reading");
    if (probe.peek () == std::ifstream::traits_type::eof ())
      throw SurfaceError (path + ": empty file");
  }
  const std::string ext = lowerExtension (path);
  if (ext == "off")
    return readOff (path, max_vertices);
  if (ext == "obj")
    return readObj (path, max_vertices);
  if (ext == "ply")
    return readPly (path, max_vertices);
  if (ext == "pcd")
    return readPcd (path, max_vertices);
  throw SurfaceError (path + ": unknown surface format '." + ext + "' (expected .off, .obj, .ply or .pcd)");
}

Surface
loadSurface (const std::string& path, const ValidationOptions& options, ValidationReport* report)
{
  Surface s = readSurfaceUnchecked (path, options.max_vertices);
  const ValidationReport r = validateSurface (s, options);
  if (report)
    *report = r;
  return s;
}

void
saveOff (const std::string& path, const Surface& surface)
{
  writeFileAtomically (path, [&] (std::ostream& out) { writeOff (out, surface); });
}

void
savePly (const std::string& path, const Surface& surface,
         const Eigen::Matrix<unsigned char, Eigen::Dynamic, 3, Eigen::RowMajor>& rgb)
{
  writeFileAtomically (path, [&] (std::ostream& out) { writePly (out, surface, rgb); });
}

void
writeOff (std::ostream& out, const Surface& surface)
{
  out.precision (9);
  out << "OFF\n" << surface.numVertices () << ' ' << surface.numFaces () << " 0\n";
  for (int i = 0; i < surface.numVertices (); ++i)
    out << surface.vertices (i, 0) << ' ' << surface.vertices (i, 1) << ' ' << surface.vertices (i, 2) << '\n';
  for (int f = 0; f < surface.numFaces (); ++f)
    out << "3 " << surface.faces (f, 0) << ' ' << surface.faces (f, 1) << ' ' << surface.faces (f, 2) << '\n';
}

void
writePly (std::ostream& out, const Surface& surface,
          const Eigen::Matrix<unsigned char, Eigen::Dynamic, 3, Eigen::RowMajor>& rgb)
{
  const bool colours = rgb.rows () == surface.numVertices () && rgb.rows () > 0;
  out.precision (9);
  out << "ply\nformat ascii 1.0\nelement vertex " << surface.numVertices ()
      << "\nproperty float x\nproperty float y\nproperty float z\n";
  if (colours)
    out << "property uchar red\nproperty uchar green\nproperty uchar blue\n";
  out << "element face " << surface.numFaces () << "\nproperty list uchar int vertex_indices\nend_header\n";
  for (int i = 0; i < surface.numVertices (); ++i)
  {
    out << surface.vertices (i, 0) << ' ' << surface.vertices (i, 1) << ' ' << surface.vertices (i, 2);
    if (colours)
      out << ' ' << int (rgb (i, 0)) << ' ' << int (rgb (i, 1)) << ' ' << int (rgb (i, 2));
    out << '\n';
  }
  for (int f = 0; f < surface.numFaces (); ++f)
    out << "3 " << surface.faces (f, 0) << ' ' << surface.faces (f, 1) << ' ' << surface.faces (f, 2) << '\n';
}

} // namespace sgsoft
} // namespace pcl
