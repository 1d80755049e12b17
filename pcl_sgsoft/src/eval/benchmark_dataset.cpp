#include <pcl_sgsoft/eval/benchmark_dataset.h>

#include <algorithm>
#include <limits>
#include <filesystem>
#include <fstream>
#include <map>
#include <regex>
#include <stdexcept>

namespace fs = std::filesystem;

namespace pcl {
namespace sgsoft {
namespace {

bool
isMeshFile (const fs::path& p)
{
  const auto ext = p.extension ().string ();
  return ext == ".off" || ext == ".ply" || ext == ".obj";
}

bool
hasMeshes (const fs::path& dir)
{
  if (!fs::is_directory (dir))
    return false;
  for (const auto& e : fs::directory_iterator (dir))
    if (e.is_regular_file () && isMeshFile (e.path ()))
      return true;
  return false;
}

std::string
classOf (const std::string& name)
{
  std::size_t end = name.size ();
  while (end > 0 && std::isdigit (static_cast<unsigned char> (name[end - 1])))
    --end;
  return name.substr (0, end);
}

/** FAUST registrations 000-079 are the training split (subjects 0-7). */
bool
isFaustTraining (const std::string& name)
{
  static const std::regex faust ("tr_reg_(\\d{3})");
  std::smatch m;
  return std::regex_match (name, m, faust) && std::stoi (m[1]) < 80;
}

/** FAUST_a has no .sym.vts; its shapes are FAUST_r's test bodies, whose sym files (on FAUST_r's
 * common points, which sampleID.vts names as FAUST template vertices) give the mirror map. */
void
deriveSymmetricGroundTruth (const fs::path& root, BenchmarkDataset& ds)
{
  if (ds.hasSymmetricGroundTruth ())
    return;
  const fs::path faust_r = root.parent_path ().empty () ? fs::path ("..") / "FAUST_r" : root.parent_path () / "FAUST_r";
  const fs::path corres = faust_r / "vtx_5k" / "corres";
  if (fs::weakly_canonical (faust_r) == fs::weakly_canonical (root) || !fs::exists (corres / "sampleID.vts"))
    return;
  const std::vector<int> sample = readVts ((corres / "sampleID.vts").string ());
  for (auto& shape : ds.shapes)
  {
    const fs::path gt = corres / (shape.name + ".vts"), sym = corres / (shape.name + ".sym.vts");
    if (!fs::exists (gt) || !fs::exists (sym))
      continue;
    shape.derived_sym_gt =
        mirroredTemplateGroundTruth (readVts (shape.gt_path), sample, readVts (gt.string ()), readVts (sym.string ()));
  }
}

std::vector<ShapePair>
pairsWithin (const std::vector<BenchmarkShape>& shapes, bool training)
{
  std::vector<ShapePair> pairs;
  for (int s = 0; s < static_cast<int> (shapes.size ()); ++s)
    for (int t = 0; t < static_cast<int> (shapes.size ()); ++t)
    {
      const auto& a = shapes[static_cast<std::size_t> (s)];
      const auto& b = shapes[static_cast<std::size_t> (t)];
      if (s != t && a.training == training && b.training == training && a.shape_class == b.shape_class)
        pairs.push_back ({s, t});
    }
  return pairs;
}

/** Whether \a dir holds a ground-truth file (.vts). */
bool
hasGroundTruth (const fs::path& dir)
{
  for (const auto& e : fs::directory_iterator (dir))
    if (e.is_regular_file () && e.path ().extension () == ".vts")
      return true;
  return false;
}

} // namespace

BenchmarkDataset
BenchmarkDataset::open (const std::string& dir)
{
  const fs::path root (dir);
  if (!fs::is_directory (root))
    throw std::runtime_error (dir + ": benchmark folder not found");
  fs::path mesh_dir;
  for (const char* sub : {"vtx_5k", "shapes_test", "shapes", "."})
    if (hasMeshes (root / sub))
    {
      mesh_dir = root / sub;
      break;
    }
  if (mesh_dir.empty ())
    throw std::runtime_error (dir + ": no meshes (.off, .ply, .obj) in vtx_5k/, shapes_test/, shapes/ or the folder itself");
  fs::path corres = mesh_dir / "corres";
  if (!fs::is_directory (corres))
    corres = root / "corres";
  if (!fs::is_directory (corres) && hasGroundTruth (mesh_dir))
    corres = mesh_dir; // beside the meshes, as sgsoft_synth --vts writes them
  if (!fs::is_directory (corres))
    throw std::runtime_error (dir + ": no corres/ folder with the ground-truth .vts files, and none beside the meshes");

  BenchmarkDataset ds;
  ds.root = dir;
  ds.name = fs::weakly_canonical (root).filename ().string ();
  std::vector<fs::path> meshes;
  for (const auto& e : fs::directory_iterator (mesh_dir))
    if (e.is_regular_file () && isMeshFile (e.path ()))
      meshes.push_back (e.path ());
  std::sort (meshes.begin (), meshes.end ());
  for (const auto& m : meshes)
  {
    BenchmarkShape shape;
    shape.name = m.stem ().string ();
    shape.mesh_path = m.string ();
    const fs::path gt = corres / (shape.name + ".vts");
    if (!fs::exists (gt))
      continue; // a mesh without ground truth cannot be scored
    shape.gt_path = gt.string ();
    const fs::path sym = corres / (shape.name + ".sym.vts");
    if (fs::exists (sym))
      shape.sym_gt_path = sym.string ();
    shape.shape_class = classOf (shape.name);
    shape.training = isFaustTraining (shape.name);
    ds.shapes.push_back (shape);
  }
  if (ds.shapes.empty ())
    throw std::runtime_error (dir + ": no mesh has a ground-truth file in " + corres.string ());
  deriveSymmetricGroundTruth (root, ds);
  // Class names sort pairs deterministically; numbers inside a class sort naturally.
  std::stable_sort (ds.shapes.begin (), ds.shapes.end (), [] (const BenchmarkShape& a, const BenchmarkShape& b) {
    if (a.shape_class != b.shape_class)
      return a.shape_class < b.shape_class;
    const auto num = [] (const std::string& n) {
      std::size_t i = n.size ();
      while (i > 0 && std::isdigit (static_cast<unsigned char> (n[i - 1])))
        --i;
      return i < n.size () ? std::stol (n.substr (i)) : -1L;
    };
    return num (a.name) < num (b.name);
  });
  return ds;
}

std::vector<int>
mirroredTemplateGroundTruth (const std::vector<int>& template_gt, const std::vector<int>& sample,
                             const std::vector<int>& gt, const std::vector<int>& sym_gt)
{
  if (sample.size () != gt.size () || gt.size () != sym_gt.size ())
    throw std::invalid_argument ("mirroredTemplateGroundTruth: the common-point files differ in length");
  std::map<int, int> common_point_of_vertex;
  for (std::size_t k = 0; k < gt.size (); ++k)
    common_point_of_vertex.emplace (gt[k], static_cast<int> (k));
  std::vector<int> out (template_gt.size (), -1);
  for (std::size_t k = 0; k < sample.size (); ++k)
  {
    const auto mirror = common_point_of_vertex.find (sym_gt[k]);
    const auto line = static_cast<std::size_t> (sample[k]);
    if (mirror == common_point_of_vertex.end () || line >= out.size ())
      continue;
    const auto mirror_line = static_cast<std::size_t> (sample[static_cast<std::size_t> (mirror->second)]);
    if (mirror_line < template_gt.size ())
      out[line] = template_gt[mirror_line];
  }
  return out;
}

std::vector<ShapePair>
BenchmarkDataset::testPairs () const
{
  return pairsWithin (shapes, false);
}

std::vector<ShapePair>
BenchmarkDataset::trainingPairs () const
{
  return pairsWithin (shapes, true);
}

bool
BenchmarkDataset::hasSymmetricGroundTruth () const
{
  return std::any_of (shapes.begin (), shapes.end (),
                      [] (const BenchmarkShape& s) { return !s.sym_gt_path.empty () || !s.derived_sym_gt.empty (); });
}

std::vector<ShapePair>
evenlySpacedPairs (const std::vector<ShapePair>& pairs, int count)
{
  if (count <= 0 || count >= static_cast<int> (pairs.size ()))
    return pairs;
  std::vector<ShapePair> out;
  for (int i = 0; i < count; ++i)
    out.push_back (pairs[static_cast<std::size_t> (static_cast<long> (i) * static_cast<long> (pairs.size ()) / count)]);
  return out;
}

std::vector<long>
readIntegerFile (const std::string& path, const std::string& what)
{
  std::ifstream in (path);
  if (!in)
    throw std::runtime_error (path + ": cannot open " + what);
  std::vector<long> values;
  long v;
  while (in >> v)
    values.push_back (v);
  if (!in.eof ())
    throw std::runtime_error (path + ": line " + std::to_string (values.size () + 1) + " is not an integer");
  return values;
}

std::vector<int>
readVts (const std::string& path)
{
  const auto values = readIntegerFile (path, "ground-truth file");
  if (values.empty ())
    throw std::runtime_error (path + ": empty ground-truth file");
  std::vector<int> idx;
  for (long v : values)
  {
    if (v < 1 || v > std::numeric_limits<int>::max ())
      throw std::runtime_error (path + ": line " + std::to_string (idx.size () + 1) + " holds " + std::to_string (v) +
                                ", not a 1-based .vts vertex index");
    idx.push_back (static_cast<int> (v - 1));
  }
  return idx;
}

} // namespace sgsoft
} // namespace pcl
