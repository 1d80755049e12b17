/**
 * \file human_generator.h
 * \brief A parametric, posable human from the MakeHuman assets: shape sliders, skeleton, skinning.
 */
#pragma once

#include <pcl_sgsoft/mesh/surface.h>
#include <pcl_sgsoft/synth/makehuman_assets.h>

#include <Eigen/Geometry>

#include <cstdint>
#include <map>
#include <memory>
#include <random>
#include <string>
#include <vector>

namespace pcl {
namespace sgsoft {

/** \brief MakeHuman's macro sliders (all in [0, 1], 0.5 = average) plus body-shape targets. */
struct HumanShape
{
  double gender = 0.5;      ///< 0 female, 1 male
  double age = 0.5;         ///< 0.5 = 25 years, 1 = 90 years (adults only: [0.5, 1])
  double muscle = 0.5;
  double weight = 0.5;
  double height = 0.5;
  double proportions = 0.5; ///< < 0.5 uncommon, > 0.5 ideal proportions
  double african = 1.0 / 3, asian = 1.0 / 3, caucasian = 1.0 / 3;
  std::map<std::string, double> extra_targets; ///< target path under targets/ -> weight in [0, 1]
};

/** \brief Rotation of each bone about its head joint, in the bone's anatomical frame. */
struct HumanPose
{
  /** \brief bone name -> (flexion, abduction, twist) in radians. Flexion turns the bone about
   * the lateral axis (positive moves it backward), abduction about the axis across it
   * (positive moves it away from the midline), twist about the bone itself. */
  std::map<std::string, Eigen::Vector3d> angles;
  /** \brief bone name -> rotation about its head joint in the rest frame (MakeHuman axes);
   * takes precedence over angles. This is how BVH poses are applied. */
  std::map<std::string, Eigen::Matrix3d> rotations;
};

/** \brief One frame of a BVH file (such as those in MakeHuman's poses/ folder) as a pose: each joint's rotation
 * channels, composed in the file's channel order, converted from the file's z-up axes to
 * MakeHuman's y-up axes. Joints are matched to bones by name; root translation is ignored.
 * \throws std::runtime_error naming the file for a missing file, a malformed hierarchy or
 * too few values in the frame. */
HumanPose
readBvhPose (const std::string& path, int frame = 0);

/** \brief The range of one joint: (flexion, abduction, twist) lower and upper bounds in degrees. */
struct JointRange
{
  std::vector<std::string> bones; ///< applied to each (".L"/".R" pairs share the range, mirrored)
  Eigen::Vector3d low, high;
};

/** \brief The documented ranges used by randomPose(): spine, neck, head, clavicles, shoulders,
 * elbows, forearm twist, wrists, hips, knees, ankles. */
const std::vector<JointRange>&
defaultJointRanges ();

/** \brief Shapes and poses the MakeHuman body. Vertex i of every result is template vertex i. */
class HumanGenerator
{
public:
  explicit HumanGenerator (std::shared_ptr<const MakeHumanAssets> assets);

  /** \brief The body with the shape applied, in the rest pose (all base vertices: body and helpers). */
  Eigen::Matrix<double, Eigen::Dynamic, 3, Eigen::RowMajor>
  shapedVertices (const HumanShape& shape) const;

  /** \brief The closed triangle surface of \a shape in \a pose (MakeHuman units: decimetres). */
  Surface
  generate (const HumanShape& shape, const HumanPose& pose = HumanPose ()) const;

  /** \brief A random adult: every slider uniform in its range, ethnic mix, up to two body-shape targets. */
  static HumanShape
  randomShape (std::mt19937_64& rng);

  /** \brief A random pose inside \a ranges, mirrored between left and right bones but drawn independently. */
  static HumanPose
  randomPose (std::mt19937_64& rng, const std::vector<JointRange>& ranges = defaultJointRanges ());

  const MakeHumanAssets& assets () const { return *assets_; }

private:
  std::shared_ptr<const MakeHumanAssets> assets_;
};

/** \brief Draws \a shape's ethnic mix and up to two of MakeHuman's body-shape targets for its
 * gender, each weighted up to \a max_weight (randomShape() uses 0.7), always in the same order of
 * draws, so one seed gives one shape. */
void
drawEthnicityAndBodyShapes (HumanShape& shape, std::mt19937_64& rng, double max_weight);

/** \brief The list of macro targets (path, weight) that MakeHuman blends for \a shape. */
std::vector<std::pair<std::string, double>>
macroTargets (const HumanShape& shape);

} // namespace sgsoft
} // namespace pcl
