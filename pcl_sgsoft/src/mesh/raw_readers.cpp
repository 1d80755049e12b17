#include "raw_readers.h"
#include "header_checks.h"

#include <pcl_sgsoft/mesh/surface_error.h>

// liblzf (Debian's liblzf-dev), the LZF that PCL's binary_compressed PCD files use: PCL's own copy
// lives in libpcl_io, which loads VTK and about forty more libraries (0.04 s) into every program.
#include <lzf.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <fstream>
#include <sstream>

namespace pcl {
namespace sgsoft {
namespace detail {
namespace {

/** The file's bytes after its header. */
std::string
bodyOf (const std::string& path, std::uint64_t header_bytes)
{
  std::ifstream in (path, std::ios::binary);
  in.seekg (static_cast<std::streamoff> (header_bytes));
  std::ostringstream s;
  s << in.rdbuf ();
  return s.str ();
}

/** Reads numbers one at a time from a PLY body, ASCII or binary, and says so when it runs out. */
class PlyCursor
{
public:
  PlyCursor (const std::string& path, std::string body, const std::string& format)
    : path_ (path), body_ (std::move (body)), ascii_ (format == "ascii"), swap_ (format == "binary_big_endian"),
      text_ (ascii_ ? body_ : std::string ())
  {}

  double
  read (const std::string& type)
  {
    if (ascii_)
    {
      double v = 0;
      if (!(text_ >> v))
        throw SurfaceError (path_ + ": PLY data ends early or holds a value that is not a number (truncated or corrupt)");
      return v;
    }
    const int bytes = plyTypeBytes (type);
    if (at_ + static_cast<std::size_t> (bytes) > body_.size ())
      throw SurfaceError (path_ + ": PLY data ends early (truncated file)");
    unsigned char raw[8];
    std::memcpy (raw, body_.data () + at_, static_cast<std::size_t> (bytes));
    at_ += static_cast<std::size_t> (bytes);
    if (swap_)
      std::reverse (raw, raw + bytes);
    return decode (type, raw);
  }

private:
  static double
  decode (const std::string& t, const unsigned char* raw)
  {
    auto as = [raw] (auto v) {
      std::memcpy (&v, raw, sizeof v);
      return static_cast<double> (v);
    };
    if (t == "char" || t == "int8") return as (std::int8_t{});
    if (t == "uchar" || t == "uint8") return as (std::uint8_t{});
    if (t == "short" || t == "int16") return as (std::int16_t{});
    if (t == "ushort" || t == "uint16") return as (std::uint16_t{});
    if (t == "int" || t == "int32") return as (std::int32_t{});
    if (t == "uint" || t == "uint32") return as (std::uint32_t{});
    if (t == "float" || t == "float32") return as (float{});
    return as (double{});
  }

