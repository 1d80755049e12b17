/**
 * \file benchmark_dataset.h
 * \brief Benchmark folders with ground truth (FAUST_r, FAUST_a, TOSCA and any folder of the same layout).
 */
#pragma once

#include <string>
#include <vector>

namespace pcl {
namespace sgsoft {

/** \brief One shape of a benchmark and its ground-truth files. */
struct BenchmarkShape
{
  std::string name;        ///< file name without extension, e.g. "tr_reg_080"
  std::string mesh_path;
  std::string gt_path;     ///< NAME.vts: line k is the vertex of this shape on the common index set
  std::string sym_gt_path; ///< NAME.sym.vts (the mirrored correspondence), empty when absent
  /** Without NAME.sym.vts: the mirrored correspondence derived from a sibling benchmark of the same
   * bodies (FAUST_a from ../FAUST_r: its sym files and sampleID.vts), 0-based, aligned with the
   * lines of NAME.vts, -1 on the lines it does not cover; empty when there is none. */
  std::vector<int> derived_sym_gt;
  std::string shape_class; ///< name without its trailing digits ("tr_reg_", "cat"): pairs stay within a class
  bool training = false;   ///< FAUST training shapes tr_reg_000..079, never used as test shapes
};

/** \brief An ordered pair of shapes (indices into BenchmarkDataset::shapes). */
struct ShapePair
{
  int source = 0;
  int target = 0;
};

/** \brief The shapes of a benchmark folder.
 *
 * Layout: meshes in DIR/vtx_5k, DIR/shapes_test, DIR/shapes or DIR itself;
 * ground truth in MESHDIR/corres or DIR/corres, or beside the meshes (as sgsoft_synth --vts writes it), one NAME.vts per shape.
 */
struct BenchmarkDataset
{
  std::string name; ///< the folder's name
  std::string root;
  std::vector<BenchmarkShape> shapes;

  /** \brief Opens a benchmark folder. \throws std::runtime_error naming what is missing. */
  static BenchmarkDataset
  open (const std::string& dir);

  /** \brief All ordered pairs of distinct test (non-training) shapes of the same class. */
  std::vector<ShapePair>
  testPairs () const;

  /** \brief All ordered pairs of distinct training shapes of the same class (for tuning baselines). */
  std::vector<ShapePair>
  trainingPairs () const;

  /** \brief Whether any shape has a symmetric ground truth. */
  bool
  hasSymmetricGroundTruth () const;
};

/** \brief \a count pairs spread evenly over \a pairs (all of them when count <= 0 or too large). */
std::vector<ShapePair>
evenlySpacedPairs (const std::vector<ShapePair>& pairs, int count);

/** \brief Reads whitespace-separated integers (one per line in .vts and .map files).
 * \throws std::runtime_error naming the file and the first line that is not an integer. */
std::vector<long>
readIntegerFile (const std::string& path, const std::string& what);

/** \brief Reads a .vts file (1-based vertex indices, one per line) as 0-based indices. */
std::vector<int>
readVts (const std::string& path);

/** \brief The mirrored ground truth of a shape whose ground truth \a template_gt is indexed by the
 * vertices of a template (FAUST_a: 6890 FAUST vertices), from a remeshed benchmark of the same
 * bodies whose common points are template vertices \a sample (FAUST_r's sampleID.vts) and whose
 * \a gt and \a sym_gt give, for common point k, the vertex of k and of its mirror image.
 * Lines of the template that are not common points get -1. */
std::vector<int>
mirroredTemplateGroundTruth (const std::vector<int>& template_gt, const std::vector<int>& sample,
                             const std::vector<int>& gt, const std::vector<int>& sym_gt);

} // namespace sgsoft
} // namespace pcl
