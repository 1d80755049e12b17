// Benchmark folders, pairs, the evaluation protocol and its reports, on a generated dataset.
#include "support/test_shapes.h"
#include "support/tiny_benchmark.h"

#include <pcl_sgsoft/eval/evaluation.h>
#include <pcl_sgsoft/eval/pcl_baselines.h>
#include <pcl_sgsoft/eval/report.h>
#include <pcl_sgsoft/mesh/surface_properties.h>
#include <pcl_sgsoft/synth/virtual_scanner.h>

#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <memory>
#include <fstream>
#include <set>

namespace fs = std::filesystem;
using namespace pcl::sgsoft;

namespace {

/** Knows the answer: positions normalised for translation and scale, which the tiny dataset varies. */
class OracleMethod : public DescriptorMethod
{
public:
  std::string
  name () const override
  {
    return "oracle";
  }
  DescriptorMatrix
  compute (const Surface& surface) const override
  {
    Surface s = surface;
    normalizeToUnitArea (s);
    return s.vertices.cast<float> ();
  }
};

/** The oracle for the cosine metric: each vertex's direction from the centroid (the tiny
 * dataset's shapes are spheres). */
class CosineOracle : public OracleMethod
{
public:
  DescriptorMatrix
  compute (const Surface& surface) const override
  {
    DescriptorMatrix d = OracleMethod::compute (surface);
    d.rowwise ().normalize ();
    return d;
  }
  DescriptorMetric
  metric () const override
  {
    return DescriptorMetric::Cosine;
  }
};

/** Unit rows that say nothing about the shape: its maps scatter. */
class NoiseDescriptors : public CosineOracle
{
public:
  DescriptorMatrix
  compute (const Surface& surface) const override
  {
    DescriptorMatrix d = DescriptorMatrix::Random (surface.numVertices (), 8);
    d.rowwise ().normalize ();
    return d;
  }
};

} // namespace

TEST (BenchmarkDataset, FindsShapesClassesAndPairs)
{
  const std::string dir = sgsoft_test::freshDirectory ("tiny_dataset");
  sgsoft_test::writeTinyBenchmark (dir, 3);
  const auto ds = BenchmarkDataset::open (dir);
  ASSERT_EQ (ds.shapes.size (), 3u);
  EXPECT_EQ (ds.shapes[0].shape_class, "blob");
  EXPECT_TRUE (ds.hasSymmetricGroundTruth ());
  EXPECT_EQ (ds.testPairs ().size (), 6u);
  EXPECT_TRUE (ds.trainingPairs ().empty ());
  EXPECT_EQ (evenlySpacedPairs (ds.testPairs (), 2).size (), 2u);
  EXPECT_THROW (BenchmarkDataset::open (dir + "/missing"), std::runtime_error);
}

TEST (BenchmarkDataset, FaustSplitKeepsTrainingShapesOutOfTestPairs)
{
  const std::string dir = sgsoft_test::freshDirectory ("faust_like");
  fs::create_directories (dir + "/vtx_5k/corres");
  for (const char* name : {"tr_reg_000", "tr_reg_079", "tr_reg_080", "tr_reg_099"})
  {
    std::ofstream (dir + "/vtx_5k/" + name + ".off") << "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n";
    std::ofstream (dir + "/vtx_5k/corres/" + name + ".vts") << "1\n2\n3\n";
  }
  const auto ds = BenchmarkDataset::open (dir);
  const auto test = ds.testPairs ();
  ASSERT_EQ (test.size (), 2u);
  for (const auto& p : test)
  {
    EXPECT_FALSE (ds.shapes[p.source].training);
    EXPECT_FALSE (ds.shapes[p.target].training);
  }
  EXPECT_EQ (ds.trainingPairs ().size (), 2u);
}

TEST (ReadVts, IsZeroBasedAndRejectsGarbage)
{
  const std::string dir = sgsoft_test::freshDirectory ("vts");
  EXPECT_EQ (readVts (sgsoft_test::writeText (dir + "/a.vts", "1\n5\n3\n")), (std::vector<int>{0, 4, 2}));
  EXPECT_THROW (readVts (sgsoft_test::writeText (dir + "/b.vts", "0\n")), std::runtime_error);
  EXPECT_THROW (readVts (sgsoft_test::writeText (dir + "/c.vts", "1\nx\n")), std::runtime_error);
  EXPECT_THROW (readVts (dir + "/none.vts"), std::runtime_error);
}

