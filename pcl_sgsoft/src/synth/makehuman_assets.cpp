#include <pcl_sgsoft/synth/makehuman_assets.h>

#include <nlohmann/json.hpp>

#include <fstream>
#include <functional>
#include <sstream>
#include <stdexcept>

namespace pcl {
namespace sgsoft {
namespace {

std::ifstream
openOrThrow (const std::string& path)
{
  std::ifstream in (path);
  if (!in)
    throw std::runtime_error (path + ": cannot open (is --makehuman the MakeHuman data folder?)");
  return in;
}

nlohmann::json
readJson (const std::string& path)
{
  auto in = openOrThrow (path);
  try
  {
    return nlohmann::json::parse (in);
  }
  catch (const std::exception& e)
  {
    throw std::runtime_error (path + ": not valid JSON: " + e.what ());
  }
}

} // namespace

MakeHumanAssets::MakeHumanAssets (const std::string& folder) : folder_ (folder)
{
  loadBaseMesh ();
  loadSkeleton ();
  loadSkinWeights ();
}

void
MakeHumanAssets::loadBaseMesh ()
{
  // base.obj: every vertex (targets and joints refer to helper vertices too), body faces only.
  const std::string obj_path = folder_ + "/3dobjs/base.obj";
  auto obj = openOrThrow (obj_path);
  std::vector<Eigen::Vector3d> v;
  std::vector<Eigen::Vector3i> tri;
  std::string line, group;
  while (std::getline (obj, line))
  {
    if (line.rfind ("v ", 0) == 0)
    {
      std::istringstream s (line.substr (2));
      Eigen::Vector3d p;
      s >> p.x () >> p.y () >> p.z ();
      v.push_back (p);
    }
    else if (line.rfind ("g ", 0) == 0)
      group = line.substr (2);
    else if (line.rfind ("f ", 0) == 0 && group == "body")
    {
      std::istringstream s (line.substr (2));
      std::vector<int> ids;
      std::string token;
      while (s >> token)
        ids.push_back (std::stoi (token.substr (0, token.find ('/'))) - 1);
      for (std::size_t k = 1; k + 1 < ids.size (); ++k)
        tri.emplace_back (ids[0], ids[k], ids[k + 1]);
    }
  }
  if (v.size () < static_cast<std::size_t> (kBodyVertices) || tri.empty ())
    throw std::runtime_error (obj_path + ": expected at least " + std::to_string (kBodyVertices) +
                              " vertices and a \"body\" group, found " + std::to_string (v.size ()) + " vertices and " +
                              std::to_string (tri.size ()) + " body triangles");
  base_.resize (static_cast<Eigen::Index> (v.size ()), 3);
  for (std::size_t i = 0; i < v.size (); ++i)
    base_.row (static_cast<Eigen::Index> (i)) = v[i].transpose ();
  faces_.resize (static_cast<Eigen::Index> (tri.size ()), 3);
  for (std::size_t f = 0; f < tri.size (); ++f)
  {
    if (tri[f].maxCoeff () >= kBodyVertices || tri[f].minCoeff () < 0)
      throw std::runtime_error (obj_path + ": a body face uses a vertex outside the body");
    faces_.row (static_cast<Eigen::Index> (f)) = tri[f].transpose ();
  }
}

void
MakeHumanAssets::loadSkeleton ()
{
  // Bones sorted so that parents come first.
  const std::string skel_path = folder_ + "/rigs/default.mhskel";
  const auto skel = readJson (skel_path);
  for (const auto& [name, ids] : skel.at ("joints").items ())
    joints_[name] = ids.get<std::vector<int>> ();
  std::map<std::string, nlohmann::json> raw;
  for (const auto& [name, b] : skel.at ("bones").items ())
    raw[name] = b;
  std::map<std::string, int> placed;
  std::function<int (const std::string&)> place = [&] (const std::string& name) -> int {
    if (auto it = placed.find (name); it != placed.end ())
      return it->second;
    const auto& b = raw.at (name);
    int parent = -1;
    if (!b.at ("parent").is_null ())
      parent = place (b.at ("parent").get<std::string> ());
    bones_.push_back ({name, b.at ("head").get<std::string> (), b.at ("tail").get<std::string> (), parent});
    return placed[name] = static_cast<int> (bones_.size ()) - 1;
  };
  for (const auto& entry : raw)
    place (entry.first);
  for (const auto& b : bones_)
    if (!joints_.count (b.head_joint) || !joints_.count (b.tail_joint))
      throw std::runtime_error (skel_path + ": bone " + b.name + " names a joint that is not listed");
}

void
MakeHumanAssets::loadSkinWeights ()
{
  // Normalised per body vertex (helper vertices are dropped).
  const std::string weights_path = folder_ + "/rigs/default_weights.mhw";
  const auto weights = readJson (weights_path);
  weights_.assign (kBodyVertices, {});
  for (const auto& [bone, list] : weights.at ("weights").items ())
  {
    const int b = boneIndex (bone);
    if (b < 0)
      throw std::runtime_error (weights_path + ": weights for unknown bone " + bone);
    for (const auto& pair : list)
    {
      const int vid = pair.at (0).get<int> ();
      if (vid >= 0 && vid < kBodyVertices)
        weights_[static_cast<std::size_t> (vid)].emplace_back (b, pair.at (1).get<double> ());
    }
  }
  for (std::size_t i = 0; i < weights_.size (); ++i)
  {
    double sum = 0;
    for (const auto& bw : weights_[i])
      sum += bw.second;
    if (sum <= 0)
      throw std::runtime_error (weights_path + ": body vertex " + std::to_string (i) + " has no skin weight");
    for (auto& bw : weights_[i])
      bw.second /= sum;
  }
}

const std::vector<int>&
MakeHumanAssets::jointVertices (const std::string& joint) const
{
  const auto it = joints_.find (joint);
  if (it == joints_.end ())
    throw std::runtime_error ("MakeHuman skeleton has no joint " + joint);
  return it->second;
}

int
MakeHumanAssets::boneIndex (const std::string& name) const
{
  for (std::size_t b = 0; b < bones_.size (); ++b)
    if (bones_[b].name == name)
      return static_cast<int> (b);
  return -1;
}

const MorphTarget&
MakeHumanAssets::target (const std::string& relative_path, bool optional) const
{
  if (auto it = targets_.find (relative_path); it != targets_.end ())
    return it->second;
  MorphTarget t;
  const std::string path = folder_ + "/targets/" + relative_path + ".target";
  std::ifstream in (path);
  if (!in && !optional)
    throw std::runtime_error (path + ": cannot open target");
  std::string line;
  while (std::getline (in, line))
  {
    if (line.empty () || line[0] == '#')
      continue;
    std::istringstream s (line);
    int vid = -1;
    Eigen::Vector3d d;
    if (!(s >> vid >> d.x () >> d.y () >> d.z ()) || vid < 0 || vid >= base_.rows ())
      throw std::runtime_error (path + ": malformed line \"" + line + "\"");
    t.vertices.push_back (vid);
    t.offsets.push_back (d);
  }
  return targets_[relative_path] = std::move (t);
}

} // namespace sgsoft
} // namespace pcl
