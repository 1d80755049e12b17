// Map refinement (ZoomOut), per-vertex orientation, the left-right decision of denseMap(), and
// refinement inside pcl::registration::CorrespondenceEstimationSGSoft.
#include "support/test_shapes.h"

#include <pcl_sgsoft/descriptors/spectral_descriptors.h>
#include <pcl_sgsoft/registration/correspondence_estimation_sgsoft.h>
#include <pcl_sgsoft/registration/dense_map.h>
#include <pcl_sgsoft/registration/map_orientation.h>
#include <pcl_sgsoft/registration/spectral_refinement.h>

#include <gtest/gtest.h>

#include <cmath>
#include <numeric>
#include <random>

using namespace pcl::sgsoft;

namespace {

/** \a s with its vertices renumbered by a random permutation; perm[i] is the new index of vertex i. */
Surface
permuted (const Surface& s, std::vector<int>& perm, std::uint64_t seed)
{
  perm.resize (static_cast<std::size_t> (s.numVertices ()));
  std::iota (perm.begin (), perm.end (), 0);
  std::shuffle (perm.begin (), perm.end (), std::mt19937_64 (seed));
  Surface out = s;
  for (int i = 0; i < s.numVertices (); ++i)
    out.vertices.row (perm[static_cast<std::size_t> (i)]) = s.vertices.row (i);
  for (Eigen::Index k = 0; k < out.faces.size (); ++k)
    out.faces.data ()[k] = perm[static_cast<std::size_t> (out.faces.data ()[k])];
  return out;
}

/** \a truth with a fraction of its entries replaced by random target vertices. */
std::vector<int>
corrupted (const std::vector<int>& truth, double fraction, int targets, std::uint64_t seed)
{
  std::mt19937_64 rng (seed);
  std::uniform_real_distribution<double> u;
  std::vector<int> out = truth;
  for (int& t : out)
    if (u (rng) < fraction)
      t = static_cast<int> (rng () % static_cast<std::uint64_t> (targets));
  return out;
}

double
fractionEqual (const std::vector<int>& a, const std::vector<int>& b)
{
  int same = 0;
  for (std::size_t i = 0; i < a.size (); ++i)
    same += a[i] == b[i] ? 1 : 0;
  return static_cast<double> (same) / static_cast<double> (a.size ());
}

/** An ellipsoid as a latitude-longitude mesh whose vertices come in mirror pairs across x = 0,
 * so that its left-right symmetry map is known exactly. Outward-oriented, poles included. */
Surface
symmetricEllipsoid (int rings, int segments)
{
  Surface s;
  const int n = 2 + (rings - 1) * segments;
  s.vertices.resize (n, 3);
  s.vertices.row (0) << 0, 0, 1.0;
  s.vertices.row (n - 1) << 0, 0, -1.0;
  for (int r = 1; r < rings; ++r)
    for (int j = 0; j < segments; ++j)
    {
      const double theta = M_PI * r / rings, phi = 2 * M_PI * j / segments + M_PI / 2;
      // Bumps even in x keep the mirror symmetry and break the others.
      const double bump = 1.0 + 0.15 * std::cos (3 * theta) * std::sin (phi) + 0.1 * std::cos (2 * phi);
      s.vertices.row (1 + (r - 1) * segments + j) << 1.4 * bump * std::sin (theta) * std::cos (phi),
          0.8 * bump * std::sin (theta) * std::sin (phi), std::cos (theta);
    }
  std::vector<Eigen::Vector3i> faces;
  auto at = [&] (int r, int j) { return 1 + (r - 1) * segments + (j % segments); };
  for (int j = 0; j < segments; ++j)
  {
    faces.emplace_back (0, at (1, j), at (1, j + 1));
    faces.emplace_back (n - 1, at (rings - 1, j + 1), at (rings - 1, j));
    for (int r = 1; r + 1 < rings; ++r)
    {
      faces.emplace_back (at (r, j), at (r + 1, j), at (r + 1, j + 1));
      faces.emplace_back (at (r, j), at (r + 1, j + 1), at (r, j + 1));
    }
  }
  s.faces.resize (static_cast<Eigen::Index> (faces.size ()), 3);
  for (std::size_t f = 0; f < faces.size (); ++f)
    s.faces.row (static_cast<Eigen::Index> (f)) = faces[f].transpose ();
  // Outward: flip every face if the first one points inwards.
  const Eigen::RowVector3d a = s.vertices.row (s.faces (1, 0)), b = s.vertices.row (s.faces (1, 1)),
                           c = s.vertices.row (s.faces (1, 2));
  if ((b - a).cross (c - a).dot ((a + b + c) / 3.0) < 0)
    s.faces.col (1).swap (s.faces.col (2));
  return s;
}

/** The vertex at each vertex's mirror position (x -> -x). */
std::vector<int>
mirrorPartners (const Surface& s)
{
  std::vector<int> partner (static_cast<std::size_t> (s.numVertices ()));
  for (int i = 0; i < s.numVertices (); ++i)
  {
    Eigen::RowVector3d p = s.vertices.row (i);
    p.x () = -p.x ();
    (s.vertices.rowwise () - p).rowwise ().squaredNorm ().minCoeff (&partner[static_cast<std::size_t> (i)]);
  }
  return partner;
}

DescriptorMatrix
randomUnitRows (int n, int d, std::uint64_t seed)
{
  std::mt19937_64 rng (seed);
  std::normal_distribution<float> g;
  DescriptorMatrix m (n, d);
  for (Eigen::Index k = 0; k < m.size (); ++k)
    m.data ()[k] = g (rng);
  m.rowwise ().normalize ();
  return m;
}

DescriptorMatrix
rowsOf (const DescriptorMatrix& m, const std::vector<int>& rows)
{
  DescriptorMatrix out (static_cast<Eigen::Index> (rows.size ()), m.cols ());
  for (std::size_t i = 0; i < rows.size (); ++i)
    out.row (static_cast<Eigen::Index> (i)) = m.row (rows[i]);
  return out;
}

/** \a s described by random unit rows (seed \a seed) with a 32-eigenpair basis, and a source
 * whose descriptors are the target's rows \a source_rows: source vertex i looks like target
 * vertex source_rows[i]. */
struct DescribedPair
{
  DescribedShape source, target;
};

DescribedPair
describedPair (const Surface& s, std::uint64_t seed, const std::vector<int>& source_rows)
{
  DescribedPair p;
  p.target.surface = &s;
  p.target.descriptors = randomUnitRows (s.numVertices (), 16, seed);
  p.target.basis = unitAreaEigenpairs (s, 32);
  p.source = p.target;
  p.source.descriptors = rowsOf (p.target.descriptors, source_rows);
  return p;
}

/** A bumpy shape, a renumbered copy of it, both bases (32 eigenpairs) and the true map with a
 * fraction \a wrong of its matches replaced by random vertices (seeds \a seed and seed + 2). */
struct PermutedPair
{
  Surface a, b;
  std::vector<int> perm, noisy;
  Eigenpairs ea, eb;
};

PermutedPair
permutedPair (int vertices, std::uint64_t seed, double wrong)
{
  PermutedPair p;
  p.a = sgsoft_test::makeBumpyShape (vertices);
  p.b = permuted (p.a, p.perm, seed);
  p.ea = unitAreaEigenpairs (p.a, 32);
  p.eb = unitAreaEigenpairs (p.b, 32);
  p.noisy = corrupted (p.perm, wrong, p.b.numVertices (), seed + 2);
  return p;
}

ZoomOutOptions
smallZoomOut ()
{
  ZoomOutOptions o;
  o.initial_size = 8;
  o.final_size = 32;
  o.step = 4;
  o.samples = 500;
  return o;
}

} // namespace

