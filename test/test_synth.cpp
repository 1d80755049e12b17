// The MakeHuman generator, its template (parts, symmetry) and the anchored augmentations.
#include "support/test_shapes.h"

#include <pcl_sgsoft/geodesics/geodesic_solver.h>
#include <pcl_sgsoft/mesh/surface_io.h>
#include <pcl_sgsoft/mesh/surface_properties.h>
#include <pcl_sgsoft/mesh/surface_validation.h>
#include <pcl_sgsoft/synth/augmentation.h>
#include <pcl_sgsoft/synth/body_sampler.h>
#include <pcl_sgsoft/synth/human_template.h>
#include <pcl_sgsoft/train/synthetic_set.h>

#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <map>
#include <numeric>
#include <set>

using namespace pcl::sgsoft;

namespace {

std::shared_ptr<const MakeHumanAssets>
assets ()
{
  static auto a = std::make_shared<const MakeHumanAssets> (SGSOFT_TEST_MAKEHUMAN_DIR);
  return a;
}

/** Every undirected edge is used by exactly two faces, in opposite directions. */
bool
closedAndManifold (const Surface& s)
{
  std::map<std::pair<int, int>, int> directed;
  for (int f = 0; f < s.numFaces (); ++f)
    for (int k = 0; k < 3; ++k)
      ++directed[{s.faces (f, k), s.faces (f, (k + 1) % 3)}];
  for (const auto& [edge, count] : directed)
  {
    const auto back = directed.find ({edge.second, edge.first});
    if (count != 1 || back == directed.end () || back->second != 1)
      return false;
  }
  return true;
}

double
maxOf (const std::vector<double>& v)
{
  return *std::max_element (v.begin (), v.end ());
}

} // namespace

TEST (HumanGenerator, BodiesAreClosedManifoldAndSeedReproducible)
{
  const HumanGenerator generator (assets ());
  std::mt19937_64 a (5), b (5), c (6);
  const Surface first = generator.generate (HumanGenerator::randomShape (a), HumanGenerator::randomPose (a));
  const Surface again = generator.generate (HumanGenerator::randomShape (b), HumanGenerator::randomPose (b));
  const Surface other = generator.generate (HumanGenerator::randomShape (c), HumanGenerator::randomPose (c));
  EXPECT_EQ (first.numVertices (), MakeHumanAssets::kBodyVertices);
  EXPECT_TRUE (closedAndManifold (first));
  Surface checked = first;
  const auto report = validateSurface (checked);
  EXPECT_EQ (report.degenerate_faces_dropped + report.duplicate_faces_dropped + report.non_manifold_faces_dropped, 0);
  EXPECT_EQ (report.isolated_vertices_kept, 0);
  EXPECT_EQ ((first.vertices - again.vertices).cwiseAbs ().maxCoeff (), 0.0) << "same seed, same body";
  EXPECT_GT ((first.vertices - other.vertices).cwiseAbs ().maxCoeff (), 0.1) << "another seed, another body";
  // Plausible size: MakeHuman units are decimetres, adults are 14-20 dm tall at rest.
  const Surface rest = generator.generate (HumanShape ());
  const double height = rest.vertices.col (1).maxCoeff () - rest.vertices.col (1).minCoeff ();
  EXPECT_GT (height, 14.0);
  EXPECT_LT (height, 20.0);
}

namespace {

/** Coefficient of variation of \a values. */
double
spread (const std::vector<double>& v)
{
  const double m = std::accumulate (v.begin (), v.end (), 0.0) / static_cast<double> (v.size ());
  double var = 0;
  for (double x : v)
    var += (x - m) * (x - m);
  return std::sqrt (var / static_cast<double> (v.size ())) / m;
}

} // namespace