TEST (Evaluation, OracleScoresZeroWithoutFlipsAndSavesMaps)
{
  const std::string dir = sgsoft_test::freshDirectory ("tiny_eval");
  sgsoft_test::writeTinyBenchmark (dir + "/data", 3);
  EvaluationOptions o;
  o.cache_dir = dir + "/cache";
  o.save_maps_dir = dir + "/maps";
  o.progress = false;
  const auto r = evaluate (OracleMethod (), BenchmarkDataset::open (dir + "/data"), o);
  EXPECT_EQ (r.pairs.size (), 6u);
  EXPECT_NEAR (r.mean_error, 0.0, 1e-9);
  EXPECT_EQ (r.flip_rate, 0.0);
  EXPECT_NEAR (r.curve.front (), 1.0, 1e-9);
  for (const auto& p : r.pairs)
    EXPECT_EQ (p.facing_away, 0.0) << "every match is its true point, whose normal is its own";
  const auto map = readMap (dir + "/maps/blob1__blob2.map");
  EXPECT_EQ (map.size (), 400u);
  EXPECT_TRUE (fs::exists (dir + "/cache/geodesics")) << "geodesics are cached on disk";

  // A second run reads the cache and gives the same figures.
  const auto again = evaluate (OracleMethod (), BenchmarkDataset::open (dir + "/data"), o);
  EXPECT_EQ (again.mean_error, r.mean_error);
}

TEST (Evaluation, SourcesKeepOnlyTheirPairsAndUnknownNamesAreRefused)
{
  const std::string dir = sgsoft_test::freshDirectory ("tiny_sources");
  sgsoft_test::writeTinyBenchmark (dir + "/data", 3);
  const auto dataset = BenchmarkDataset::open (dir + "/data");
  EvaluationOptions o;
  o.progress = false;
  o.sources = {"blob1"};
  const auto r = evaluate (OracleMethod (), dataset, o);
  ASSERT_EQ (r.pairs.size (), 2u);
  for (const auto& p : r.pairs)
    EXPECT_EQ (p.source, "blob1");
  o.sources = {"blob1", "blob9"};
  EXPECT_THROW (evaluate (OracleMethod (), dataset, o), std::runtime_error);
}

TEST (Evaluation, PartialModeScoresWhatTheScanSaw)
{
  const std::string dir = sgsoft_test::freshDirectory ("tiny_partial");
  sgsoft_test::writeTinyBenchmark (dir + "/data", 2);
  const auto dataset = BenchmarkDataset::open (dir + "/data");
  EvaluationOptions o;
  o.progress = false;
  const auto whole = evaluate (OracleMethod (), dataset, o);
  o.partial_views = 1;
  const auto one = evaluate (OracleMethod (), dataset, o);
  o.partial_views = 4;
  const auto four = evaluate (OracleMethod (), dataset, o);
  EXPECT_NE (one.dataset.find ("1-view scans"), std::string::npos) << one.dataset;
  ASSERT_EQ (one.pairs.size (), whole.pairs.size ());
  for (std::size_t i = 0; i < one.pairs.size (); ++i)
  {
    EXPECT_GT (one.pairs[i].points, 0);
    EXPECT_LT (one.pairs[i].points, whole.pairs[i].points) << "one view sees part of the shape";
    EXPECT_GT (four.pairs[i].points, one.pairs[i].points) << "four views see more";
  }
}

TEST (Evaluation, ScanHeadingTurnsThePartialModesViews)
{
  // A bumpy sphere: every heading sees another part of it. Which vertices a scan hits does not
  // depend on the noise, so the front and back scans together hit what the two-view scan hits.
  const Surface shape = sgsoft_test::makeBumpyShape (40);
  const auto hit = [&] (int views, double heading) {
    const VirtualScan scan = benchmarkScan (shape, "bumpy", views, heading);
    return std::set<int> (scan.source_vertex.begin (), scan.source_vertex.end ());
  };
  const std::set<int> front = hit (1, 0.0), back = hit (1, 180.0), side = hit (1, 90.0), both = hit (2, 0.0);
  std::set<int> front_and_back = front;
  front_and_back.insert (back.begin (), back.end ());
  EXPECT_EQ (front_and_back, both);
  EXPECT_NE (front, back);
  EXPECT_NE (side, front);
  EXPECT_EQ (hit (1, 360.0), front);

  const std::string dir = sgsoft_test::freshDirectory ("tiny_heading");
  sgsoft_test::writeTinyBenchmark (dir + "/data", 2);
  const auto dataset = BenchmarkDataset::open (dir + "/data");
  EvaluationOptions o;
  o.progress = false;
  o.partial_views = 1;
  o.scan_heading_degrees = 90.0;
  const auto turned = evaluate (OracleMethod (), dataset, o);
  EXPECT_NE (turned.dataset.find ("1-view scans, heading 90"), std::string::npos) << turned.dataset;
}