TEST (ZoomOut, RecoversAPermutedCopyFromAMapWithAQuarterWrong)
{
  const PermutedPair p = permutedPair (1200, 5, 0.25);
  ASSERT_LT (fractionEqual (p.noisy, p.perm), 0.8);
  const std::vector<int> refined = zoomOut (p.ea, p.eb, p.noisy, smallZoomOut ());
  EXPECT_GT (fractionEqual (refined, p.perm), 0.97);
}

TEST (ZoomOut, OrthogonalFitsRecoverMoreThanFreeOnes)
{
  // The fit from a map with wrong matches is shrunk towards zero; projecting it back onto the
  // orthogonal matrices is what lets the first steps override the wrong matches.
  const PermutedPair p = permutedPair (1200, 11, 0.6);
  ZoomOutOptions o = smallZoomOut ();
  const double orthogonal = fractionEqual (zoomOut (p.ea, p.eb, p.noisy, o), p.perm);
  o.orthogonal = false;
  const double free = fractionEqual (zoomOut (p.ea, p.eb, p.noisy, o), p.perm);
  EXPECT_GT (orthogonal, free + 0.05) << "orthogonal " << orthogonal << ", free " << free;
}

TEST (ZoomOut, SearchThroughSampleCellsFindsTheExhaustiveSearchsMatches)
{
  // The last step searches only the cells of the target samples nearest to each vertex; on a
  // smooth embedding the true nearest neighbour is nearly always in one of them.
  const PermutedPair p = permutedPair (2000, 17, 0.3);
  ZoomOutOptions o = smallZoomOut ();
  ASSERT_GT (o.final_probes, 0);
  ASSERT_LT (2 * o.samples, p.b.numVertices ()); // so that the cells are used
  const std::vector<int> through_cells = zoomOut (p.ea, p.eb, p.noisy, o);
  o.final_probes = 0;
  const std::vector<int> exhaustive = zoomOut (p.ea, p.eb, p.noisy, o);
  EXPECT_GT (fractionEqual (through_cells, exhaustive), 0.99);
  // ... and the comparison is of a map worth having (0.88 of the permutation recovered: the bumpy
  // sphere's near-repeated eigenvalues cost the rest at 32 eigenfunctions).
  EXPECT_GT (fractionEqual (exhaustive, p.perm), 0.8);
}