TEST (BodySampler, WideShapesSpreadMoreThanNarrowOnes)
{
  // Rest-pose bodies: the wide sampler's builds (area over squared height: slim to heavy) spread more.
  const HumanGenerator generator (assets ());
  std::vector<double> build[2], height[2];
  for (int variety = 0; variety < 2; ++variety)
  {
    const BodySampler sampler (variety == 0 ? BodyVariety::Narrow : BodyVariety::Wide, SGSOFT_TEST_MAKEHUMAN_DIR);
    std::mt19937_64 rng (3);
    for (int b = 0; b < 30; ++b)
    {
      const Surface body = generator.generate (sampler.shape (rng));
      height[variety].push_back (body.vertices.col (1).maxCoeff () - body.vertices.col (1).minCoeff ());
      build[variety].push_back (totalArea (body) / (height[variety].back () * height[variety].back ()));
    }
  }
  EXPECT_GT (spread (build[1]), 1.2 * spread (build[0]));
  EXPECT_GT (spread (height[1]), 0.8 * spread (height[0])) << "heights span their full range in both";
  EXPECT_THROW (bodyVarietyFromName ("medium"), std::invalid_argument);
}

TEST (BodySampler, EveryPoseFamilyPosesAClosedBody)
{
  const HumanGenerator generator (assets ());
  const BodySampler sampler (BodyVariety::Wide, SGSOFT_TEST_MAKEHUMAN_DIR);
  const Surface rest = generator.generate (HumanShape ());
  std::set<std::string> seen;
  std::mt19937_64 rng (11);
  for (int draw = 0; draw < 400 && seen.size () < poseFamilies ().size () + 1; ++draw)
  {
    std::string family;
    const HumanPose pose = sampler.pose (rng, &family);
    if (!seen.insert (family).second)
      continue;
    const Surface body = generator.generate (HumanShape (), pose);
    EXPECT_TRUE (body.vertices.allFinite ()) << family;
    EXPECT_TRUE (closedAndManifold (body)) << family;
    EXPECT_GT ((body.vertices - rest.vertices).rowwise ().norm ().maxCoeff (), 0.5) << family << " moves the body";
  }
  EXPECT_EQ (seen.size (), poseFamilies ().size () + 1) << "every family and the BVH pose are drawn";
}

TEST (HumanGenerator, ShapeSlidersChangeTheBody)
{
  const HumanGenerator generator (assets ());
  HumanShape tall, short_one, heavy;
  tall.height = 1.0;
  short_one.height = 0.0;
  heavy.weight = 1.0;
  auto heightOf = [&] (const HumanShape& s) {
    const Surface b = generator.generate (s);
    return b.vertices.col (1).maxCoeff () - b.vertices.col (1).minCoeff ();
  };
  EXPECT_GT (heightOf (tall), heightOf (short_one) * 1.05);
  EXPECT_GT (totalArea (generator.generate (heavy)), totalArea (generator.generate (HumanShape ())) * 1.03);
}

TEST (HumanTemplate, SymmetryIsAnInvolutionThatSwapsLeftAndRightParts)
{
  const HumanGenerator generator (assets ());
  const Surface rest = generator.generate (HumanShape ());
  const auto symmetry = mirrorSymmetry (rest);
  EXPECT_GE (involutionRate (symmetry), 0.99);
  const auto parts = skinningPartLabels (*assets ());
  const auto& scheme = bodyPartScheme ();
  ASSERT_EQ (scheme.names.size (), 16u);
  std::size_t swapped = 0, lateral = 0;
  for (std::size_t v = 0; v < symmetry.size (); ++v)
  {
    const int p = parts[v];
    if (scheme.mirror[static_cast<std::size_t> (p)] == p)
      continue;
    ++lateral;
    swapped += parts[static_cast<std::size_t> (symmetry[v])] == scheme.mirror[static_cast<std::size_t> (p)];
  }
  EXPECT_GT (lateral, 3000u);
  EXPECT_GE (static_cast<double> (swapped) / lateral, 0.99);
  // Left parts lie on the body's left (+x).
  for (std::size_t v = 0; v < parts.size (); ++v)
    if (scheme.names[static_cast<std::size_t> (parts[v])] == "thigh.L")
      EXPECT_GT (rest.vertices (static_cast<Eigen::Index> (v), 0), 0.0);
}

