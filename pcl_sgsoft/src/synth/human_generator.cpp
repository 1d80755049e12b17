#include <pcl_sgsoft/synth/human_generator.h>

#include <algorithm>
#include <fstream>
#include <cmath>
#include <stdexcept>

namespace pcl {
namespace sgsoft {
namespace {

constexpr double kPi = 3.14159265358979323846;

/** MakeHuman's three-way split of a [0, 1] slider into min / average / max weights. */
struct ThreeWay
{
  double low, average, high;
};
ThreeWay
threeWay (double value)
{
  const double low = std::max (0.0, 1.0 - 2.0 * value), high = std::max (0.0, 2.0 * value - 1.0);
  return {low, 1.0 - low - high, high};
}

double
clamp01 (double x)
{
  return std::min (1.0, std::max (0.0, x));
}

bool
isRightSide (const std::string& bone)
{
  return bone.size () > 2 && bone.compare (bone.size () - 2, 2, ".R") == 0;
}

} // namespace

std::vector<std::pair<std::string, double>>
macroTargets (const HumanShape& s)
{
  const std::pair<const char*, double> gender[] = {{"female", 1.0 - clamp01 (s.gender)}, {"male", clamp01 (s.gender)}};
  const double old = std::min (1.0, std::max (0.0, 2.0 * s.age - 1.0)); // adults: young at 0.5, old at 1
  const std::pair<const char*, double> age[] = {{"young", 1.0 - old}, {"old", old}};
  const ThreeWay m = threeWay (clamp01 (s.muscle)), w = threeWay (clamp01 (s.weight));
  const std::pair<const char*, double> muscle[] = {{"minmuscle", m.low}, {"averagemuscle", m.average}, {"maxmuscle", m.high}};
  const std::pair<const char*, double> weight[] = {{"minweight", w.low}, {"averageweight", w.average}, {"maxweight", w.high}};
  const double h = clamp01 (s.height), p = clamp01 (s.proportions);
  const std::pair<const char*, double> height[] = {{"minheight", std::max (0.0, 1.0 - 2.0 * h)},
                                                   {"maxheight", std::max (0.0, 2.0 * h - 1.0)}};
  const std::pair<const char*, double> proportion[] = {{"uncommonproportions", std::max (0.0, 1.0 - 2.0 * p)},
                                                       {"idealproportions", std::max (0.0, 2.0 * p - 1.0)}};
  const double ethnic_sum = std::max (1e-9, s.african + s.asian + s.caucasian);
  const std::pair<const char*, double> ethnic[] = {
      {"african", s.african / ethnic_sum}, {"asian", s.asian / ethnic_sum}, {"caucasian", s.caucasian / ethnic_sum}};

  std::vector<std::pair<std::string, double>> out;
  auto add = [&] (std::string path, double weight_value) {
    if (weight_value > 1e-6)
      out.emplace_back (std::move (path), weight_value);
  };
  for (const auto& g : gender)
    for (const auto& a : age)
    {
      for (const auto& e : ethnic)
        add (std::string ("macrodetails/") + e.first + "-" + g.first + "-" + a.first, e.second * g.second * a.second);
      for (const auto& mu : muscle)
        for (const auto& we : weight)
        {
          const std::string stem = std::string (g.first) + "-" + a.first + "-" + mu.first + "-" + we.first;
          const double base = g.second * a.second * mu.second * we.second;
          add ("macrodetails/universal-" + stem, base);
          for (const auto& he : height)
            add ("macrodetails/height/" + stem + "-" + he.first, base * he.second);
          for (const auto& pr : proportion)
            add ("macrodetails/proportions/" + stem + "-" + pr.first, base * pr.second);
        }
    }
  for (const auto& [path, value] : s.extra_targets)
    add (path, value);
  return out;
}

const std::vector<JointRange>&
defaultJointRanges ()
{
  // Degrees: (flexion, abduction, twist). Negative flexion moves a bone forward (bending the
  // trunk, lifting an arm or thigh to the front); knees only bend backward, elbows only forward.
  static const std::vector<JointRange> ranges = {
      {{"spine05", "spine04", "spine03", "spine02", "spine01"}, {-12, -6, -8}, {5, 6, 8}},
      {{"neck01", "neck02", "neck03"}, {-12, -8, -15}, {8, 8, 15}},
      {{"head"}, {-15, -10, -25}, {15, 10, 25}},
      {{"clavicle.L", "clavicle.R"}, {-10, -10, 0}, {10, 15, 0}},
      {{"upperarm01.L", "upperarm01.R"}, {-80, -35, -30}, {40, 60, 30}},
      {{"lowerarm01.L", "lowerarm01.R"}, {-120, 0, -30}, {0, 0, 30}},
      {{"wrist.L", "wrist.R"}, {-40, -20, 0}, {40, 20, 0}},
      {{"upperleg01.L", "upperleg01.R"}, {-80, -10, -20}, {20, 25, 20}},
      {{"lowerleg01.L", "lowerleg01.R"}, {0, 0, 0}, {90, 0, 0}},
      {{"foot.L", "foot.R"}, {-25, -10, 0}, {25, 10, 0}},
  };
  return ranges;
}

HumanPose
readBvhPose (const std::string& path, int frame)
{
  std::ifstream in (path);
  if (!in)
    throw std::runtime_error (path + ": cannot open BVH file");
  struct Joint
  {
    std::string name;
    std::vector<std::string> channels;
  };
  std::vector<Joint> joints;
  std::string token;
  int frames = 0;
  while (in >> token)
  {
    if (token == "ROOT" || token == "JOINT")
    {
      joints.emplace_back ();
      in >> joints.back ().name;
    }
    else if (token == "CHANNELS")
    {
      int n = 0;
      if (joints.empty () || !(in >> n) || n < 0 || n > 6)
        throw std::runtime_error (path + ": malformed CHANNELS line");
      joints.back ().channels.resize (static_cast<std::size_t> (n));
      for (auto& c : joints.back ().channels)
        in >> c;
    }
    else if (token == "Frames:")
      in >> frames;
    else if (token == "Time:")
    {
      double frame_time;
      in >> frame_time;
      break; // the values follow
    }
  }
  if (joints.empty () || frames < 1)
    throw std::runtime_error (path + ": no joints or no frames (not a BVH file?)");
  if (frame < 0 || frame >= frames)
    throw std::runtime_error (path + ": frame " + std::to_string (frame) + " asked of " + std::to_string (frames));
  std::size_t per_frame = 0;
  for (const auto& j : joints)
    per_frame += j.channels.size ();
  std::vector<double> values (per_frame);
  for (int f = 0; f <= frame; ++f)
    for (double& v : values)
      if (!(in >> v))
        throw std::runtime_error (path + ": frame " + std::to_string (f) + " has fewer than " + std::to_string (per_frame) + " values");
  // BVH files from MakeHuman are z-up with the body facing -y; MakeHuman meshes are y-up facing +z.
  Eigen::Matrix3d to_mesh;
  to_mesh << 1, 0, 0, 0, 0, 1, 0, -1, 0;
  HumanPose pose;
  std::size_t k = 0;
  for (std::size_t j = 0; j < joints.size (); ++j)
  {
    Eigen::Matrix3d r = Eigen::Matrix3d::Identity ();
    for (const auto& c : joints[j].channels)
    {
      const double v = values[k++];
      const double radians = v * kPi / 180.0;
      if (c == "Xrotation")
        r = r * Eigen::AngleAxisd (radians, Eigen::Vector3d::UnitX ()).toRotationMatrix ();
      else if (c == "Yrotation")
        r = r * Eigen::AngleAxisd (radians, Eigen::Vector3d::UnitY ()).toRotationMatrix ();
      else if (c == "Zrotation")
        r = r * Eigen::AngleAxisd (radians, Eigen::Vector3d::UnitZ ()).toRotationMatrix ();
    }
    if (j == 0)
      continue; // the root's rotation only orients the whole body
    pose.rotations[joints[j].name] = to_mesh * r * to_mesh.transpose ();
  }
  return pose;
}

HumanGenerator::HumanGenerator (std::shared_ptr<const MakeHumanAssets> assets) : assets_ (std::move (assets))
{
  if (!assets_)
    throw std::invalid_argument ("HumanGenerator: no MakeHuman assets");
}

Eigen::Matrix<double, Eigen::Dynamic, 3, Eigen::RowMajor>
HumanGenerator::shapedVertices (const HumanShape& shape) const
{
  Eigen::Matrix<double, Eigen::Dynamic, 3, Eigen::RowMajor> v = assets_->baseVertices ();
  for (const auto& [path, weight] : macroTargets (shape))
  {
    // Average-muscle / average-weight universal targets are empty by design, so those may be missing.
    const bool optional = path.find ("averagemuscle-averageweight") != std::string::npos;
    const MorphTarget& t = assets_->target (path, optional);
    for (std::size_t k = 0; k < t.vertices.size (); ++k)
      v.row (t.vertices[k]) += weight * t.offsets[k].transpose ();
  }
  return v;
}

Surface
HumanGenerator::generate (const HumanShape& shape, const HumanPose& pose) const
{
  const auto shaped = shapedVertices (shape);
  const auto& bones = assets_->bones ();
  auto jointPosition = [&] (const std::string& joint) {
    Eigen::Vector3d p = Eigen::Vector3d::Zero ();
    const auto& ids = assets_->jointVertices (joint);
    for (int id : ids)
      p += shaped.row (id).transpose ();
    return Eigen::Vector3d (p / static_cast<double> (std::max<std::size_t> (1, ids.size ())));
  };

  // Forward kinematics in the rest frame: G_b = G_parent * T(head) * R_b * T(-head).
  std::vector<Eigen::Isometry3d> global (bones.size (), Eigen::Isometry3d::Identity ());
  const Eigen::Vector3d forward = Eigen::Vector3d::UnitZ (); // MakeHuman: y up, z to the front, x to the body's left
  for (std::size_t b = 0; b < bones.size (); ++b)
  {
    Eigen::Isometry3d local = Eigen::Isometry3d::Identity ();
    if (const auto r = pose.rotations.find (bones[b].name); r != pose.rotations.end ())
    {
      const Eigen::Vector3d head = jointPosition (bones[b].head_joint);
      local.linear () = r->second;
      local.translation () = head - r->second * head;
    }
    else if (const auto it = pose.angles.find (bones[b].name); it != pose.angles.end ())
    {
      const Eigen::Vector3d head = jointPosition (bones[b].head_joint);
      Eigen::Vector3d along = jointPosition (bones[b].tail_joint) - head;
      along = along.norm () > 1e-9 ? along.normalized () : Eigen::Vector3d::UnitY ();
      Eigen::Vector3d lateral = forward.cross (along);
      if (lateral.norm () < 0.2) // a bone pointing to the front: use the body's left as lateral
        lateral = Eigen::Vector3d::UnitX () - along.dot (Eigen::Vector3d::UnitX ()) * along;
      lateral.normalize ();
      const Eigen::Vector3d across = along.cross (lateral).normalized ();
      // Right-side bones are the mirror images of left-side ones: abduction and twist change sign.
      const double side = isRightSide (bones[b].name) ? -1.0 : 1.0;
      const Eigen::Vector3d a = it->second;
      const Eigen::Matrix3d r = (Eigen::AngleAxisd (a[0], lateral) * Eigen::AngleAxisd (side * a[1], across) *
                                 Eigen::AngleAxisd (side * a[2], along))
                                    .toRotationMatrix ();
      local.linear () = r;
      local.translation () = head - r * head;
    }
    global[b] = bones[b].parent >= 0 ? global[static_cast<std::size_t> (bones[b].parent)] * local : local;
  }

  Surface out;
  const int n = MakeHumanAssets::kBodyVertices;
  out.vertices.resize (n, 3);
  const auto& weights = assets_->skinWeights ();
  for (int i = 0; i < n; ++i)
  {
    const Eigen::Vector3d rest = shaped.row (i).transpose ();
    Eigen::Vector3d p = Eigen::Vector3d::Zero ();
    for (const auto& [bone, w] : weights[static_cast<std::size_t> (i)])
      p += w * (global[static_cast<std::size_t> (bone)] * rest);
    out.vertices.row (i) = p.transpose ();
  }
  out.faces = assets_->bodyFaces ();
  out.origin = "MakeHuman generator";
  out.original_index.resize (static_cast<std::size_t> (n));
  for (int i = 0; i < n; ++i)
    out.original_index[static_cast<std::size_t> (i)] = i;
  return out;
}

void
drawEthnicityAndBodyShapes (HumanShape& s, std::mt19937_64& rng, double max_weight)
{
  std::uniform_real_distribution<double> u (0.0, 1.0);
  std::exponential_distribution<double> e (1.0);
  s.african = e (rng);
  s.asian = e (rng);
  s.caucasian = e (rng);
  static const char* female_shapes[] = {"apple", "diamond", "full-hourglass", "neat-hourglass", "invert-triangle",
                                        "lean-column", "rectangle", "triangle"};
  static const char* male_shapes[] = {"apple", "invert-triangle", "lean-column", "rectangle", "trapezoid", "triangle"};
  const bool male = s.gender > 0.5;
  const int choices = male ? 6 : 8;
  const int extras = static_cast<int> (u (rng) * 3.0); // 0, 1 or 2 body-shape targets
  for (int k = 0; k < extras; ++k)
  {
    const int pick = std::min (choices - 1, static_cast<int> (u (rng) * choices));
    const std::string name = male ? male_shapes[pick] : female_shapes[pick];
    s.extra_targets["bodyshapes/bodyshapes-elvs-" + std::string (male ? "man-" : "fem-") + name] = max_weight * u (rng);
  }
}

HumanShape
HumanGenerator::randomShape (std::mt19937_64& rng)
{
  std::uniform_real_distribution<double> u (0.0, 1.0);
  HumanShape s;
  s.gender = u (rng);
  s.age = 0.5 + 0.4 * u (rng);
  s.muscle = 0.1 + 0.8 * u (rng);
  s.weight = 0.1 + 0.8 * u (rng);
  s.height = u (rng);
  s.proportions = 0.3 + 0.7 * u (rng);
  drawEthnicityAndBodyShapes (s, rng, 0.7);
  return s;
}

HumanPose
HumanGenerator::randomPose (std::mt19937_64& rng, const std::vector<JointRange>& ranges)
{
  std::uniform_real_distribution<double> u (0.0, 1.0);
  HumanPose pose;
  for (const auto& range : ranges)
    for (const auto& bone : range.bones)
    {
      Eigen::Vector3d a;
      for (int k = 0; k < 3; ++k)
        a[k] = (range.low[k] + (range.high[k] - range.low[k]) * u (rng)) * kPi / 180.0;
      pose.angles[bone] = a;
    }
  return pose;
}

} // namespace sgsoft
} // namespace pcl