TEST (ZoomOut, KeptCellsServeTheSameTargetAndRefuseAnother)
{
  const PermutedPair p = permutedPair (1200, 23, 0.25);
  const std::vector<int> other = corrupted (p.perm, 0.4, p.b.numVertices (), 31);
  const ZoomOutOptions o = smallZoomOut ();
  ZoomOutCells cells;
  const std::vector<int> first = zoomOut (p.ea, p.eb, p.noisy, o, nullptr, nullptr, &cells);
  ASSERT_FALSE (cells.start.empty ());
  EXPECT_EQ (first, zoomOut (p.ea, p.eb, p.noisy, o));
  EXPECT_EQ (zoomOut (p.ea, p.eb, other, o, nullptr, nullptr, &cells), zoomOut (p.ea, p.eb, other, o));
  // Cells of a 1200-vertex target do not fit a target of another size.
  const Surface c = sgsoft_test::makeBumpyShape (1500);
  const Eigenpairs ec = unitAreaEigenpairs (c, 32);
  std::vector<int> onto_c (static_cast<std::size_t> (p.a.numVertices ()), 0);
  EXPECT_THROW (zoomOut (p.ea, ec, onto_c, o, nullptr, nullptr, &cells), std::invalid_argument);
}

TEST (ZoomOut, RefusesMapsAndSizesThatDoNotFit)
{
  const Surface a = sgsoft_test::makeBumpyShape (400);
  const Eigenpairs e = unitAreaEigenpairs (a, 16);
  std::vector<int> identity (static_cast<std::size_t> (a.numVertices ()));
  std::iota (identity.begin (), identity.end (), 0);
  ZoomOutOptions o;
  o.initial_size = 4;
  o.final_size = 16;
  EXPECT_NO_THROW (zoomOut (e, e, identity, o));
  std::vector<int> short_map (identity.begin (), identity.end () - 1);
  EXPECT_THROW (zoomOut (e, e, short_map, o), std::invalid_argument);
  std::vector<int> out_of_range = identity;
  out_of_range[3] = a.numVertices ();
  EXPECT_THROW (zoomOut (e, e, out_of_range, o), std::invalid_argument);
  o.final_size = 17;
  EXPECT_THROW (zoomOut (e, e, identity, o), std::invalid_argument);
}

