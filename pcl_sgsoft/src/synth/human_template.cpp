#include <pcl_sgsoft/synth/human_template.h>
#include <pcl_sgsoft/atomic_file.h>

#include <pcl_sgsoft/mesh/surface_io.h>
#include <pcl_sgsoft/descriptors/descriptor_matching.h>
#include <pcl_sgsoft/synth/augmentation.h>

#include <filesystem>
#include <fstream>
#include <stdexcept>

namespace fs = std::filesystem;

namespace pcl {
namespace sgsoft {
namespace {

bool
startsWith (const std::string& s, const char* prefix)
{
  return s.rfind (prefix, 0) == 0;
}

void
writeLines (const std::string& path, const std::vector<int>& values)
{
  writeFileAtomically (path, [&] (std::ostream& out) {
    for (int v : values)
      out << v << "\n";
  });
}

std::vector<int>
readLines (const std::string& path, std::size_t expected)
{
  std::ifstream in (path);
  if (!in)
    throw std::runtime_error (path + ": cannot open (rebuild the template)");
  std::vector<int> values;
  for (int v; in >> v;)
    values.push_back (v);
  if (values.size () != expected)
    throw std::runtime_error (path + ": " + std::to_string (values.size ()) + " values, expected " + std::to_string (expected));
  return values;
}

} // namespace

const BodyPartScheme&
bodyPartScheme ()
{
  static const BodyPartScheme scheme = [] {
    BodyPartScheme s;
    s.names = {"head", "neck", "upper_torso", "lower_torso"};
    for (const char* limb : {"upper_arm", "forearm", "hand", "thigh", "shin", "foot"})
      for (const char* side : {".L", ".R"})
        s.names.push_back (std::string (limb) + side);
    s.mirror.resize (s.names.size ());
    for (std::size_t p = 0; p < s.names.size (); ++p)
      s.mirror[p] = p < 4 ? static_cast<int> (p) : static_cast<int> (p % 2 == 0 ? p + 1 : p - 1);
    return s;
  }();
  return scheme;
}

int
bodyPartOfBone (const std::string& bone)
{
  const bool right = bone.size () > 2 && bone.compare (bone.size () - 2, 2, ".R") == 0;
  auto lateral = [&] (int limb) { return 4 + 2 * limb + (right ? 1 : 0); };
  if (startsWith (bone, "neck"))
    return 1;
  if (bone == "spine01" || bone == "spine02" || startsWith (bone, "clavicle") || startsWith (bone, "breast"))
    return 2;
  if (startsWith (bone, "spine") || bone == "root" || startsWith (bone, "pelvis"))
    return 3;
  if (startsWith (bone, "shoulder") || startsWith (bone, "upperarm"))
    return lateral (0);
  if (startsWith (bone, "lowerarm"))
    return lateral (1);
  if (startsWith (bone, "wrist") || startsWith (bone, "finger") || startsWith (bone, "metacarpal"))
    return lateral (2);
  if (startsWith (bone, "upperleg"))
    return lateral (3);
  if (startsWith (bone, "lowerleg"))
    return lateral (4);
  if (startsWith (bone, "foot") || startsWith (bone, "toe"))
    return lateral (5);
  return 0; // head, jaw, eyes, tongue and the facial bones
}

std::vector<int>
skinningPartLabels (const MakeHumanAssets& assets)
{
  const auto& weights = assets.skinWeights ();
  std::vector<int> labels (weights.size ());
  for (std::size_t v = 0; v < weights.size (); ++v)
  {
    int best = weights[v].front ().first;
    double best_w = -1;
    for (const auto& [bone, w] : weights[v])
      if (w > best_w)
      {
        best = bone;
        best_w = w;
      }
    labels[v] = bodyPartOfBone (assets.bones ()[static_cast<std::size_t> (best)].name);
  }
  return labels;
}

std::vector<int>
mirrorSymmetry (const Surface& s)
{
  DescriptorMatrix points = s.vertices.cast<float> ();
  DescriptorMatrix mirrored = points;
  mirrored.col (0) *= -1.0f;
  return exactNearestNeighbours (mirrored, points, DescriptorMetric::Euclidean).index;
}

HumanTemplate
buildHumanTemplate (const HumanGenerator& generator, int vertices)
{
  const Surface rest = generator.generate (HumanShape ());
  const AnchoredSurface full = anchorToItself (rest);
  const AnchoredSurface small = decimate (full, vertices);
  HumanTemplate t;
  t.surface = small.surface;
  t.surface.origin = "MakeHuman template";
  t.body_vertex = small.anchors;
  t.template_of_body = traceAnchors (anchorToItself (small.surface), rest.vertices);
  // Symmetry: the body's exact mirror (MakeHuman's base mesh is symmetric), carried to the template.
  const auto body_mirror = mirrorSymmetry (rest);
  t.symmetry.resize (t.body_vertex.size ());
  for (std::size_t v = 0; v < t.body_vertex.size (); ++v)
    t.symmetry[v] = t.template_of_body[static_cast<std::size_t> (body_mirror[static_cast<std::size_t> (t.body_vertex[v])])];
  const auto body_parts = skinningPartLabels (generator.assets ());
  t.parts.mirror = bodyPartScheme ().mirror;
  t.parts.labels.resize (t.body_vertex.size ());
  for (std::size_t v = 0; v < t.body_vertex.size (); ++v)
    t.parts.labels[v] = body_parts[static_cast<std::size_t> (t.body_vertex[v])];
  return t;
}

void
saveHumanTemplate (const std::string& directory, const HumanTemplate& t)
{
  fs::create_directories (directory);
  const fs::path d (directory);
  saveOff ((d / "template.off").string (), t.surface);
  writeLines ((d / "template.body").string (), t.body_vertex);
  writeLines ((d / "template.parts").string (), t.parts.labels);
  writeLines ((d / "template.sym").string (), t.symmetry);
  writeLines ((d / "template.lookup").string (), t.template_of_body);
}

HumanTemplate
loadHumanTemplate (const std::string& directory)
{
  const fs::path d (directory);
  HumanTemplate t;
  t.surface = readSurfaceUnchecked ((d / "template.off").string ());
  const auto n = static_cast<std::size_t> (t.surface.numVertices ());
  t.body_vertex = readLines ((d / "template.body").string (), n);
  t.parts.labels = readLines ((d / "template.parts").string (), n);
  t.parts.mirror = bodyPartScheme ().mirror;
  t.symmetry = readLines ((d / "template.sym").string (), n);
  t.template_of_body = readLines ((d / "template.lookup").string (), MakeHumanAssets::kBodyVertices);
  return t;
}

} // namespace sgsoft
} // namespace pcl