TEST (HumanTemplate, DecimatedTemplateKeepsPartsAndSymmetryAndRoundTrips)
{
  const HumanGenerator generator (assets ());
  const HumanTemplate t = buildHumanTemplate (generator, 2000);
  EXPECT_NEAR (t.surface.numVertices (), 2000, 50);
  EXPECT_GE (involutionRate (t.symmetry), 0.9);
  std::set<int> used (t.parts.labels.begin (), t.parts.labels.end ());
  EXPECT_EQ (used.size (), 16u) << "every body part has template vertices";
  const std::string dir = sgsoft_test::freshDirectory ("human_template");
  saveHumanTemplate (dir, t);
  const HumanTemplate back = loadHumanTemplate (dir);
  EXPECT_EQ (back.parts.labels, t.parts.labels);
  EXPECT_EQ (back.symmetry, t.symmetry);
  EXPECT_EQ (back.template_of_body, t.template_of_body);
  std::ofstream (dir + "/template.sym") << "1\n2\n";
  EXPECT_THROW (loadHumanTemplate (dir), std::runtime_error);
}

TEST (Augmentation, TracedAnchorsStayCloseToTheirVertices)
{
  const Surface shape = sgsoft_test::makeBumpyShape (3000);
  const AnchoredSurface start = anchorToItself (shape);
  std::mt19937_64 rng (3);
  // Bound: a traced vertex lies on a face of the original, so it is at most about one
  // (original) edge from its anchor; edges here are about 0.03 sqrt(area).
  const double bound = 0.05;
  const AnchoredSurface variants[] = {remeshIsotropic (start, 0.02), decimate (start, 1500), subdivideLoop (start),
                                      resampleToPointCloud (start, 2000, rng)};
  for (const auto& v : variants)
  {
    SCOPED_TRACE (v.surface.origin);
    ASSERT_EQ (static_cast<int> (v.anchors.size ()), v.surface.numVertices ());
    const auto d = anchorDisplacements (start, v);
    EXPECT_LT (maxOf (d), bound);
    EXPECT_LT (std::accumulate (d.begin (), d.end (), 0.0) / d.size (), 0.5 * bound);
  }
  EXPECT_NEAR (decimate (start, 1500).surface.numVertices (), 1500, 100);
  EXPECT_GT (subdivideLoop (start).surface.numVertices (), 3 * shape.numVertices ());
  EXPECT_TRUE (resampleToPointCloud (start, 2000, rng).surface.isPointCloud ());
}

/** Mean over faces of longest / shortest edge. */
double
meanEdgeRatio (const Surface& s)
{
  double sum = 0;
  for (int f = 0; f < s.numFaces (); ++f)
  {
    double lo = 1e300, hi = 0;
    for (int c = 0; c < 3; ++c)
    {
      const double e = (s.vertices.row (s.faces (f, c)) - s.vertices.row (s.faces (f, (c + 1) % 3))).norm ();
      lo = std::min (lo, e);
      hi = std::max (hi, e);
    }
    sum += hi / lo;
  }
  return sum / s.numFaces ();
}