TEST (VertexOrientation, PlusOneForTheIdentityAndMinusOneForTheMirrorSwap)
{
  const Surface s = symmetricEllipsoid (14, 24);
  const std::vector<int> partner = mirrorPartners (s);
  std::vector<int> identity (partner.size ());
  std::iota (identity.begin (), identity.end (), 0);
  EXPECT_GT (vertexOrientation (s, s, identity).minCoeff (), 0.99);
  EXPECT_LT (vertexOrientation (s, s, partner).maxCoeff (), -0.99);
}

TEST (DenseMap, LeftRightDecisionUndoesAWholeMirrorSwap)
{
  // Descriptors that send every vertex to its mirror partner (what a network that took the
  // wrong side would give), and mirrored descriptors that send it to itself.
  const Surface s = symmetricEllipsoid (14, 24);
  const std::vector<int> partner = mirrorPartners (s);
  const auto [source, target] = describedPair (s, 3, partner);
  const DescriptorMatrix mirrored = target.descriptors;

  DenseMapOptions o;
  o.zoomout = smallZoomOut ();
  const DenseMap plain = denseMap (source, target, o, [&] { return mirrored; });
  EXPECT_FALSE (plain.tried_alternative);
  EXPECT_GT (fractionEqual (plain.source_to_target, partner), 0.95);

  o.left_right = true;
  const DenseMap decided = denseMap (source, target, o, [&] { return mirrored; });
  ASSERT_TRUE (decided.tried_alternative);
  EXPECT_NE (decided.choice, MapChoice::Direct);
  EXPECT_LT (decided.direct_orientation, -0.9);
  EXPECT_GT (decided.orientation, 0.9);
  std::vector<int> identity (partner.size ());
  std::iota (identity.begin (), identity.end (), 0);
  EXPECT_GT (fractionEqual (decided.source_to_target, identity), 0.95);
  EXPECT_EQ (decided.others.size (), 2u);
}

TEST (DenseMap, KeepsAMapThatKeepsOrientationAndMakesAlternativesOnlyBelowTheThreshold)
{
  // The identity keeps orientation (score near +1): by default the mirrored descriptors are not
  // even computed. With the threshold at 1 they are, and the direct map still wins.
  const Surface s = symmetricEllipsoid (14, 24);
  DescribedShape shape;
  shape.surface = &s;
  shape.descriptors = randomUnitRows (s.numVertices (), 16, 9);
  shape.basis = unitAreaEigenpairs (s, 32);
  const DescriptorMatrix mirrored = rowsOf (shape.descriptors, mirrorPartners (s));
  int mirrored_passes = 0;
  const MirroredDescriptors count_passes = [&] {
    ++mirrored_passes;
    return mirrored;
  };
  DenseMapOptions o;
  o.zoomout = smallZoomOut ();
  o.left_right = true;
  const DenseMap gated = denseMap (shape, shape, o, count_passes);
  EXPECT_GT (gated.direct_orientation, o.min_orientation);
  EXPECT_FALSE (gated.tried_alternative);
  EXPECT_EQ (mirrored_passes, 0);
  EXPECT_TRUE (gated.others.empty ());

  o.min_orientation = 1.0;
  const DenseMap always = denseMap (shape, shape, o, count_passes);
  EXPECT_TRUE (always.tried_alternative);
  EXPECT_EQ (mirrored_passes, 1);
  EXPECT_EQ (always.choice, MapChoice::Direct);
  EXPECT_GT (always.orientation, 0.9);
  EXPECT_EQ (always.source_to_target, gated.source_to_target);
}

TEST (DenseMap, SaysWhenABasisHoldsFewerEigenpairsThanAsked)
{
  // A basis smaller than ZoomOut's last size is used as it is, and the map says so (the apps
  // print a note) rather than pass for the refinement asked for.
  const Surface s = symmetricEllipsoid (14, 24);
  DescribedShape shape;
  shape.surface = &s;
  shape.descriptors = randomUnitRows (s.numVertices (), 16, 9);
  shape.basis = unitAreaEigenpairs (s, 24);
  DenseMapOptions o;
  o.zoomout = smallZoomOut ();
  o.zoomout.final_size = 32;
  EXPECT_EQ (denseMap (shape, shape, o).basis_size, 24);
  shape.basis = unitAreaEigenpairs (s, 40);
  EXPECT_EQ (denseMap (shape, shape, o).basis_size, 32);
  o.refine = false;
  EXPECT_EQ (denseMap (shape, shape, o).basis_size, 0);
}

