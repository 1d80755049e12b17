/**
 * \file body_sampler.h
 * \brief Random bodies for training and benchmarks: shapes and poses drawn from one of two
 * documented distributions.
 */
#pragma once

#include <pcl_sgsoft/synth/human_generator.h>

#include <random>
#include <string>
#include <vector>

namespace pcl {
namespace sgsoft {

/** \brief Which distribution random bodies come from. */
enum class BodyVariety
{
  /** The distribution the shipped models were trained on: HumanGenerator::randomShape() and
   * HumanGenerator::randomPose() (sliders over most of their ranges, gender uniform, dance-like
   * joint angles everywhere in defaultJointRanges()). Kept so that existing sets rebuild as they were. */
  Narrow,
  /** Bodies as varied as real people (poseFamilies(), wideShape()): every slider over its full
   * range with gender mostly clearly male or female, body-shape and measurement targets, and the
   * poses real scans are full of (standing with arms down, walking, sitting, crouching, bending,
   * arms crossed or touching the body) beside dance-like ones and MakeHuman's BVH pose. */
  Wide
};

/** \brief "narrow" or "wide". \throws std::invalid_argument for another name */
BodyVariety
bodyVarietyFromName (const std::string& name);

/** \brief A family of poses: joint ranges (see randomPose()) and how often it is drawn. */
struct PoseFamily
{
  std::string name;
  double weight = 1.0;
  std::vector<JointRange> ranges;
};

/** \brief The pose families of BodyVariety::Wide (their weights sum to the share of poses not
 * taken from the BVH file). */
const std::vector<PoseFamily>&
poseFamilies ();

/** \brief A random adult over the full slider ranges (see BodyVariety::Wide). */
HumanShape
wideShape (std::mt19937_64& rng);

/** \brief Draws shapes and poses of one variety. */
class BodySampler
{
public:
  /** \param makehuman_dir the MakeHuman folder (its poses/benchmark.bvh joins the wide poses). */
  BodySampler (BodyVariety variety, const std::string& makehuman_dir);

  HumanShape
  shape (std::mt19937_64& rng) const;

  /** \brief A pose; \a family (when given) receives the name of the family it came from. */
  HumanPose
  pose (std::mt19937_64& rng, std::string* family = nullptr) const;

private:
  BodyVariety variety_;
  HumanPose bvh_; // MakeHuman's shipped BVH pose, scaled towards rest when drawn
};

} // namespace sgsoft
} // namespace pcl