TEST (Evaluation, MirroredOracleIsCountedAsFlipped)
{
  // Descriptors of a reflected shape: every pair matches the mirror image.
  class Mirrored : public OracleMethod
  {
  public:
    DescriptorMatrix
    compute (const Surface& surface) const override
    {
      DescriptorMatrix d = OracleMethod::compute (surface);
      if (calls_++ % 2 == 1)
        d.col (0) *= -1.0f;
      return d;
    }

  private:
    mutable int calls_ = 0;
  };
  const std::string dir = sgsoft_test::freshDirectory ("tiny_flip");
  sgsoft_test::writeTinyBenchmark (dir + "/data", 2);
  EvaluationOptions o;
  o.progress = false;
  const auto r = evaluate (Mirrored (), BenchmarkDataset::open (dir + "/data"), o);
  EXPECT_EQ (r.flip_rate, 1.0) << r.pairs[0].mean_error << " " << r.pairs[0].sym_mean_error << " " << r.pairs[1].mean_error << " " << r.pairs[1].sym_mean_error;
  EXPECT_GT (r.mean_error, 0.1);
}

TEST (Reports, JsonAndMarkdownAreWritten)
{
  const std::string dir = sgsoft_test::freshDirectory ("tiny_report");
  sgsoft_test::writeTinyBenchmark (dir + "/data", 2);
  EvaluationOptions o;
  o.progress = false;
  const auto r = evaluate (FpfhMethod (), BenchmarkDataset::open (dir + "/data"), o);
  writeJsonReport (dir + "/r.json", {r});
  const std::string table = markdownTable ({r});
  EXPECT_NE (table.find ("| data | fpfh | 2 |"), std::string::npos) << table;
  EXPECT_GT (fs::file_size (dir + "/r.json"), 100u);
  // The PNG curves are rendered by the visualisation library: the harness check draws them.
}

TEST (DescriptorMethods, RegistryKnowsBaselinesAndNamesUnknownOnes)
{
  registerPclBaselines ();
  EXPECT_EQ (makeDescriptorMethod ("fpfh")->name (), "fpfh");
  EXPECT_EQ (makeDescriptorMethod ("shot")->name (), "shot");
  try
  {
    makeDescriptorMethod ("nope");
    FAIL ();
  }
  catch (const std::invalid_argument& e)
  {
    EXPECT_NE (std::string (e.what ()).find ("known: fpfh"), std::string::npos) << e.what ();
  }
}

TEST (DescriptorMethods, BaselinesGiveOneFiniteRowPerVertex)
{
  const Surface s = sgsoft_test::makeSphere (800);
  registerPclBaselines ();
  for (const char* name : {"fpfh", "shot"})
  {
    const auto d = makeDescriptorMethod (name)->compute (s);
    EXPECT_EQ (d.rows (), s.numVertices ()) << name;
    EXPECT_TRUE (d.allFinite ()) << name;
    EXPECT_GT (d.norm (), 0.0f) << name;
  }
}

TEST (BenchmarkDataset, MirroredGroundTruthOfATemplateIndexedShape)
{
  // A template of 6 vertices; common points 0..3 are template vertices 5, 1, 3, 0. On the remeshed
  // shape, common point k is vertex gt[k] and its mirror image is vertex sym[k]: points 0 <-> 1 and
  // 2 <-> 3 are mirror pairs.
  const std::vector<int> sample{5, 1, 3, 0};
  const std::vector<int> gt{10, 11, 12, 13};
  const std::vector<int> sym{11, 10, 13, 12};
  // The template-indexed shape: template vertex v is its vertex 100 + v.
  const std::vector<int> template_gt{100, 101, 102, 103, 104, 105};
  const auto mirrored = mirroredTemplateGroundTruth (template_gt, sample, gt, sym);
  ASSERT_EQ (mirrored.size (), template_gt.size ());
  EXPECT_EQ (mirrored[5], 101); // common point 0 (template 5) mirrors to point 1 (template 1)
  EXPECT_EQ (mirrored[1], 105);
  EXPECT_EQ (mirrored[3], 100); // point 2 (template 3) <-> point 3 (template 0)
  EXPECT_EQ (mirrored[0], 103);
  EXPECT_EQ (mirrored[2], -1); // not a common point
  EXPECT_EQ (mirrored[4], -1);
  EXPECT_THROW (mirroredTemplateGroundTruth (template_gt, sample, gt, {11, 10}), std::invalid_argument);
}

