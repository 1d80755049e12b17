#include <pcl_sgsoft/eval/distance_cache.h>
#include <pcl_sgsoft/train/input_cache.h>

#include <filesystem>
#include <sstream>

namespace fs = std::filesystem;

namespace pcl {
namespace sgsoft {
namespace {

/** Inputs before completeShapeInputs(), from the cache or computed and stored. */
ShapeInputs
cachedStoredInputs (const std::string& mesh_path, const Surface& surface, const ShapeInputOptions& o,
                    const std::string& cache_dir)
{
  std::uint64_t key = hashFile (mesh_path);
  for (char c : std::string ("inputs-v2") + std::to_string (o.centres) + "," + std::to_string (o.group_size) + "," +
                    std::to_string (o.ungroup_k) + "," + std::to_string (o.spectral.eigenpairs) + "," +
                    std::to_string (inputChannels (o)) + (o.local.area_weighted ? "" : ",vertex-averaged") +
                    // Clouds: Voronoi-fan Laplacian and propagated normals, each piece oriented
                    // outward on the whole (older cached clouds are stale).
                    (surface.isPointCloud () ? ",cloud-v3" : ""))
    key = (key ^ static_cast<unsigned char> (c)) * 1099511628211ull;
  std::ostringstream name;
  name << fs::path (mesh_path).stem ().string () << '-' << std::hex << key << ".sgi";
  const fs::path file = fs::path (cache_dir) / "inputs" / name.str ();
  if (fs::exists (file))
    return loadShapeInputs (file.string ());
  fs::create_directories (file.parent_path ());
  ShapeInputs in = computeShapeInputs (surface, o);
  in.eigenpairs = Eigenpairs (); // not stored: a later read gives the same
  saveShapeInputs (file.string () + ".part", in);
  fs::rename (file.string () + ".part", file);
  return in;
}

} // namespace

ShapeInputs
cachedShapeInputs (const std::string& mesh_path, const Surface& surface, const ShapeInputOptions& o,
                   const std::string& cache_dir)
{
  if (cache_dir.empty ())
  {
    ShapeInputs in = computeShapeInputs (surface, o);
    in.eigenpairs = Eigenpairs ();
    return in;
  }
  // The cache holds inputs before completeShapeInputs() (orientation channels and centre
  // directions, milliseconds to add; odd local moments kept), so caches made before those
  // options existed stay valid.
  ShapeInputOptions stored = o;
  stored.orientation.pairs.clear ();
  stored.local.odd_moments = true;
  stored.centre_directions = false;
  ShapeInputs in = cachedStoredInputs (mesh_path, surface, stored, cache_dir);
  completeShapeInputs (surface, o, in);
  return in;
}

} // namespace sgsoft
} // namespace pcl
