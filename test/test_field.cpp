// The correspondence field S~, template symmetry and mirror-consistent parts.
#include "support/test_shapes.h"

#include <pcl_sgsoft/field/correspondence_field.h>
#include <pcl_sgsoft/field/template_parts.h>
#include <pcl_sgsoft/geodesics/heat_method.h>

#include <gtest/gtest.h>

#include <map>

using namespace pcl::sgsoft;

namespace {

struct Fixture
{
  Surface grid = sgsoft_test::makeGrid (41, 31, 0.025); // symmetric under x -> 1 - x
  DistanceMatrix d;
  std::vector<int> symmetry;
  Fixture ()
  {
    d = HeatMethodGeodesics (grid).allPairs ();
    for (int j = 0; j < 31; ++j)
      for (int i = 0; i < 41; ++i)
        symmetry.push_back (j * 41 + (40 - i));
  }
};

const Fixture&
fixture ()
{
  static const Fixture f;
  return f;
}

} // namespace

TEST (TemplateParts, MirrorConsistentParts)
{
  const auto& f = fixture ();
  EXPECT_DOUBLE_EQ (involutionRate (f.symmetry), 1.0);
  const auto parts = symmetricGeodesicParts (f.d, f.symmetry, 6, 0.05);
  ASSERT_EQ (parts.count (), 6);
  int consistent = 0;
  for (int v = 0; v < f.grid.numVertices (); ++v)
    consistent += parts.labels[f.symmetry[v]] == parts.mirror[parts.labels[v]];
  EXPECT_GT (consistent, 0.95 * f.grid.numVertices ());
  int lateral = 0;
  for (int p = 0; p < parts.count (); ++p)
  {
    EXPECT_EQ (parts.mirror[parts.mirror[p]], p);
    lateral += parts.mirror[p] != p;
  }
  EXPECT_GE (lateral, 2) << "left and right parts are kept apart";
}

TEST (TemplateParts, SymmetryFromGroundTruthFillsUncoveredVertices)
{
  const auto& f = fixture ();
  std::vector<int> gt, sym;
  for (int v = 0; v < f.grid.numVertices (); v += 2) // cover every other vertex only
  {
    gt.push_back (v);
    sym.push_back (f.symmetry[v]);
  }
  const auto s = symmetryFromGroundTruth (f.d, gt, sym);
  int exact = 0;
  for (int v = 0; v < f.grid.numVertices (); ++v)
    exact += s[v] == f.symmetry[v];
  EXPECT_GT (exact, 0.45 * f.grid.numVertices ());
  for (int v : s)
    EXPECT_GE (v, 0);
}

TEST (CorrespondenceField, RowsAreDistributionsOverTheAnchorsPart)
{
  const auto& f = fixture ();
  const auto parts = symmetricGeodesicParts (f.d, f.symmetry, 6, 0.05);
  const auto field = buildCorrespondenceField (f.grid, f.d, parts.labels);
  for (int i = 0; i < f.grid.numVertices (); ++i)
  {
    double sum = 0;
    for (Eigen::SparseMatrix<float, Eigen::RowMajor>::InnerIterator it (field.weights, i); it; ++it)
    {
      sum += it.value ();
      EXPECT_EQ (parts.labels[it.col ()], parts.labels[i]);
    }
    EXPECT_NEAR (sum, 1.0, 1e-5);
    EXPECT_GE (field.neighbourhood_size[i], 8);
    EXPECT_LE (field.neighbourhood_size[i], 50);
  }
}

TEST (CorrespondenceField, WeightsFallWithGeodesicDistance)
{
  const auto& f = fixture ();
  CorrespondenceFieldOptions o;
  o.saliency = false; // a flat grid has no curvature anyway; isolate the kernel
  o.same_part_mask = false;
  const auto field = buildCorrespondenceField (f.grid, f.d, std::vector<int> (f.grid.numVertices (), 0), o);
  const int i = 15 * 41 + 20;
  std::vector<std::pair<float, float>> entries; // (distance, weight)
  for (Eigen::SparseMatrix<float, Eigen::RowMajor>::InnerIterator it (field.weights, i); it; ++it)
    entries.emplace_back (it.col () == i ? 0.0f : f.d (i, it.col ()), it.value ());
  std::sort (entries.begin (), entries.end ());
  ASSERT_GT (entries.size (), 5u);
  for (std::size_t k = 1; k < entries.size (); ++k)
    EXPECT_LE (entries[k].second, entries[k - 1].second + 1e-6f);
}

TEST (CorrespondenceField, AblationSwitchesAndFileRoundTrip)
{
  const auto& f = fixture ();
  CorrespondenceFieldOptions uniform;
  uniform.adaptive_k = false;
  const auto u = buildCorrespondenceField (f.grid, f.d, std::vector<int> (f.grid.numVertices (), 0), uniform);
  for (int k : u.neighbourhood_size)
    EXPECT_EQ (k, 32);
  const std::string path = sgsoft_test::freshDirectory ("field") + "/f.sgf";
  saveCorrespondenceField (path, u);
  const auto back = loadCorrespondenceField (path);
  EXPECT_EQ (back.weights.nonZeros (), u.weights.nonZeros ());
  EXPECT_EQ ((back.weights - u.weights).norm (), 0.0f);
  EXPECT_EQ (back.neighbourhood_size, u.neighbourhood_size);
  sgsoft_test::writeText (path, "garbage");
  EXPECT_THROW (loadCorrespondenceField (path), std::runtime_error);
}
