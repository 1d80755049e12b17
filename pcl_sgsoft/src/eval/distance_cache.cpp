#include <pcl_sgsoft/eval/distance_cache.h>
#include <pcl_sgsoft/model/descriptor_file.h>
#include <pcl_sgsoft/atomic_file.h>
#include <pcl_sgsoft/geodesics/heat_method.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <sstream>
#include <stdexcept>
#include <vector>

namespace fs = std::filesystem;

namespace pcl {
namespace sgsoft {
namespace {

// Bump the version when the solver changes, so stale entries are recomputed.
constexpr char kMagic[8] = {'S', 'G', 'G', 'E', 'O', 'D', '0', '2'};

struct Header
{
  char magic[8];
  std::uint64_t key;
  std::int64_t rows, cols;
  float scale; // distance = q * scale
};

std::shared_ptr<DistanceMatrix>
readCached (const fs::path& file, std::uint64_t key, int n)
{
  std::ifstream in (file, std::ios::binary);
  if (!in)
    return nullptr;
  Header h{};
  in.read (reinterpret_cast<char*> (&h), sizeof h);
  if (!in || std::string (h.magic, 8) != std::string (kMagic, 8) || h.key != key || h.rows != n || h.cols != n)
    return nullptr; // stale or foreign file: recompute
  std::vector<std::uint16_t> q (static_cast<std::size_t> (n) * static_cast<std::size_t> (n));
  in.read (reinterpret_cast<char*> (q.data ()), static_cast<std::streamsize> (q.size () * sizeof (std::uint16_t)));
  if (!in)
    return nullptr;
  auto d = std::make_shared<DistanceMatrix> (n, n);
  float* out = d->data ();
  for (std::size_t i = 0; i < q.size (); ++i)
    out[i] = static_cast<float> (q[i]) * h.scale;
  return d;
}

/** Quantises \a d to 16 bits of its maximum, in place, and returns the codes. */
std::vector<std::uint16_t>
quantise (DistanceMatrix& d, float& scale)
{
  if (!d.allFinite ())
    throw std::runtime_error ("geodesic distances are not all finite (unreachable vertices?)");
  scale = std::max (d.maxCoeff (), 1e-30f) / 65535.0f;
  std::vector<std::uint16_t> q (static_cast<std::size_t> (d.size ()));
  float* v = d.data ();
  for (std::size_t i = 0; i < q.size (); ++i)
  {
    q[i] = static_cast<std::uint16_t> (std::lround (std::max (0.0f, v[i]) / scale));
    v[i] = static_cast<float> (q[i]) * scale; // so fresh and cached results are identical
  }
  return q;
}

void
writeCached (const fs::path& file, std::uint64_t key, std::int64_t n, const std::vector<std::uint16_t>& q, float scale)
{
  fs::create_directories (file.parent_path ());
  Header h{};
  std::copy (kMagic, kMagic + 8, h.magic);
  h.key = key;
  h.rows = n;
  h.cols = n;
  h.scale = scale;
  writeFileAtomically (
      file.string (),
      [&] (std::ostream& out) {
        out.write (reinterpret_cast<const char*> (&h), sizeof h);
        out.write (reinterpret_cast<const char*> (q.data ()), static_cast<std::streamsize> (q.size () * sizeof (std::uint16_t)));
      },
      true);
}

} // namespace

std::uint64_t
hashFile (const std::string& path)
{
  return fileHash (path); // the same FNV-1a as descriptor files, so cache keys stay as they were
}

GeodesicDistanceCache::GeodesicDistanceCache (std::string directory) : directory_ (std::move (directory)) {}

std::shared_ptr<const DistanceMatrix>
GeodesicDistanceCache::allPairs (const std::string& mesh_path, const Surface& surface, const Progress& progress) const
{
  const int n = surface.numVertices ();
  // The key covers the file's bytes and the vertex count after repairs.
  const std::uint64_t key = hashFile (mesh_path) ^ (static_cast<std::uint64_t> (n) * 0x9e3779b97f4a7c15ull);
  fs::path file;
  if (!directory_.empty ())
  {
    std::ostringstream name;
    name << fs::path (mesh_path).stem ().string () << '-' << std::hex << std::setw (16) << std::setfill ('0') << key
         << ".sgd";
    file = fs::path (directory_) / "geodesics" / name.str ();
    if (auto cached = readCached (file, key, n))
      return cached;
  }
  const HeatMethodGeodesics solver (surface);
  auto d = std::make_shared<DistanceMatrix> (n, n);
  for (int s = 0; s < n; ++s)
  {
    d->row (s) = solver.distancesFrom (s).cast<float> ().transpose ();
    if (progress && (s % 250 == 0 || s + 1 == n))
      progress (s + 1, n);
  }
  float scale = 0;
  std::vector<std::uint16_t> codes;
  try
  {
    codes = quantise (*d, scale);
  }
  catch (const std::exception& e)
  {
    throw std::runtime_error (mesh_path + ": " + e.what ());
  }
  if (!file.empty ())
    writeCached (file, key, n, codes, scale);
  return d;
}

} // namespace sgsoft
} // namespace pcl
