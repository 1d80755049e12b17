/**
 * \file makehuman_assets.h
 * \brief The MakeHuman (CC0) assets the human generator needs: body mesh, targets, skeleton, skin weights.
 */
#pragma once

#include <pcl_sgsoft/mesh/surface.h>

#include <Eigen/Core>

#include <map>
#include <string>
#include <utility>
#include <vector>

namespace pcl {
namespace sgsoft {

/** \brief A morph target: sparse per-vertex offsets ("vid dx dy dz" lines, 0-based). */
struct MorphTarget
{
  std::vector<int> vertices;
  std::vector<Eigen::Vector3d> offsets;
};

/** \brief One bone of the MakeHuman skeleton. */
struct Bone
{
  std::string name;
  std::string head_joint, tail_joint;
  int parent = -1; ///< index into MakeHumanAssets::bones, -1 for the root
};

/** \brief The body, its rig and its targets, read from a MakeHuman data folder
 * (`3dobjs/base.obj`, `rigs/default.mhskel`, `rigs/default_weights.mhw`, `targets/` and below). */
class MakeHumanAssets
{
public:
  /** \brief Reads the folder. \throws std::runtime_error naming the file that is missing or malformed. */
  explicit MakeHumanAssets (const std::string& folder);

  /** \brief Number of body vertices (the first ones of base.obj; the rest is helper geometry). */
  static constexpr int kBodyVertices = 13380;

  /** \brief All base.obj vertices (body first, then helpers and joint cubes). */
  const Eigen::Matrix<double, Eigen::Dynamic, 3, Eigen::RowMajor>& baseVertices () const { return base_; }
  /** \brief Triangles of the body (each quad split along its 0-2 diagonal), body vertex indices. */
  const Eigen::Matrix<int, Eigen::Dynamic, 3, Eigen::RowMajor>& bodyFaces () const { return faces_; }
  /** \brief Bones in parent-before-child order. */
  const std::vector<Bone>& bones () const { return bones_; }
  /** \brief Vertices whose mean is the named joint. \throws std::runtime_error for an unknown joint. */
  const std::vector<int>& jointVertices (const std::string& joint) const;
  /** \brief Index of a bone by name, -1 if there is none. */
  int boneIndex (const std::string& name) const;
  /** \brief Body vertices x bones skin weights, rows summing to 1 (sparse: per vertex (bone, weight)). */
  const std::vector<std::vector<std::pair<int, double>>>& skinWeights () const { return weights_; }
  /** \brief A target by its path under targets/ without ".target" (for example
   * "bodyshapes/bodyshapes-elvs-man-apple"); read once, then cached. Missing files read as empty
   * targets only when \a optional (MakeHuman's "average" targets are empty by design). */
  const MorphTarget& target (const std::string& relative_path, bool optional = false) const;
  const std::string& folder () const { return folder_; }

private:
  void
  loadBaseMesh (); ///< 3dobjs/base.obj
  void
  loadSkeleton (); ///< rigs/default.mhskel
  void
  loadSkinWeights (); ///< rigs/default_weights.mhw
  std::string folder_;
  Eigen::Matrix<double, Eigen::Dynamic, 3, Eigen::RowMajor> base_;
  Eigen::Matrix<int, Eigen::Dynamic, 3, Eigen::RowMajor> faces_;
  std::vector<Bone> bones_;
  std::map<std::string, std::vector<int>> joints_;
  std::vector<std::vector<std::pair<int, double>>> weights_;
  mutable std::map<std::string, MorphTarget> targets_;
};

} // namespace sgsoft
} // namespace pcl