TEST (Augmentation, AnisotropicRemeshingStretchesTrianglesAndKeepsSurfaceAndAnchors)
{
  const Surface shape = sgsoft_test::makeBumpyShape (3000);
  const AnchoredSurface start = anchorToItself (shape);
  std::mt19937_64 rng (5);
  const AnchoredSurface iso = remeshIsotropic (start, 0.02);
  const AnchoredSurface aniso = remeshAnisotropic (start, 0.02, 3.0, 0.5, rng);
  ASSERT_EQ (static_cast<int> (aniso.anchors.size ()), aniso.surface.numVertices ());
  EXPECT_GT (meanEdgeRatio (aniso.surface), 1.5 * meanEdgeRatio (iso.surface)) << "triangles are elongated";
  // Mapped back, the remeshed surface is the same surface: its area and its anchors' positions.
  EXPECT_NEAR (totalArea (aniso.surface), totalArea (shape), 0.03 * totalArea (shape));
  const auto d = anchorDisplacements (start, aniso);
  EXPECT_LT (std::accumulate (d.begin (), d.end (), 0.0) / d.size (), 0.03);
  EXPECT_NO_THROW (makeGeodesicSolver (aniso.surface));
  EXPECT_THROW (remeshAnisotropic (start, 0.02, 0.5, 0.5, rng), std::invalid_argument);
  EXPECT_THROW (remeshAnisotropic (start, 0.02, 2.0, 1.0, rng), std::invalid_argument);
}

/** Signed enclosed volume (positive for outward faces). */
double
signedVolume (const Surface& s)
{
  double v = 0;
  for (int f = 0; f < s.numFaces (); ++f)
    v += s.vertices.row (s.faces (f, 0)).dot (s.vertices.row (s.faces (f, 1)).cross (s.vertices.row (s.faces (f, 2)))) / 6.0;
  return v;
}

/** Mean vertex area of the last tenth of vertices along \a direction over that of the first tenth. */
double
decileAreaRatio (const Surface& s, const Eigen::RowVector3d& direction)
{
  const Eigen::VectorXd area = vertexAreas (s).cast<double> ();
  std::vector<std::pair<double, double>> by_position;
  for (int v = 0; v < s.numVertices (); ++v)
    by_position.emplace_back (s.vertices.row (v).dot (direction), area (v));
  std::sort (by_position.begin (), by_position.end ());
  const std::size_t tenth = by_position.size () / 10;
  double low = 0, high = 0;
  for (std::size_t i = 0; i < tenth; ++i)
  {
    low += by_position[i].second;
    high += by_position[by_position.size () - 1 - i].second;
  }
  return high / low;
}

TEST (Augmentation, GradedRemeshingVariesDensityAlongOneDirectionWithEquilateralTriangles)
{
  const Surface shape = sgsoft_test::makeBumpyShape (3000);
  const AnchoredSurface start = anchorToItself (shape);
  const AnchoredSurface iso = remeshIsotropic (start, 0.02);
  std::mt19937_64 rng (7);
  const AnchoredSurface graded = remeshGraded (start, 0.02, 8.0, rng);
  ASSERT_EQ (static_cast<int> (graded.anchors.size ()), graded.surface.numVertices ());
  EXPECT_LT (meanEdgeRatio (graded.surface), 1.15 * meanEdgeRatio (iso.surface)) << "triangles keep their shape";
  // Some direction has the graded surface several times denser at one end than at the other;
  // for the isotropic remeshing none has.
  std::mt19937_64 directions (11);
  std::normal_distribution<double> g (0.0, 1.0);
  double graded_extreme = 1, iso_extreme = 1;
  for (int i = 0; i < 300; ++i)
  {
    const Eigen::RowVector3d d = Eigen::RowVector3d (g (directions), g (directions), g (directions)).normalized ();
    graded_extreme = std::min (graded_extreme, decileAreaRatio (graded.surface, d));
    iso_extreme = std::min (iso_extreme, decileAreaRatio (iso.surface, d));
  }
  EXPECT_LT (graded_extreme, 1.0 / 2.5);
  EXPECT_GT (iso_extreme, 1.0 / 1.5);
  EXPECT_NEAR (totalArea (graded.surface), totalArea (shape), 0.03 * totalArea (shape));
  EXPECT_GT (signedVolume (graded.surface) * signedVolume (shape), 0.0) << "faces keep their orientation";
  const auto disp = anchorDisplacements (start, graded);
  EXPECT_LT (std::accumulate (disp.begin (), disp.end (), 0.0) / disp.size (), 0.03);
  EXPECT_NO_THROW (makeGeodesicSolver (graded.surface));
  EXPECT_THROW (remeshGraded (start, 0.02, 1.0, rng), std::invalid_argument);
  EXPECT_THROW (remeshGraded (start, 0.0, 4.0, rng), std::invalid_argument);
}

