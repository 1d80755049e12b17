#include <pcl_sgsoft/atomic_file.h>
#include <pcl_sgsoft/model/descriptor_file.h>
#include <pcl_sgsoft/point_types.h>

#include "../binary_io.h"

#include <nlohmann/json.hpp>

#include <cstring>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <vector>

namespace pcl {
namespace sgsoft {
namespace {

constexpr char kMagic[8] = {'S', 'G', 'D', 'E', 'S', 'C', '0', '1'};
constexpr int kVersion = 1;

template <typename T>
void
take (const std::string& in, std::size_t& at, T* data, std::size_t count)
{
  if (count > 0) // data may be null for an empty part
    std::memcpy (data, in.data () + at, count * sizeof (T));
  at += count * sizeof (T);
}

std::string
headerOf (const DescriptorFile& d)
{
  const nlohmann::json j{{"format", "sgsoft-descriptors"},
                         {"version", kVersion},
                         {"model", d.model},
                         {"model_file", d.model_file},
                         {"shape", d.shape},
                         {"shape_hash", d.shape_hash},
                         {"vertices", d.descriptors.rows ()},
                         {"file_vertices", d.file_vertices},
                         {"dim", d.descriptors.cols ()},
                         {"basis", d.basis.values.size ()}};
  return j.dump ();
}

std::string
readAll (const std::string& path)
{
  std::ifstream in (path, std::ios::binary);
  if (!in)
    throw std::runtime_error (path + ": cannot open descriptor file");
  std::ostringstream s;
  s << in.rdbuf ();
  return s.str ();
}

/** The header's fields into \a d; returns N, D, K after checking they fit the \a body bytes. */
void
readHeader (const std::string& path, const nlohmann::json& j, std::size_t body, DescriptorFile& d, std::int64_t& n,
            std::int64_t& dim, std::int64_t& k)
{
  if (j.value ("format", "") != "sgsoft-descriptors")
    throw std::runtime_error (path + ": not a pcl_sgsoft descriptor file");
  if (j.value ("version", -1) != kVersion)
    throw std::runtime_error (path + ": descriptor file version " + std::to_string (j.value ("version", -1)) +
                              ", this library reads version " + std::to_string (kVersion) + " (describe the shape again)");
  d.model = j.at ("model").get<std::string> ();
  d.model_file = j.value ("model_file", "");
  d.shape = j.value ("shape", "");
  d.shape_hash = j.value ("shape_hash", std::uint64_t{0});
  d.file_vertices = j.value ("file_vertices", 0);
  n = j.at ("vertices").get<std::int64_t> ();
  dim = j.at ("dim").get<std::int64_t> ();
  k = j.at ("basis").get<std::int64_t> ();
  const bool plausible = n > 0 && n < (1ll << 31) && dim > 0 && dim <= 4096 && k >= 0 && k <= 4096;
  const auto un = static_cast<std::uint64_t> (n), ud = static_cast<std::uint64_t> (dim), uk = static_cast<std::uint64_t> (k);
  const std::uint64_t expected = un * ud * 4 + un * 4 + uk * 8 + un * uk * 8 + (k > 0 ? un * 8 : 0);
  if (!plausible || expected != body)
    throw std::runtime_error (path + ": truncated or corrupt descriptor file (its size does not follow from its header)");
}

} // namespace

bool
isDescriptorFile (const std::string& path)
{
  const std::string ext = kDescriptorFileExtension;
  return path.size () > ext.size () && path.compare (path.size () - ext.size (), ext.size (), ext) == 0;
}

std::uint64_t
fileHash (const std::string& path)
{
  std::ifstream in (path, std::ios::binary);
  if (!in)
    throw std::runtime_error (path + ": cannot open file to hash");
  std::uint64_t h = fnv1a ("");
  std::vector<char> buffer (1 << 16);
  while (in.read (buffer.data (), static_cast<std::streamsize> (buffer.size ())) || in.gcount () > 0)
    h = fnv1a (buffer.data (), static_cast<std::size_t> (in.gcount ()), h);
  return h;
}

void
saveSignaturePcd (const std::string& path, const DescriptorMatrix& descriptors)
{
  constexpr int dim = pcl::SGSoftSignature64::descriptorSize ();
  static_assert (sizeof (pcl::SGSoftSignature64) == dim * sizeof (float), "the point is its descriptor alone");
  if (descriptors.cols () != dim)
    throw std::runtime_error (path + ": a PCD file of pcl::SGSoftSignature64 needs " + std::to_string (dim) +
                              "-dimensional descriptors, these have " + std::to_string (descriptors.cols ()));
  const std::string points = std::to_string (descriptors.rows ());
  writeFileAtomically (
      path,
      [&] (std::ostream& out) {
        out << "# .PCD v0.7 - Point Cloud Data file format\nVERSION 0.7\nFIELDS sgsoft64\nSIZE 4\nTYPE F\nCOUNT " << dim
            << "\nWIDTH " << points << "\nHEIGHT 1\nVIEWPOINT 0 0 0 1 0 0 0\nPOINTS " << points << "\nDATA binary\n";
        // DescriptorMatrix is row-major: point after point, as PCL lays out its binary data.
        out.write (reinterpret_cast<const char*> (descriptors.data ()),
                   static_cast<std::streamsize> (descriptors.size () * sizeof (float)));
      },
      true);
}

void
saveDescriptorFile (const std::string& path, const DescriptorFile& d)
{
  const auto n = static_cast<std::size_t> (d.descriptors.rows ());
  const auto k = d.basis.values.size ();
  if (d.original_index.size () != n ||
      (k > 0 && (static_cast<std::size_t> (d.basis.vectors.rows ()) != n || d.basis.vectors.cols () != k ||
                 static_cast<std::size_t> (d.basis.mass.size ()) != n)))
    throw std::invalid_argument (path + ": descriptors, vertex numbering and basis disagree in size");
  const std::string header = headerOf (d);
  const std::uint64_t header_size = header.size ();
  // Written part by part, the checksum carried along: no copy of the (megabytes of) data.
  writeFileAtomically (
      path,
      [&] (std::ostream& out) {
        std::uint64_t checksum = fnv1a ("");
        const auto part = [&] (const auto* data, std::size_t count) {
          const auto* bytes = reinterpret_cast<const char*> (data);
          const std::size_t size = count * sizeof (*data);
          checksum = fnv1a (bytes, size, checksum);
          out.write (bytes, static_cast<std::streamsize> (size));
        };
        part (kMagic, 8);
        part (&header_size, 1);
        part (header.data (), header.size ());
        part (d.descriptors.data (), static_cast<std::size_t> (d.descriptors.size ())); // row-major (DescriptorMatrix)
        part (d.original_index.data (), n);
        part (d.basis.values.data (), static_cast<std::size_t> (d.basis.values.size ()));
        part (d.basis.vectors.data (), static_cast<std::size_t> (d.basis.vectors.size ()));
        if (k > 0)
          part (d.basis.mass.data (), static_cast<std::size_t> (d.basis.mass.size ()));
        out.write (reinterpret_cast<const char*> (&checksum), sizeof checksum);
      },
      true);
}

DescriptorFile
loadDescriptorFile (const std::string& path)
{
  const std::string bytes = readAll (path);
  std::uint64_t header_size = 0, checksum = 0;
  if (bytes.size () < 24 || bytes.compare (0, 8, kMagic, 8) != 0)
    throw std::runtime_error (path + ": not a pcl_sgsoft descriptor file");
  std::memcpy (&header_size, bytes.data () + 8, 8);
  std::memcpy (&checksum, bytes.data () + bytes.size () - 8, 8);
  if (header_size > bytes.size () - 24 || fnv1a (bytes.data (), bytes.size () - 8) != checksum)
    throw std::runtime_error (path + ": truncated or corrupt descriptor file (checksum mismatch)");
  DescriptorFile d;
  std::int64_t n = 0, dim = 0, k = 0;
  try
  {
    const auto j = nlohmann::json::parse (bytes.substr (16, header_size));
    readHeader (path, j, bytes.size () - 24 - header_size, d, n, dim, k);
  }
  catch (const nlohmann::json::exception& e)
  {
    throw std::runtime_error (path + ": corrupt descriptor file header (" + e.what () + ")");
  }
  std::size_t at = 16 + header_size;
  d.descriptors.resize (n, dim);
  take (bytes, at, d.descriptors.data (), static_cast<std::size_t> (n * dim));
  d.original_index.resize (static_cast<std::size_t> (n));
  take (bytes, at, d.original_index.data (), static_cast<std::size_t> (n));
  d.basis.values.resize (k);
  take (bytes, at, d.basis.values.data (), static_cast<std::size_t> (k));
  d.basis.vectors.resize (k > 0 ? n : 0, k);
  take (bytes, at, d.basis.vectors.data (), static_cast<std::size_t> (k > 0 ? n * k : 0));
  d.basis.mass.resize (k > 0 ? n : 0);
  take (bytes, at, d.basis.mass.data (), static_cast<std::size_t> (k > 0 ? n : 0));
  return d;
}

} // namespace sgsoft
} // namespace pcl
