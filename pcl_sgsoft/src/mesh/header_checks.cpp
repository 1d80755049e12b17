#include "header_checks.h"

#include <pcl_sgsoft/mesh/surface_error.h>

#include <algorithm>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <limits>
#include <map>
#include <sstream>
#include <vector>

namespace pcl {
namespace sgsoft {
namespace detail {

int
plyTypeBytes (const std::string& type)
{
  static const std::map<std::string, int> sizes{
      {"char", 1},  {"uchar", 1},  {"int8", 1},   {"uint8", 1},   {"short", 2},   {"ushort", 2},
      {"int16", 2}, {"uint16", 2}, {"int", 4},    {"uint", 4},    {"int32", 4},   {"uint32", 4},
      {"float", 4}, {"float32", 4}, {"double", 8}, {"float64", 8}};
  const auto it = sizes.find (type);
  return it == sizes.end () ? 0 : it->second;
}

namespace {


std::uint64_t
parseCount (const std::string& path, const std::string& token, const std::string& what)
{
  // Digits only: stoull would accept "-1" as 2^64 - 1.
  if (token.empty () || token.size () > 19 || token.find_first_not_of ("0123456789") != std::string::npos)
    throw SurfaceError (path + ": " + what + " '" + token + "' is not a count");
  return std::stoull (token);
}

/** One PLY property line into \a e (its name and the fewest bytes it takes). */
void
addPlyProperty (const std::string& path, std::istringstream& line, bool ascii, PlyElement& e)
{
  PlyProperty p;
  std::string type;
  line >> type;
  if (type == "list")
  {
    line >> p.count_type >> p.type >> p.name;
    if (plyTypeBytes (p.count_type) == 0 || plyTypeBytes (p.type) == 0)
      throw SurfaceError (path + ": PLY list property '" + p.name + "' has an unknown type");
    e.min_bytes += ascii ? 2 : plyTypeBytes (p.count_type);
  }
  else
  {
    p.type = type;
    line >> p.name;
    if (plyTypeBytes (type) == 0)
      throw SurfaceError (path + ": PLY property '" + p.name + "' has unknown type '" + type + "'");
    e.min_bytes += ascii ? 2 : plyTypeBytes (type);
  }
  e.properties.push_back (p);
}

/** The PLY header's elements; \a header_bytes receives the header's length. */
std::vector<PlyElement>
readPlyElements (const std::string& path, std::uint64_t& header_bytes, std::string& format)
{
  std::ifstream in (path, std::ios::binary);
  std::string line;
  if (!std::getline (in, line) || line.compare (0, 3, "ply") != 0)
    throw SurfaceError (path + ": not a PLY file (no 'ply' on the first line)");
  std::vector<PlyElement> elements;
  bool ended = false;
  for (int lines = 0; !ended && lines < 10000 && std::getline (in, line); ++lines)
  {
    std::istringstream ls (line);
    std::string keyword;
    ls >> keyword;
    if (keyword == "format")
      ls >> format;
    else if (keyword == "element")
    {
      PlyElement e;
      std::string count;
      ls >> e.name >> count;
      e.count = parseCount (path, count, "PLY element '" + e.name + "' count");
      elements.push_back (e);
    }
    else if (keyword == "property")
    {
      if (elements.empty ())
        throw SurfaceError (path + ": PLY property before any element");
      addPlyProperty (path, ls, format == "ascii", elements.back ());
    }
    else if (keyword == "end_header")
      ended = true;
  }
  if (!ended)
    throw SurfaceError (path + ": PLY header has no end_header line (truncated or not a PLY file)");
  if (format != "ascii" && format != "binary_little_endian" && format != "binary_big_endian")
    throw SurfaceError (path + ": PLY format '" + format + "' is not ascii, binary_little_endian or binary_big_endian");
  header_bytes = static_cast<std::uint64_t> (in.tellg ());
  return elements;
}

/** The PCD header as keyword -> tokens, up to and including DATA. */
std::map<std::string, std::vector<std::string>>
readPcdHeader (const std::string& path, std::uint64_t& header_bytes)
{
  std::ifstream in (path, std::ios::binary);
  std::map<std::string, std::vector<std::string>> header;
  std::string line;
  for (int lines = 0; lines < 1000 && std::getline (in, line); ++lines)
  {
    std::istringstream ls (line);
    std::string keyword, token;
    ls >> keyword;
    if (keyword.empty () || keyword[0] == '#')
      continue;
    auto& tokens = header[keyword];
    while (ls >> token)
      tokens.push_back (token);
    if (keyword == "DATA")
    {
      header_bytes = static_cast<std::uint64_t> (in.tellg ());
      return header;
    }
  }
  throw SurfaceError (path + ": PCD header has no DATA line (truncated or not a PCD file)");
}

/** The one count a PCD header keyword gives (WIDTH, HEIGHT, POINTS). */
std::uint64_t
pcdCount (const std::string& path, const std::map<std::string, std::vector<std::string>>& header, const char* key)
{
  const auto it = header.find (key);
  if (it == header.end () || it->second.size () != 1)
    throw SurfaceError (path + ": PCD header has no " + key + " line");
  return parseCount (path, it->second[0], std::string ("PCD ") + key);
}

/** Bytes of one point, from SIZE and COUNT, after checking they match FIELDS. */
std::uint64_t
pcdPointStep (const std::string& path, const std::map<std::string, std::vector<std::string>>& header)
{
  const auto fields = header.count ("FIELDS") ? header.at ("FIELDS") : std::vector<std::string> ();
  for (const char* axis : {"x", "y", "z"})
    if (std::find (fields.begin (), fields.end (), axis) == fields.end ())
      throw SurfaceError (path + ": PCD file has no '" + axis + "' field (a point cloud needs x, y and z)");
  const auto sizes = header.count ("SIZE") ? header.at ("SIZE") : std::vector<std::string> ();
  auto counts = header.count ("COUNT") ? header.at ("COUNT") : std::vector<std::string> (fields.size (), "1");
  if (sizes.size () != fields.size () || counts.size () != fields.size ())
    throw SurfaceError (path + ": PCD header's SIZE or COUNT does not list one value per field");
  std::uint64_t step = 0;
  for (std::size_t f = 0; f < fields.size (); ++f)
  {
    const auto size = parseCount (path, sizes[f], "PCD field size");
    const auto count = parseCount (path, counts[f], "PCD field count");
    if ((size != 1 && size != 2 && size != 4 && size != 8) || count < 1 || count > 100000)
      throw SurfaceError (path + ": PCD field '" + fields[f] + "' has size " + sizes[f] + " and count " + counts[f]);
    step += size * count;
  }
  return step;
}

/** Checks that binary_compressed data declares the size the header implies and holds its bytes. */
void
checkCompressedSizes (const std::string& path, std::uint64_t header_bytes, std::uint64_t points, std::uint64_t step,
                      std::uint64_t file_size)
{
  std::ifstream in (path, std::ios::binary);
  in.seekg (static_cast<std::streamoff> (header_bytes));
  std::uint32_t sizes[2] = {0, 0};
  in.read (reinterpret_cast<char*> (sizes), sizeof sizes);
  if (!in)
    throw SurfaceError (path + ": PCD compressed data is missing its sizes (truncated file)");
  if (sizes[1] != points * step || sizes[0] > file_size - header_bytes - sizeof sizes)
    throw SurfaceError (path + ": PCD compressed data sizes (" + std::to_string (sizes[0]) + ", " +
                        std::to_string (sizes[1]) + ") do not match the header or the file (truncated or corrupt)");
}

} // namespace

std::uint64_t
fileSizeOrThrow (const std::string& path)
{
  std::error_code error;
  const auto size = std::filesystem::file_size (path, error);
  if (error)
    throw SurfaceError (path + ": cannot read the file's size (" + error.message () + ")");
  return size;
}

void
checkClaimedCounts (const std::string& path, std::uint64_t vertices, std::uint64_t faces, double min_vertex_bytes,
                    double min_face_bytes, std::uint64_t available, std::size_t max_vertices)
{
  if (vertices > max_vertices)
    throw SurfaceError (path + ": the file claims " + std::to_string (vertices) + " vertices, more than the limit of " +
                        std::to_string (max_vertices) + " (raise it with --max-vertices)");
  if (faces > 4 * static_cast<std::uint64_t> (max_vertices))
    throw SurfaceError (path + ": the file claims " + std::to_string (faces) + " faces, more than the limit of " +
                        std::to_string (4 * static_cast<std::uint64_t> (max_vertices)) +
                        " (four per allowed vertex; raise it with --max-vertices)");
  const double needed = static_cast<double> (vertices) * min_vertex_bytes + static_cast<double> (faces) * min_face_bytes;
  if (needed > static_cast<double> (available))
    throw SurfaceError (path + ": the header claims " + std::to_string (vertices) + " vertices and " +
                        std::to_string (faces) + " faces, more than the file's " + std::to_string (available) +
                        " bytes of data can hold (truncated or corrupt file)");
}

PlyHeader
checkPlyHeader (const std::string& path, std::size_t max_vertices)
{
  PlyHeader header;
  header.elements = readPlyElements (path, header.header_bytes, header.format);
  const auto& elements = header.elements;
  const auto header_bytes = header.header_bytes;
  const auto available = fileSizeOrThrow (path) - std::min (header_bytes, fileSizeOrThrow (path));
  const auto vertex = std::find_if (elements.begin (), elements.end (), [] (const PlyElement& e) { return e.name == "vertex"; });
  if (vertex == elements.end ())
    throw SurfaceError (path + ": PLY file has no vertex element");
  for (const char* axis : {"x", "y", "z"})
    if (std::none_of (vertex->properties.begin (), vertex->properties.end (),
                      [axis] (const PlyProperty& p) { return p.name == axis && !p.isList (); }))
      throw SurfaceError (path + ": PLY vertices have no '" + axis + "' property");
  std::uint64_t others = 0;
  double other_bytes = 0;
  for (const auto& e : elements)
    if (&e != &*vertex)
    {
      others += e.count;
      // Even an element without properties must not be claimed in numbers the file cannot hold.
      other_bytes += static_cast<double> (e.count) * std::max (e.min_bytes, 1.0);
    }
  checkClaimedCounts (path, vertex->count, others, std::max (vertex->min_bytes, 1.0), 0.0,
                      available > other_bytes ? available - static_cast<std::uint64_t> (other_bytes) : 0, max_vertices);
  if (other_bytes > static_cast<double> (available))
    throw SurfaceError (path + ": the PLY header claims more elements than the file's " + std::to_string (available) +
                        " bytes of data can hold (truncated or corrupt file)");
  return header;
}

PcdHeader
checkPcdHeader (const std::string& path, std::size_t max_vertices)
{
  std::uint64_t header_bytes = 0;
  const auto header = readPcdHeader (path, header_bytes);
  PcdHeader h;
  h.header_bytes = header_bytes;
  const auto width = pcdCount (path, header, "WIDTH"), height = pcdCount (path, header, "HEIGHT");
  const auto points = header.count ("POINTS") ? pcdCount (path, header, "POINTS") : width * height;
  checkClaimedCounts (path, std::max ({width, height, points}), 0, 0.0, 0.0, 0, max_vertices);
  if (width * height != points)
    throw SurfaceError (path + ": PCD header's WIDTH x HEIGHT (" + std::to_string (width) + " x " + std::to_string (height) +
                        ") is not its POINTS (" + std::to_string (points) + ")");
  const auto step = pcdPointStep (path, header);
  const std::string data = header.at ("DATA").empty () ? "" : header.at ("DATA")[0];
  const auto file_size = fileSizeOrThrow (path);
  const auto available = file_size - std::min (header_bytes, file_size);
  const auto fields = static_cast<double> (header.count ("FIELDS") ? header.at ("FIELDS").size () : 0);
  if (data == "ascii")
    checkClaimedCounts (path, points, 0, 2.0 * fields, 0.0, available, max_vertices);
  else if (data == "binary")
    checkClaimedCounts (path, points, 0, static_cast<double> (step), 0.0, available, max_vertices);
  else if (data == "binary_compressed")
  {
    checkClaimedCounts (path, points, 0, 0.0, 0.0, available, max_vertices);
    checkCompressedSizes (path, header_bytes, points, step, file_size);
  }
  else
    throw SurfaceError (path + ": PCD DATA '" + data + "' is not ascii, binary or binary_compressed");
  h.fields = header.at ("FIELDS");
  h.types = header.count ("TYPE") ? header.at ("TYPE") : std::vector<std::string> ();
  if (h.types.size () != h.fields.size ())
    throw SurfaceError (path + ": PCD header's TYPE does not list one type per field");
  for (std::size_t f = 0; f < h.fields.size (); ++f)
  {
    h.sizes.push_back (std::stoull (header.at ("SIZE")[f]));
    h.counts.push_back (header.count ("COUNT") ? std::stoull (header.at ("COUNT")[f]) : 1);
    const auto& t = h.types[f];
    if (t != "F" && t != "I" && t != "U")
      throw SurfaceError (path + ": PCD field '" + h.fields[f] + "' has type '" + t + "' (F, I or U expected)");
    if (t == "F" && h.sizes[f] != 4 && h.sizes[f] != 8)
      throw SurfaceError (path + ": PCD field '" + h.fields[f] + "' is a float of " + std::to_string (h.sizes[f]) + " bytes");
  }
  h.points = points;
  h.point_step = step;
  h.data = data;
  return h;
}

} // namespace detail
} // namespace sgsoft
} // namespace pcl