TEST (Augmentation, CutsKeepOnePieceAndAnchorsAndRigidMotionsKeepAnchors)
{
  const Surface shape = sgsoft_test::makeBumpyShape (3000);
  const AnchoredSurface start = anchorToItself (shape);
  std::mt19937_64 rng (4);
  const AnchoredSurface cut = cutByPlane (start, 0.7, rng);
  const double kept = totalArea (cut.surface) / totalArea (shape);
  EXPECT_GT (kept, 0.6);
  EXPECT_LT (kept, 0.8);
  EXPECT_EQ (maxOf (anchorDisplacements (start, cut)), 0.0) << "cut vertices keep their own anchors";
  EXPECT_NO_THROW (makeGeodesicSolver (cut.surface)) << "the kept piece is edge-connected, usable by the heat method";
  const AnchoredSurface ball = cutGeodesicBall (start, 0.2, rng);
  EXPECT_LT (ball.surface.numVertices (), shape.numVertices ());
  Surface validated = ball.surface;
  EXPECT_EQ (validateSurface (validated).components, 1);
  const AnchoredSurface moved = rotateAndScale (start, 0.0, rng);
  EXPECT_EQ (moved.anchors, start.anchors);
  EXPECT_NEAR (totalArea (moved.surface), totalArea (shape), 1e-9 * totalArea (shape));
  const AnchoredSurface jittered = jitterVertices (start, 0.001, rng);
  EXPECT_LT (maxOf (anchorDisplacements (start, jittered)), 0.006);
}

TEST (SyntheticSet, ScanKindsAreAnchoredPointClouds)
{
  SyntheticSetOptions o;
  o.makehuman_dir = SGSOFT_TEST_MAKEHUMAN_DIR;
  o.directory = sgsoft_test::freshDirectory ("synthetic_scans");
  o.bodies = 1;
  o.variants = 16; // every kind once; the last two are virtual scans
  o.template_vertices = 1500;
  const auto files = buildSyntheticSet (o);
  ASSERT_EQ (files.size (), 16u);
  const HumanTemplate t = loadHumanTemplate (o.directory);
  for (int k : {14, 15})
  {
    SCOPED_TRACE (variantKind (k));
    EXPECT_NE (variantKind (k).find ("virtual scan"), std::string::npos);
    const Surface scan = loadSurface (files[static_cast<std::size_t> (k)].mesh_path);
    EXPECT_TRUE (scan.isPointCloud ());
    std::ifstream in (files[static_cast<std::size_t> (k)].anchors_path);
    std::vector<int> anchors;
    for (int a; in >> a;)
      anchors.push_back (a);
    ASSERT_EQ (static_cast<int> (anchors.size ()), scan.numVertices ());
    for (int a : anchors)
      ASSERT_TRUE (a >= 0 && a < t.surface.numVertices ());
  }
}