TEST (Evaluation, RefinedRunsReportTheRawMapsFiguresToo)
{
  const std::string dir = sgsoft_test::freshDirectory ("tiny_refined");
  sgsoft_test::writeTinyBenchmark (dir + "/data", 3);
  const auto dataset = BenchmarkDataset::open (dir + "/data");
  EvaluationOptions plain;
  plain.progress = false;
  const auto raw = evaluate (FpfhMethod (), dataset, plain);
  EvaluationOptions refined = plain;
  refined.map.refine = true;
  refined.map.zoomout.initial_size = 4;
  refined.map.zoomout.final_size = 12;
  const auto r = evaluate (FpfhMethod (), dataset, refined);
  ASSERT_EQ (r.pairs.size (), raw.pairs.size ());
  EXPECT_DOUBLE_EQ (r.raw_mean_error, raw.mean_error);
  EXPECT_DOUBLE_EQ (r.raw_median_error, raw.median_error);
  EXPECT_DOUBLE_EQ (raw.raw_mean_error, raw.mean_error);
  bool some_pair_changed = false;
  for (std::size_t i = 0; i < r.pairs.size (); ++i)
  {
    EXPECT_DOUBLE_EQ (r.pairs[i].raw_mean_error, raw.pairs[i].mean_error);
    some_pair_changed = some_pair_changed || r.pairs[i].mean_error != r.pairs[i].raw_mean_error;
  }
  EXPECT_TRUE (some_pair_changed) << "refinement left every map as it was";
}

TEST (Evaluation, OfTwoMethodsTheMapThatKeepsTheAnchorsDistancesIsKept)
{
  const std::string dir = sgsoft_test::freshDirectory ("tiny_two_methods");
  sgsoft_test::writeTinyBenchmark (dir + "/data", 3);
  const auto dataset = BenchmarkDataset::open (dir + "/data");
  EvaluationOptions o;
  o.progress = false;
  o.map.refine = true;
  o.map.zoomout.initial_size = 4;
  o.map.zoomout.final_size = 12;
  const auto alone = evaluate (CosineOracle (), dataset, o);
  ASSERT_LT (alone.mean_error, 0.01);

  o.second_method = std::make_shared<NoiseDescriptors> ();
  const auto noise_second = evaluate (CosineOracle (), dataset, o);
  o.second_method = std::make_shared<CosineOracle> ();
  const auto noise_first = evaluate (NoiseDescriptors (), dataset, o);
  ASSERT_EQ (noise_second.pairs.size (), alone.pairs.size ());
  for (std::size_t i = 0; i < alone.pairs.size (); ++i)
  {
    EXPECT_FALSE (noise_second.pairs[i].second_kept) << i;
    EXPECT_TRUE (noise_first.pairs[i].second_kept) << i;
    EXPECT_GE (noise_second.pairs[i].distortion, 0.0) << "the anchor check ran";
  }
  EXPECT_DOUBLE_EQ (noise_second.mean_error, alone.mean_error);
  EXPECT_DOUBLE_EQ (noise_first.mean_error, alone.mean_error);
  EXPECT_EQ (noise_first.second_kept_pairs, static_cast<int> (alone.pairs.size ()));
  EXPECT_EQ (noise_second.repaired_pairs, 0) << "the check weighs the maps; it repairs only when asked to";

  o.map.refine = false;
  EXPECT_THROW (evaluate (CosineOracle (), dataset, o), std::invalid_argument) << "the anchor check needs refined maps";
}

TEST (Evaluation, ShapesAboveTheWorkingResolutionAreDescribedAndMatchedThroughProxies)
{
  // Remembers the largest shape it was asked to describe.
  class Sizes : public OracleMethod
  {
  public:
    DescriptorMatrix
    compute (const Surface& surface) const override
    {
      largest = std::max (largest, surface.numVertices ());
      return OracleMethod::compute (surface);
    }
    mutable int largest = 0;
  };
  const std::string dir = sgsoft_test::freshDirectory ("tiny_proxies");
  sgsoft_test::writeTinyBenchmark (dir + "/data", 3);
  const auto dataset = BenchmarkDataset::open (dir + "/data");
  EvaluationOptions o;
  o.progress = false;
  o.working.vertices = 0;
  Sizes whole;
  const auto as_they_are = evaluate (whole, dataset, o);
  EXPECT_EQ (whole.largest, 400);
  EXPECT_NEAR (as_they_are.mean_error, 0.0, 1e-9);

  o.working.vertices = 150;
  Sizes proxied;
  const auto through_proxies = evaluate (proxied, dataset, o);
  EXPECT_LT (proxied.largest, 250) << "the method saw the proxies";
  ASSERT_EQ (through_proxies.pairs.size (), as_they_are.pairs.size ());
  // Carried back to every vertex, the oracle's proxy maps land next to the true points.
  EXPECT_LT (through_proxies.mean_error, 0.05);
  for (const auto& p : through_proxies.pairs)
    EXPECT_EQ (p.points, as_they_are.pairs.front ().points) << "every ground-truth point is scored";
}