TEST (CorrespondenceEstimationSGSoft, RefinementMendsWrongMatchesAndNeedsBothBases)
{
  using Cloud = pcl::PointCloud<pcl::PointXYZ>;
  using Features = pcl::PointCloud<pcl::SGSoftSignature64>;
  const Surface a = sgsoft_test::makeBumpyShape (1200);
  std::vector<int> perm;
  const Surface b = permuted (a, perm, 21);
  // Target descriptors at random; the source's are the target's through the permutation, with a
  // third of them replaced by unrelated ones.
  const DescriptorMatrix target_descriptors = randomUnitRows (b.numVertices (), 64, 1);
  DescriptorMatrix source_descriptors = rowsOf (target_descriptors, perm);
  const DescriptorMatrix noise = randomUnitRows (a.numVertices (), 64, 2);
  std::mt19937_64 rng (4);
  for (int i = 0; i < a.numVertices (); ++i)
    if (rng () % 3 == 0)
      source_descriptors.row (i) = noise.row (i);
  auto cloudOf = [] (const Surface& s) {
    auto c = pcl::make_shared<Cloud> ();
    for (int i = 0; i < s.numVertices (); ++i)
      c->push_back (pcl::PointXYZ (static_cast<float> (s.vertices (i, 0)), static_cast<float> (s.vertices (i, 1)),
                                   static_cast<float> (s.vertices (i, 2))));
    return c;
  };
  auto featuresOf = [] (const DescriptorMatrix& d) {
    auto f = pcl::make_shared<Features> ();
    f->resize (static_cast<std::size_t> (d.rows ()));
    for (Eigen::Index i = 0; i < d.rows (); ++i)
      for (int k = 0; k < 64; ++k)
        (*f)[static_cast<std::size_t> (i)].descriptor[k] = d (i, k);
    return f;
  };
  pcl::registration::CorrespondenceEstimationSGSoft<pcl::PointXYZ, pcl::PointXYZ> ce;
  ce.setInputSource (cloudOf (a));
  ce.setInputTarget (cloudOf (b));
  ce.setSourceFeatures (featuresOf (source_descriptors));
  ce.setTargetFeatures (featuresOf (target_descriptors));
  auto correctFraction = [&] (const pcl::Correspondences& c) {
    int right = 0;
    for (const auto& m : c)
      right += m.index_match == perm[static_cast<std::size_t> (m.index_query)] ? 1 : 0;
    return static_cast<double> (right) / static_cast<double> (a.numVertices ());
  };
  pcl::Correspondences raw, refined;
  ce.determineCorrespondences (raw);
  ASSERT_EQ (raw.size (), static_cast<std::size_t> (a.numVertices ()));

  ZoomOutOptions z = smallZoomOut ();
  z.descriptor_weight = 0.5; // random descriptors: let the spectral embedding lead
  ce.setRefinement (true, z);
  ce.determineCorrespondences (refined);
  EXPECT_TRUE (refined.empty ()) << "refinement without bases must give nothing, not a raw map";

  ce.setSourceBasis (unitAreaEigenpairs (a, 32));
  ce.setTargetBasis (unitAreaEigenpairs (b, 32));
  ce.determineCorrespondences (refined);
  ASSERT_EQ (refined.size (), static_cast<std::size_t> (a.numVertices ()));
  EXPECT_LT (correctFraction (raw), 0.75);
  EXPECT_GT (correctFraction (refined), 0.95);
  for (const auto& m : refined)
    EXPECT_GE (m.distance, -1e-5f);
}

