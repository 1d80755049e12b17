#include <pcl_sgsoft/synth/body_sampler.h>

#include <Eigen/Geometry>

#include <filesystem>
#include <stdexcept>

namespace pcl {
namespace sgsoft {
namespace {

/** Share of wide poses taken from MakeHuman's BVH pose (the rest come from poseFamilies()). */
constexpr double kBvhShare = 0.08;

// Bone groups of the joint ranges (".L"/".R" pairs share a range, mirrored).
const std::vector<std::string> kSpine{"spine05", "spine04", "spine03", "spine02", "spine01"};
const std::vector<std::string> kNeck{"neck01", "neck02", "neck03"};
const std::vector<std::string> kUpperArms{"upperarm01.L", "upperarm01.R"};
const std::vector<std::string> kForearms{"lowerarm01.L", "lowerarm01.R"};
const std::vector<std::string> kWrists{"wrist.L", "wrist.R"};
const std::vector<std::string> kThighs{"upperleg01.L", "upperleg01.R"};
const std::vector<std::string> kShins{"lowerleg01.L", "lowerleg01.R"};
const std::vector<std::string> kFeet{"foot.L", "foot.R"};

/** Head, neck and wrists as in any relaxed pose. */
std::vector<JointRange>
relaxedExtremities ()
{
  return {{kNeck, {-8, -5, -10}, {6, 5, 10}}, {{"head"}, {-12, -8, -20}, {12, 8, 20}}, {kWrists, {-25, -15, 0}, {25, 15, 0}}};
}

std::vector<JointRange>
withRelaxedExtremities (std::vector<JointRange> ranges)
{
  for (auto& r : relaxedExtremities ())
    ranges.push_back (r);
  return ranges;
}

double
uniform (std::mt19937_64& rng, double lo, double hi)
{
  return std::uniform_real_distribution<double> (lo, hi) (rng);
}

} // namespace

BodyVariety
bodyVarietyFromName (const std::string& name)
{
  if (name == "narrow")
    return BodyVariety::Narrow;
  if (name == "wide")
    return BodyVariety::Wide;
  throw std::invalid_argument ("unknown body variety \"" + name + "\" (narrow or wide)");
}

const std::vector<PoseFamily>&
poseFamilies ()
{
  // Degrees: (flexion, abduction, twist), the conventions of defaultJointRanges(): negative
  // flexion moves a bone forward, positive abduction away from the midline. The rest pose holds
  // the arms about 45 degrees out, so arms hanging down are an abduction of -45 to -25.
  static const std::vector<PoseFamily> families = {
      {"standing, arms down", 0.20,
       withRelaxedExtremities ({{kSpine, {-3, -3, -4}, {3, 3, 4}},
                                {kUpperArms, {-15, -45, -20}, {10, -25, 20}},
                                {kForearms, {-35, 0, -20}, {0, 0, 20}},
                                {kThighs, {-8, -4, -10}, {6, 8, 10}},
                                {kShins, {0, 0, 0}, {12, 0, 0}},
                                {kFeet, {-8, -5, 0}, {8, 5, 0}}})},
      {"walking", 0.14,
       withRelaxedExtremities ({{kSpine, {-3, -2, -5}, {2, 2, 5}},
                                {kUpperArms, {-35, -42, -15}, {30, -25, 15}},
                                {kForearms, {-50, 0, -15}, {-5, 0, 15}},
                                {kThighs, {-35, -3, -8}, {20, 6, 8}},
                                {kShins, {0, 0, 0}, {55, 0, 0}},
                                {kFeet, {-15, -5, 0}, {20, 5, 0}}})},
      {"sitting", 0.10,
       withRelaxedExtremities ({{kSpine, {-8, -3, -5}, {4, 3, 5}},
                                {kUpperArms, {-45, -45, -20}, {5, -15, 20}},
                                {kForearms, {-95, 0, -25}, {-25, 0, 25}},
                                {kThighs, {-100, -5, -15}, {-70, 20, 15}},
                                {kShins, {65, 0, 0}, {105, 0, 0}},
                                {kFeet, {-15, -8, 0}, {15, 8, 0}}})},
      {"crouching", 0.09,
       withRelaxedExtremities ({{kSpine, {-12, -3, -5}, {2, 3, 5}},
                                {kUpperArms, {-65, -40, -20}, {-5, 0, 20}},
                                {kForearms, {-100, 0, -25}, {-15, 0, 25}},
                                {kThighs, {-120, 0, -15}, {-90, 30, 15}},
                                {kShins, {100, 0, 0}, {130, 0, 0}},
                                {kFeet, {-25, -8, 0}, {10, 8, 0}}})},
      {"bending forward", 0.09,
       withRelaxedExtremities ({{kSpine, {-15, -3, -5}, {-6, 3, 5}},
                                {kUpperArms, {-75, -40, -20}, {-15, -5, 20}},
                                {kForearms, {-40, 0, -20}, {0, 0, 20}},
                                {kThighs, {-45, -3, -8}, {-10, 8, 8}},
                                {kShins, {0, 0, 0}, {25, 0, 0}},
                                {kFeet, {-10, -5, 0}, {10, 5, 0}}})},
      {"arms crossed or touching the body", 0.10,
       withRelaxedExtremities ({{kSpine, {-4, -3, -6}, {3, 3, 6}},
                                // Twisting the upper arm inwards (positive) swings the bent forearm across the belly.
                                {kUpperArms, {-40, -55, 50}, {-10, -35, 90}},
                                {kForearms, {-125, 0, -20}, {-80, 0, 20}},
                                {kThighs, {-10, -4, -10}, {6, 8, 10}},
                                {kShins, {0, 0, 0}, {15, 0, 0}},
                                {kFeet, {-8, -5, 0}, {8, 5, 0}}})},
      {"dance-like (every joint over its range)", 0.20, defaultJointRanges ()},
  };
  return families;
}

HumanShape
wideShape (std::mt19937_64& rng)
{
  HumanShape s;
  // Most people read clearly as a man or a woman; a third of the bodies are anywhere between.
  const double g = uniform (rng, 0.0, 1.0);
  s.gender = g < 0.33 ? uniform (rng, 0.0, 0.15) : g < 0.66 ? uniform (rng, 0.85, 1.0) : uniform (rng, 0.0, 1.0);
  s.age = uniform (rng, 0.5, 0.95); // 25 to about 80 years
  s.muscle = uniform (rng, 0.0, 1.0);
  s.weight = uniform (rng, 0.0, 1.0);
  s.height = uniform (rng, 0.0, 1.0);
  s.proportions = uniform (rng, 0.0, 1.0);
  drawEthnicityAndBodyShapes (s, rng, 1.0);
  // Up to four body measurements (girths, limb lengths, distances), each up or down.
  static const char* measures[] = {"bust-circ",       "calf-circ",        "frontchest-dist",  "hips-circ",
                                   "knee-circ",       "lowerarm-length",  "lowerleg-height",  "napetowaist-dist",
                                   "neck-circ",       "shoulder-dist",    "thigh-circ",       "underbust-circ",
                                   "upperarm-circ",   "upperarm-length",  "upperleg-height",  "waist-circ",
                                   "waisttohip-dist"};
  constexpr int measure_count = static_cast<int> (sizeof measures / sizeof measures[0]);
  for (int k = static_cast<int> (uniform (rng, 0.0, 5.0)); k > 0; --k)
  {
    const int pick = std::min (measure_count - 1, static_cast<int> (uniform (rng, 0.0, measure_count)));
    const bool up = uniform (rng, 0.0, 1.0) < 0.5;
    s.extra_targets["measure/measure-" + std::string (measures[pick]) + (up ? "-incr" : "-decr")] = uniform (rng, 0.0, 0.7);
  }
  return s;
}

BodySampler::BodySampler (BodyVariety variety, const std::string& makehuman_dir) : variety_ (variety)
{
  if (variety_ == BodyVariety::Wide)
    bvh_ = readBvhPose ((std::filesystem::path (makehuman_dir) / "poses" / "benchmark.bvh").string ());
}

HumanShape
BodySampler::shape (std::mt19937_64& rng) const
{
  return variety_ == BodyVariety::Narrow ? HumanGenerator::randomShape (rng) : wideShape (rng);
}

HumanPose
BodySampler::pose (std::mt19937_64& rng, std::string* family) const
{
  if (variety_ == BodyVariety::Narrow)
  {
    if (family)
      *family = "dance-like (every joint over its range)";
    return HumanGenerator::randomPose (rng);
  }
  double draw = uniform (rng, 0.0, 1.0);
  if (draw < kBvhShare)
  {
    // The BVH pose part of the way from rest: each joint's rotation scaled by the same factor.
    const double amount = uniform (rng, 0.4, 1.0);
    HumanPose p;
    for (const auto& [bone, r] : bvh_.rotations)
    {
      const Eigen::AngleAxisd a (r);
      p.rotations[bone] = Eigen::AngleAxisd (amount * a.angle (), a.axis ()).toRotationMatrix ();
    }
    if (family)
      *family = "MakeHuman's BVH pose (scaled)";
    return p;
  }
  draw = (draw - kBvhShare) / (1.0 - kBvhShare);
  double total = 0;
  for (const auto& f : poseFamilies ())
    total += f.weight;
  for (const auto& f : poseFamilies ())
  {
    draw -= f.weight / total;
    if (draw < 0 || &f == &poseFamilies ().back ())
    {
      if (family)
        *family = f.name;
      return HumanGenerator::randomPose (rng, f.ranges);
    }
  }
  return HumanPose (); // not reached
}

} // namespace sgsoft
} // namespace pcl
