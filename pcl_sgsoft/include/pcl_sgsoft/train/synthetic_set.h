/**
 * \file synthetic_set.h
 * \brief The synthetic training set: random MakeHuman bodies in topological variants, each
 * vertex anchored to the MakeHuman template (the paper's zero-shot protocol, with MakeHuman
 * standing in for SMPL).
 */
#pragma once

#include <pcl_sgsoft/train/training_data.h>

#include <cstdint>
#include <string>
#include <vector>

namespace pcl {
namespace sgsoft {

struct SyntheticSetOptions
{
  std::string makehuman_dir; ///< the MakeHuman data folder
  std::string directory;     ///< where the template and the shapes are written (resumable)
  int bodies = 200;          ///< random base shapes (shape and pose)
  int variants = 12;         ///< topological variants of each body (see variantKind())
  int validation_bodies = 0; ///< further bodies, generated the same way, held back for validation
  int template_vertices = 5000;
  std::uint64_t seed = 1;
  /** Shapes and poses of the bodies: "narrow" (the shipped models' sets, the default so that
   * existing configurations rebuild the same files) or "wide" (see BodyVariety). */
  std::string body_variety = "narrow";
  /** Further virtual scans of each body beyond its variants (named bodyNNNN_sKK, so the
   * variants' files stay as they are): what one-sided input training needs more of than the
   * two scans among the sixteen variant kinds. 0 = none. Like every file of the set they are
   * kept once built: other \a scans settings need another set directory. */
  int scan_variants = 0;
  TrainingScanOptions scans; ///< how many sensors those further scans use
};

/** \brief What variant \a k of a body is. Variants cycle through sixteen kinds: isotropic
 * remeshing, decimation, a noisy point cloud, remeshing with a plane cut and jitter,
 * decimation with jitter, a noisy partial point cloud, a geodesic-ball cut, a coarse
 * remeshing, remeshing then decimation (uneven triangles), rotation with anisotropic scaling,
 * twice anisotropic remeshing (stretched triangles, uneven density, see remeshAnisotropic()),
 * twice graded remeshing (density growing across the body, see remeshGraded()) and twice a
 * virtual scan (randomTrainingScan()). Sets of at most fourteen variants are as they were. */
std::string
variantKind (int k);

/** \brief One file of the set: a mesh (or cloud) and one template vertex per line. */
struct SyntheticShapeFile
{
  std::string name, mesh_path, anchors_path;
  bool validation = false;
};

/** \brief Builds (or completes) the set on disk: template files, then every body and variant.
 * Reruns skip what exists, so a killed build resumes. When \a input_options is given the
 * per-shape network inputs are cached too (in \a cache_dir). Progress goes to stderr. */
std::vector<SyntheticShapeFile>
buildSyntheticSet (const SyntheticSetOptions& options, const ShapeInputOptions* input_options = nullptr,
                   const std::string& cache_dir = "");

/** \brief The template and anchored shapes of a synthetic set for the trainer (built first if needed).
 * Without \a with_training_shapes only the validation shapes are read (scoring a model file). */
void
loadSyntheticSet (const SyntheticSetOptions& options, const ShapeInputOptions& input_options,
                  const RegisteredSetOptions& common, TrainingTemplate& tmpl, std::vector<AnchoredShape>& shapes,
                  std::vector<AnchoredShape>* validation, bool with_training_shapes = true);

/** \brief The training (not validation) shapes among \a files (from buildSyntheticSet()) with
 * their anchors carried onto another template: a shape vertex anchored to MakeHuman template
 * vertex a gets \a template_map[a] (-1 stays unanchored). This is how MakeHuman bodies join a
 * model trained against a registered template (see loadMappedSet()). Inputs are read from, or
 * computed into, \a cache_dir. */
std::vector<AnchoredShape>
loadSyntheticShapesOnto (const std::vector<SyntheticShapeFile>& files, const ShapeInputOptions& input_options,
                         const std::string& cache_dir, const std::vector<int>& template_map);

} // namespace sgsoft
} // namespace pcl