namespace {

/** On the symmetric ellipsoid: each vertex itself on the x >= 0 side and its mirror partner on
 * the other, the map of a network that took the wrong side for half of the body. */
std::vector<int>
halfMirrored (const Surface& s, const std::vector<int>& partner)
{
  std::vector<int> map (partner.size ());
  for (int i = 0; i < s.numVertices (); ++i)
    map[static_cast<std::size_t> (i)] = s.vertices (i, 0) >= 0 ? i : partner[static_cast<std::size_t> (i)];
  return map;
}

} // namespace

TEST (MapConsistency, TheTrueMapKeepsEveryAnchorAndHalfAMirrorSwapDoesNot)
{
  const Surface s = symmetricEllipsoid (14, 24);
  const std::vector<int> partner = mirrorPartners (s);
  std::vector<int> identity (partner.size ());
  std::iota (identity.begin (), identity.end (), 0);
  ConsistencyOptions o;
  o.anchors = 12;
  const MapConsistency consistency (s, s, o);

  const AnchorCheck right = consistency.check (identity);
  EXPECT_TRUE (right.allConsistent ());
  EXPECT_LT (right.mean_distortion, 1e-9);
  // The whole mirror swap keeps distances up to the mesh's diagonals, which do not mirror (the
  // check leaves it to orientation); half of it breaks them.
  const AnchorCheck swapped = consistency.check (partner);

  const AnchorCheck half = consistency.check (halfMirrored (s, partner));
  EXPECT_FALSE (half.allConsistent ());
  EXPECT_GT (half.mean_distortion, 2 * swapped.mean_distortion);
  EXPECT_THROW (consistency.check (std::vector<int> (3, 0)), std::invalid_argument);
}

TEST (MapConsistency, RepairSendsEachVertexToTheSideItsAnchorDistancesSay)
{
  // Descriptors that cannot tell a vertex from its mirror partner: only distances can.
  const Surface s = symmetricEllipsoid (14, 24);
  const std::vector<int> partner = mirrorPartners (s);
  DescriptorMatrix descriptors = randomUnitRows (s.numVertices (), 16, 5);
  for (int i = 0; i < s.numVertices (); ++i)
    if (s.vertices (i, 0) < 0)
      descriptors.row (i) = descriptors.row (partner[static_cast<std::size_t> (i)]);
  ConsistencyOptions o;
  o.anchors = 12;
  const MapConsistency consistency (s, s, o);
  const AnchorCheck half = consistency.check (halfMirrored (s, partner));
  ASSERT_GE (half.consistent.size (), 4u);

  std::vector<int> rows (partner.size ());
  std::iota (rows.begin (), rows.end (), 0);
  const std::vector<int> repaired = consistency.repairedMatches (half, half.consistent, descriptors, descriptors, rows);
  // The group decides which side is kept; every vertex follows it, the whole map turns into the
  // identity or the whole mirror swap.
  std::vector<int> identity = rows;
  EXPECT_GT (std::max (fractionEqual (repaired, identity), fractionEqual (repaired, partner)), 0.9);
  EXPECT_LT (consistency.check (repaired).mean_distortion, half.mean_distortion / 2);
}

TEST (DenseMap, AnchorCheckRepairsAHalfMirroredMapOnlyWhenAsked)
{
  // Descriptors that send the x < 0 half to its mirror partners; the target's descriptors are
  // random, so nothing but distances tells the halves apart after the swap.
  const Surface s = symmetricEllipsoid (14, 24);
  const std::vector<int> partner = mirrorPartners (s);
  const auto [source, target] = describedPair (s, 7, halfMirrored (s, partner));

  DenseMapOptions o;
  o.zoomout = smallZoomOut ();
  const DenseMap plain = denseMap (source, target, o);
  EXPECT_FALSE (plain.consistency_checked);

  o.consistency.enabled = true;
  o.consistency.anchors = 12;
  o.consistency.repair_above = 0.0;
  const DenseMap checked = denseMap (source, target, o);
  ASSERT_TRUE (checked.consistency_checked);
  ASSERT_FALSE (checked.weighed.empty ()) << "repairs made";
  EXPECT_LE (checked.distortion, checked.distortion_before);
  ASSERT_GE (checked.weighed.size (), 2u);
  if (checked.repaired)
    EXPECT_EQ (checked.unrepaired, checked.weighed.front ().map);
}