TEST (SyntheticSet, FurtherScansJoinASetWithoutChangingItsVariants)
{
  SyntheticSetOptions o;
  o.makehuman_dir = SGSOFT_TEST_MAKEHUMAN_DIR;
  o.directory = sgsoft_test::freshDirectory ("synthetic_further_scans");
  o.bodies = 1;
  o.variants = 2; // remeshing, decimation
  o.template_vertices = 1500;
  const auto before = buildSyntheticSet (o);
  ASSERT_EQ (before.size (), 2u);
  const auto written = std::filesystem::last_write_time (before[1].mesh_path);

  o.scan_variants = 2;
  o.scans.all_round = 1.0; // every further scan from three or four sensors
  const auto files = buildSyntheticSet (o);
  ASSERT_EQ (files.size (), 4u);
  EXPECT_EQ (files[1].mesh_path, before[1].mesh_path);
  EXPECT_EQ (std::filesystem::last_write_time (files[1].mesh_path), written); // not rebuilt
  const HumanTemplate t = loadHumanTemplate (o.directory);
  for (std::size_t k : {2u, 3u})
  {
    SCOPED_TRACE (files[k].name);
    EXPECT_NE (files[k].name.find ("_s0"), std::string::npos);
    const Surface scan = loadSurface (files[k].mesh_path);
    EXPECT_TRUE (scan.isPointCloud ());
    std::ifstream in (files[k].anchors_path);
    std::vector<int> anchors;
    for (int a; in >> a;)
      anchors.push_back (a);
    ASSERT_EQ (static_cast<int> (anchors.size ()), scan.numVertices ());
    // Sensors all round see most of the body: more distinct template vertices than one side holds.
    std::vector<int> seen = anchors;
    std::sort (seen.begin (), seen.end ());
    seen.erase (std::unique (seen.begin (), seen.end ()), seen.end ());
    EXPECT_GT (static_cast<double> (seen.size ()), 0.6 * t.surface.numVertices ());
    for (int a : anchors)
      ASSERT_TRUE (a >= 0 && a < t.surface.numVertices ());
  }
}

TEST (SyntheticSet, BuildsResumablyWithAnchorsForEveryVertex)
{
  SyntheticSetOptions o;
  o.makehuman_dir = SGSOFT_TEST_MAKEHUMAN_DIR;
  o.directory = sgsoft_test::freshDirectory ("synthetic_set");
  o.bodies = 1;
  o.variants = 3; // remeshing, decimation, a noisy point cloud
  o.template_vertices = 1500;
  const auto files = buildSyntheticSet (o);
  ASSERT_EQ (files.size (), 3u);
  const HumanTemplate t = loadHumanTemplate (o.directory);
  for (const auto& f : files)
  {
    SCOPED_TRACE (f.name);
    const Surface s = loadSurface (f.mesh_path);
    std::ifstream in (f.anchors_path);
    std::vector<int> anchors;
    for (int a; in >> a;)
      anchors.push_back (a);
    ASSERT_EQ (static_cast<int> (anchors.size ()), s.numVertices ());
    for (int a : anchors)
      ASSERT_TRUE (a >= 0 && a < t.surface.numVertices ());
  }
  EXPECT_TRUE (loadSurface (files[2].mesh_path).isPointCloud ());
  const auto before = std::filesystem::last_write_time (files[0].mesh_path);
  const auto again = buildSyntheticSet (o); // resumes: nothing to redo
  EXPECT_EQ (again.size (), files.size ());
  EXPECT_EQ (std::filesystem::last_write_time (files[0].mesh_path), before);

  // Carried onto another template through a map: every anchor a becomes map[a], -1 stays -1.
  const int n = t.surface.numVertices ();
  std::vector<int> map (static_cast<std::size_t> (n));
  for (int a = 0; a < n; ++a)
    map[static_cast<std::size_t> (a)] = a % 2 ? -1 : n - 1 - a;
  ShapeInputOptions inputs;
  inputs.centres = 24;
  inputs.spectral.eigenpairs = 16;
  const auto carried = loadSyntheticShapesOnto (files, inputs, o.directory + "/cache", map);
  ASSERT_EQ (carried.size (), files.size ());
  std::ifstream in (files[0].anchors_path);
  std::vector<int> original;
  for (int a; in >> a;)
    original.push_back (a);
  ASSERT_EQ (carried[0].anchor.size (), original.size ());
  for (std::size_t v = 0; v < original.size (); ++v)
    ASSERT_EQ (carried[0].anchor[v], map[static_cast<std::size_t> (original[v])]);
  EXPECT_THROW (loadSyntheticShapesOnto (files, inputs, o.directory + "/cache", std::vector<int> (10, 0)), std::runtime_error);
}