  std::string path_, body_;
  bool ascii_, swap_;
  std::istringstream text_;
  std::size_t at_ = 0;
};

/** A list's length, refused when negative, fractional or longer than a face may be. */
long
listLength (const std::string& path, double n, bool face)
{
  // The range first: converting a value outside long's range is undefined.
  if (!(n >= 0 && n <= 1e7) || (face && n > 1000) || n != std::floor (n))
    throw SurfaceError (path + ": PLY list of " + std::to_string (n) + " items (corrupt file)");
  return static_cast<long> (n);
}

void
readPlyElement (const std::string& path, const PlyElement& e, PlyCursor& cursor, RawMesh& mesh)
{
  const bool vertex = e.name == "vertex", face = e.name == "face";
  for (std::uint64_t i = 0; i < e.count; ++i)
  {
    Eigen::Vector3d p = Eigen::Vector3d::Zero ();
    for (const auto& prop : e.properties)
    {
      if (!prop.isList ())
      {
        const double v = cursor.read (prop.type);
        if (vertex && (prop.name == "x" || prop.name == "y" || prop.name == "z"))
          p[prop.name[0] - 'x'] = v;
        continue;
      }
      const bool corners = face && (prop.name == "vertex_indices" || prop.name == "vertex_index");
      const long n = listLength (path, cursor.read (prop.count_type), corners);
      std::vector<long> polygon;
      for (long k = 0; k < n; ++k)
      {
        const double v = cursor.read (prop.type);
        if (corners)
          polygon.push_back (v >= -1e15 && v <= 1e15 ? static_cast<long> (v) : -1);
      }
      if (corners)
        mesh.polygons.push_back (std::move (polygon));
    }
    if (vertex)
      mesh.points.push_back (p);
  }
}

/** One field's value of one point from the PCD's bytes (\a raw: size bytes, little-endian). */
double
pcdValue (const std::string& type, std::uint64_t size, const char* raw)
{
  auto as = [raw] (auto v) {
    std::memcpy (&v, raw, sizeof v);
    return static_cast<double> (v);
  };
  if (type == "F")
    return size == 4 ? as (float{}) : as (double{});
  if (type == "I")
    return size == 1 ? as (std::int8_t{}) : size == 2 ? as (std::int16_t{}) : size == 4 ? as (std::int32_t{}) : as (std::int64_t{});
  return size == 1 ? as (std::uint8_t{}) : size == 2 ? as (std::uint16_t{}) : size == 4 ? as (std::uint32_t{}) : as (std::uint64_t{});
}

RawMesh
pcdAscii (const std::string& path, const PcdHeader& h, const std::string& body, const std::vector<std::size_t>& axis_field)
{
  RawMesh mesh;
  std::istringstream text (body);
  std::vector<std::uint64_t> first_value (h.fields.size ());
  std::uint64_t values = 0;
  for (std::size_t f = 0; f < h.fields.size (); ++f)
  {
    first_value[f] = values;
    values += h.counts[f];
  }
  std::vector<double> row (values);
  for (std::uint64_t i = 0; i < h.points; ++i)
  {
    for (auto& v : row)
    {
      std::string token;
      if (!(text >> token))
        throw SurfaceError (path + ": PCD data ends after " + std::to_string (i) + " of " + std::to_string (h.points) + " points");
      v = std::strtod (token.c_str (), nullptr);
    }
    mesh.points.emplace_back (row[first_value[axis_field[0]]], row[first_value[axis_field[1]]], row[first_value[axis_field[2]]]);
  }
  return mesh;
}

/** Points from packed data: \a soa, field by field (binary_compressed), else point by point. */
RawMesh
pcdPacked (const PcdHeader& h, const char* data, const std::vector<std::size_t>& axis_field, bool soa)
{
  RawMesh mesh;
  std::vector<std::uint64_t> offset (h.fields.size ());
  std::uint64_t at = 0;
  for (std::size_t f = 0; f < h.fields.size (); ++f)
  {
    offset[f] = soa ? at * h.points : at;
    at += h.sizes[f] * h.counts[f];
  }
  for (std::uint64_t i = 0; i < h.points; ++i)
  {
    Eigen::Vector3d p;
    for (int k = 0; k < 3; ++k)
    {
      const std::size_t f = axis_field[static_cast<std::size_t> (k)];
      const std::uint64_t stride = soa ? h.sizes[f] * h.counts[f] : h.point_step;
      p[k] = pcdValue (h.types[f], h.sizes[f], data + offset[f] + i * stride);
    }
    mesh.points.push_back (p);
  }
  return mesh;
}

} // namespace

RawMesh
readPlyFile (const std::string& path, std::size_t max_vertices)
{
  const PlyHeader header = checkPlyHeader (path, max_vertices);
  PlyCursor cursor (path, bodyOf (path, header.header_bytes), header.format);
  RawMesh mesh;
  for (const auto& e : header.elements)
    readPlyElement (path, e, cursor, mesh);
  return mesh;
}

RawMesh
readPcdFile (const std::string& path, std::size_t max_vertices)
{
  const PcdHeader h = checkPcdHeader (path, max_vertices);
  std::vector<std::size_t> axis_field;
  for (const char* axis : {"x", "y", "z"})
    axis_field.push_back (static_cast<std::size_t> (std::find (h.fields.begin (), h.fields.end (), axis) - h.fields.begin ()));
  const std::string body = bodyOf (path, h.header_bytes);
  if (h.data == "ascii")
    return pcdAscii (path, h, body, axis_field);
  const std::uint64_t bytes = h.points * h.point_step;
  if (h.data == "binary")
  {
    if (body.size () < bytes)
      throw SurfaceError (path + ": PCD binary data is shorter than its " + std::to_string (h.points) + " points (truncated file)");
    return pcdPacked (h, body.data (), axis_field, false);
  }
  // binary_compressed: two uint32 sizes, then LZF data that unpacks to the fields one after another.
  if (bytes > 0xffffffffull)
    throw SurfaceError (path + ": PCD compressed data of " + std::to_string (bytes) + " bytes, more than LZF can hold");
  std::uint32_t sizes[2];
  std::memcpy (sizes, body.data (), sizeof sizes);
  std::vector<char> unpacked (bytes);
  if (bytes > 0 && lzf_decompress (body.data () + sizeof sizes, sizes[0], unpacked.data (), static_cast<unsigned int> (bytes)) != bytes)
    throw SurfaceError (path + ": PCD compressed data does not unpack to its " + std::to_string (h.points) + " points (corrupt file)");
  return pcdPacked (h, unpacked.data (), axis_field, true);
}

} // namespace detail
} // namespace sgsoft
} // namespace pcl