TEST (SyntheticSet, ANewSetRecordsItsBodyVarietyAndRefusesAnother)
{
  // A fresh wide set must build at the first try (its record was once written but not read back,
  // so a configuration with wide bodies failed on an empty build folder), and a set then asked
  // for another variety is refused.
  SyntheticSetOptions o;
  o.makehuman_dir = SGSOFT_TEST_MAKEHUMAN_DIR;
  o.directory = sgsoft_test::freshDirectory ("synthetic_wide");
  o.bodies = 1;
  o.variants = 1;
  o.template_vertices = 1500;
  o.body_variety = "wide";
  EXPECT_EQ (buildSyntheticSet (o).size (), 1u);
  o.body_variety = "narrow";
  EXPECT_THROW (buildSyntheticSet (o), std::runtime_error);
}

TEST (SyntheticSet, ValidationShapesLoadWithoutTheTrainingShapes)
{
  SyntheticSetOptions o;
  o.makehuman_dir = SGSOFT_TEST_MAKEHUMAN_DIR;
  o.directory = sgsoft_test::freshDirectory ("synthetic_validation");
  o.bodies = 1;
  o.validation_bodies = 1;
  o.variants = 2; // remeshing, decimation
  o.template_vertices = 1200;
  RegisteredSetOptions common;
  common.cache_dir = o.directory + "/cache";
  ShapeInputOptions inputs;
  inputs.centres = 24;
  inputs.spectral.eigenpairs = 16;
  TrainingTemplate t;
  std::vector<AnchoredShape> train, validation;
  loadSyntheticSet (o, inputs, common, t, train, &validation);
  ASSERT_EQ (train.size (), 2u);
  ASSERT_EQ (validation.size (), 2u);
  std::vector<AnchoredShape> none, validation_only;
  loadSyntheticSet (o, inputs, common, t, none, &validation_only, false);
  EXPECT_TRUE (none.empty ());
  ASSERT_EQ (validation_only.size (), validation.size ());
  for (std::size_t i = 0; i < validation.size (); ++i)
  {
    EXPECT_EQ (validation_only[i].name, validation[i].name);
    EXPECT_EQ (validation_only[i].anchor, validation[i].anchor);
  }
}

TEST (HumanGenerator, ShippedBvhPosesApply)
{
  const HumanGenerator generator (assets ());
  const std::string poses = std::string (SGSOFT_TEST_MAKEHUMAN_DIR) + "/poses/";
  const HumanPose t = readBvhPose (poses + "tpose.bvh");
  EXPECT_GT (t.rotations.size (), 50u);
  // In the T-pose the hands are level with the shoulders; at rest (an A-pose) far below.
  const auto parts = skinningPartLabels (generator.assets ());
  const auto& names = bodyPartScheme ().names;
  auto meanY = [&] (const Surface& body, const std::string& part) {
    double y = 0;
    int n = 0;
    for (std::size_t v = 0; v < parts.size (); ++v)
      if (names[static_cast<std::size_t> (parts[v])] == part)
      {
        y += body.vertices (static_cast<Eigen::Index> (v), 1);
        ++n;
      }
    return y / std::max (1, n);
  };
  auto handDrop = [&] (const Surface& body) { return meanY (body, "upper_arm.L") - meanY (body, "hand.L"); };
  const Surface rest = generator.generate (HumanShape ());
  const Surface tposed = generator.generate (HumanShape (), t);
  const double height = rest.vertices.col (1).maxCoeff () - rest.vertices.col (1).minCoeff ();
  EXPECT_GT (handDrop (rest), 0.1 * height);
  EXPECT_LT (std::abs (handDrop (tposed)), 0.03 * height);
  EXPECT_TRUE (closedAndManifold (generator.generate (HumanShape (), readBvhPose (poses + "benchmark.bvh"))));
  EXPECT_THROW (readBvhPose (poses + "missing.bvh"), std::runtime_error);
  EXPECT_THROW (readBvhPose (poses + "tpose.meta"), std::runtime_error);
}
