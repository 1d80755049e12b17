// The network through its public API: invariance, handedness, model files and their errors.
#include "support/test_shapes.h"

#include <pcl_sgsoft/mesh/surface_validation.h>
#include <pcl_sgsoft/model/sgsoft_model.h>
#include <pcl_sgsoft/model/shape_inputs.h>

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <iterator>

using namespace pcl::sgsoft;

namespace {

ModelConfig
smallConfig ()
{
  return sgsoft_test::smallModelConfig ();
}

std::string
errorOf (const std::string& path)
{
  try
  {
    SGSoftModel::load (path);
  }
  catch (const ModelError& e)
  {
    return e.what ();
  }
  return "";
}

/** The message of the error modelConfigFromJson() throws for \a json ("" when it accepts it). */
std::string
configErrorOf (const std::string& json)
{
  try
  {
    modelConfigFromJson (json);
  }
  catch (const std::runtime_error& e)
  {
    return e.what ();
  }
  return "";
}

} // namespace

TEST (SGSoftModel, DescriptorsAreUnitAndInvariantToRigidMotionAndScale)
{
  const SGSoftModel model (smallConfig (), 3);
  const Surface s = sgsoft_test::makeBumpyShape (1500);
  const DescriptorMatrix a = model.describe (s);
  ASSERT_EQ (a.rows (), s.numVertices ());
  ASSERT_EQ (a.cols (), 16);
  EXPECT_NEAR (a.rowwise ().norm ().minCoeff (), 1.0f, 1e-4f);
  const DescriptorMatrix moved = model.describe (sgsoft_test::rigidlyMoved (s, 3.0));
  const double rigid = (a - moved).rowwise ().norm ().mean ();
  EXPECT_LT (rigid, 0.01) << "rotation, translation and scale leave the descriptors (nearly) unchanged";
  const DescriptorMatrix mirror = model.describe (sgsoft_test::mirrored (s));
  const double mirrored = (a - mirror).rowwise ().norm ().mean ();
  EXPECT_GT (mirrored, 10 * rigid + 0.01) << "a mirror image is a different input";
}

TEST (SGSoftModel, SavedModelReloadsBitIdentically)
{
  const std::string dir = sgsoft_test::freshDirectory ("model_io");
  SGSoftModel model (smallConfig (), 5);
  model.metadata = R"({"note": "test"})";
  model.save (dir + "/m.sgsoft");
  const auto back = SGSoftModel::load (dir + "/m.sgsoft");
  EXPECT_EQ (back->metadata, model.metadata);
  EXPECT_EQ (back->config ().descriptor_dim, 16);
  EXPECT_EQ (back->parameterCount (), model.parameterCount ());
  const Surface s = sgsoft_test::makeBumpyShape (800);
  const auto inputs = computeShapeInputs (s, model.config ().inputs);
  EXPECT_EQ (model.describe (inputs), back->describe (inputs));
}

TEST (SGSoftModel, TheHeaderAloneGivesTheConfiguration)
{
  const std::string dir = sgsoft_test::freshDirectory ("model_header");
  ModelConfig config = smallConfig ();
  config.inputs.centres = 48; // not the default: the header must carry it
  SGSoftModel (config, 2).save (dir + "/m.sgsoft");
  EXPECT_EQ (modelConfigToJson (SGSoftModel::readConfig (dir + "/m.sgsoft")),
             modelConfigToJson (SGSoftModel::load (dir + "/m.sgsoft")->config ()));
  // Tensors past a readable header are not read: only load() finds them cut.
  const auto size = std::filesystem::file_size (dir + "/m.sgsoft");
  std::filesystem::copy_file (dir + "/m.sgsoft", dir + "/cut.sgsoft");
  std::filesystem::resize_file (dir + "/cut.sgsoft", size - 64);
  EXPECT_EQ (SGSoftModel::readConfig (dir + "/cut.sgsoft").inputs.centres, 48);
  EXPECT_NE (errorOf (dir + "/cut.sgsoft").find ("truncated or corrupt"), std::string::npos);
  // A header that is not there is refused with the file's name.
  sgsoft_test::writeText (dir + "/text.sgsoft", "not a model");
  try
  {
    SGSoftModel::readConfig (dir + "/text.sgsoft");
    ADD_FAILURE () << "a text file was read as a model header";
  }
  catch (const ModelError& e)
  {
    EXPECT_NE (std::string (e.what ()).find ("text.sgsoft: not a pcl_sgsoft model"), std::string::npos) << e.what ();
  }
}

TEST (SGSoftModel, AveragedModelsAreTheParameterMean)
{
  const auto a = std::make_shared<SGSoftModel> (smallConfig (), 1), b = std::make_shared<SGSoftModel> (smallConfig (), 2);
  const Surface s = sgsoft_test::makeBumpyShape (600);
  const auto inputs = computeShapeInputs (s, a->config ().inputs);
  // A model averaged with itself is itself.
  const auto self = SGSoftModel::average ({a, a});
  EXPECT_LT ((self->describe (inputs) - a->describe (inputs)).cwiseAbs ().maxCoeff (), 1e-6f);
  // Two different models: the mean of the parameters, so averaging the mean with a gives (3a + b) / 4,
  // and the average of {a, a, a, b} is that too.
  const auto mean = SGSoftModel::average ({a, b});
  const auto three_to_one = SGSoftModel::average ({a, a, a, b});
  const auto nested = SGSoftModel::average ({a, mean});
  EXPECT_LT ((three_to_one->describe (inputs) - nested->describe (inputs)).cwiseAbs ().maxCoeff (), 1e-5f);
  EXPECT_GT ((mean->describe (inputs) - a->describe (inputs)).cwiseAbs ().maxCoeff (), 1e-3f);
  ModelConfig other = smallConfig ();
  other.descriptor_dim = 8;
  EXPECT_THROW (SGSoftModel::average ({a, std::make_shared<SGSoftModel> (other, 1)}), ModelError);
  // Models that differ only in whether the odd moments are kept have the same tensors: they
  // average, into the first model's configuration.
  ModelConfig without = smallConfig ();
  without.inputs.local.odd_moments = false;
  const auto c = std::make_shared<SGSoftModel> (without, 2);
  c->copyParametersFrom (*b);
  const auto mixed = SGSoftModel::average ({a, c});
  EXPECT_TRUE (mixed->config ().inputs.local.odd_moments);
  EXPECT_TRUE (mixed->describe (inputs) == mean->describe (inputs));
  EXPECT_FALSE (SGSoftModel::average ({c, a})->config ().inputs.local.odd_moments);
  EXPECT_THROW (SGSoftModel::average ({}), ModelError);
}

TEST (SGSoftModel, BadModelFilesGiveClearErrors)
{
  const std::string dir = sgsoft_test::freshDirectory ("model_bad");
  EXPECT_NE (errorOf (dir + "/missing.sgsoft").find ("model file not found"), std::string::npos);
  SGSoftModel (smallConfig (), 1).save (dir + "/m.sgsoft");
  const auto size = std::filesystem::file_size (dir + "/m.sgsoft");
  std::filesystem::copy_file (dir + "/m.sgsoft", dir + "/cut.sgsoft");
  std::filesystem::resize_file (dir + "/cut.sgsoft", size / 2);
  const std::string cut = errorOf (dir + "/cut.sgsoft");
  EXPECT_NE (cut.find ("truncated or corrupt"), std::string::npos) << cut;
  EXPECT_NE (cut.find ("cut.sgsoft"), std::string::npos) << "the message names the file";
  sgsoft_test::writeText (dir + "/text.sgsoft", "not a model");
  EXPECT_NE (errorOf (dir + "/text.sgsoft").find ("truncated or corrupt"), std::string::npos);
  // A model of the old LibTorch format (a zip archive): the error names the conversion.
  sgsoft_test::writeText (dir + "/old.sgsoft", std::string ("PK\x03\x04", 4) + "archive/data.pkl");
  EXPECT_NE (errorOf (dir + "/old.sgsoft").find ("sgsoft_train --upgrade-model"), std::string::npos);
  // One flipped byte in the tensors fails the checksum.
  std::string bytes;
  {
    std::ifstream in (dir + "/m.sgsoft", std::ios::binary);
    bytes.assign (std::istreambuf_iterator<char> (in), {});
  }
  bytes[bytes.size () - 100] ^= 0x40;
  sgsoft_test::writeText (dir + "/flipped.sgsoft", bytes);
  EXPECT_NE (errorOf (dir + "/flipped.sgsoft").find ("checksum"), std::string::npos);
}

TEST (SGSoftModel, WrongInputSizeIsRefused)
{
  const SGSoftModel model (smallConfig (), 1);
  ModelConfig other = smallConfig ();
  other.inputs.spectral.hks_scales = 4;
  other.inputs.orientation = defaultOrientationPairs (4, other.inputs.spectral.wks_energies);
  const auto inputs = computeShapeInputs (sgsoft_test::makeBumpyShape (600), other.inputs);
  try
  {
    model.describe (inputs);
    FAIL ();
  }
  catch (const ModelError& e)
  {
    EXPECT_NE (std::string (e.what ()).find ("channels"), std::string::npos) << e.what ();
  }
}

TEST (ModelConfig, JsonRoundTripAndValidation)
{
  ModelConfig c = smallConfig ();
  c.use_grouping = false;
  const ModelConfig back = modelConfigFromJson (modelConfigToJson (c));
  EXPECT_EQ (back.token_width, 32);
  EXPECT_FALSE (back.use_grouping);
  EXPECT_EQ (back.inputs.local.radii, c.inputs.local.radii);
  EXPECT_THROW (modelConfigFromJson ("{\"token_width\": 30, \"heads\": 4}"), std::runtime_error);
  EXPECT_THROW (modelConfigFromJson ("{"), std::runtime_error);
}

TEST (ModelConfig, OrientationPairs)
{
  // Written out as explicit pairs and read back; "default" expands; absent (older model files): none.
  const ModelConfig c = smallConfig ();
  ASSERT_FALSE (c.inputs.orientation.pairs.empty ());
  EXPECT_EQ (modelConfigFromJson (modelConfigToJson (c)).inputs.orientation.pairs, c.inputs.orientation.pairs);
  const ModelConfig d = modelConfigFromJson (R"({"inputs": {"orientation_pairs": "default"}})");
  EXPECT_EQ (d.inputs.orientation.pairs, defaultOrientationPairs (16, 16).pairs);
  EXPECT_EQ (inputChannels (d.inputs), 16 + 16 + localFrameDescriptorSize () + 12);
  EXPECT_TRUE (modelConfigFromJson (R"({"inputs": {"centres": 64}})").inputs.orientation.pairs.empty ());
  const std::string error = configErrorOf (R"({"inputs": {"orientation_pairs": [[0, 99]]}})");
  EXPECT_NE (error.find ("[0, 99]"), std::string::npos) << "error: '" << error << "'";
}

TEST (ModelConfig, LocalOddMoments)
{
  // Kept unless a configuration says otherwise (older model files keep them); read back as
  // written; leaving them out with no orientation channels would leave no handedness at all.
  EXPECT_TRUE (modelConfigFromJson ("{}").inputs.local.odd_moments);
  ModelConfig c = smallConfig ();
  c.inputs.local.odd_moments = false;
  EXPECT_FALSE (modelConfigFromJson (modelConfigToJson (c)).inputs.local.odd_moments);
  const std::string error = configErrorOf (R"({"inputs": {"local_odd_moments": false}})");
  EXPECT_NE (error.find ("local_odd_moments"), std::string::npos) << "error: '" << error << "'";
}

TEST (ShapeInputs, WithoutOddMomentsOnlyTheOrientationChannelsTellAMirrorImage)
{
  const Surface s = sgsoft_test::makeBumpyShape (1500);
  auto o = smallConfig ().inputs;
  o.local.odd_moments = false;
  const ShapeInputs a = computeShapeInputs (s, o), m = computeShapeInputs (sgsoft_test::mirrored (s), o);
  const int spectral = o.spectral.hks_scales + o.spectral.wks_energies, local = localFrameDescriptorSize (o.local);
  const int orientation = static_cast<int> (o.orientation.pairs.size ());
  ASSERT_EQ (a.features.cols (), spectral + local + orientation);
  for (int r = 0; r < static_cast<int> (o.local.radii.size ()); ++r)
    for (int k : kLocalFrameOddMoments)
      EXPECT_EQ (a.features.col (spectral + kLocalFrameValuesPerRadius * r + k).cwiseAbs ().maxCoeff (), 0.0f);
  // Spectral and local channels agree with the mirror image's; the orientation channels are negated.
  const auto block = [] (const ShapeInputs& in, int first, int count) -> DescriptorMatrix {
    return in.features.middleCols (first, count);
  };
  EXPECT_LT (sgsoft_test::relativeDifference (block (a, 0, spectral + local), block (m, 0, spectral + local)), 1e-3);
  EXPECT_LT (sgsoft_test::relativeDifference (block (a, spectral + local, orientation), -block (m, spectral + local, orientation)), 1e-3);
  // With them (the default), the local channels differ too.
  const auto d = smallConfig ().inputs;
  const ShapeInputs b = computeShapeInputs (s, d), bm = computeShapeInputs (sgsoft_test::mirrored (s), d);
  EXPECT_GT (sgsoft_test::relativeDifference (block (b, spectral, local), block (bm, spectral, local)), 0.1);
}

TEST (SGSoftModel, ParametersCarryOverToAModelWithoutOddMoments)
{
  // A continuation may drop the odd local moments (no tensor changes shape); anything else
  // that differs is refused.
  const ModelConfig with = smallConfig ();
  ModelConfig without = with;
  without.inputs.local.odd_moments = false;
  const SGSoftModel source (with, 3);
  SGSoftModel target (without, 4);
  target.copyParametersFrom (source);
  const ShapeInputs in = computeShapeInputs (sgsoft_test::makeBumpyShape (800), without.inputs);
  EXPECT_TRUE (target.describe (in) == source.describe (in)) << "the same inputs, the same weights";
  ModelConfig wider = with;
  wider.descriptor_dim += 8;
  SGSoftModel other (wider, 5);
  EXPECT_THROW (other.copyParametersFrom (source), ModelError);
}

TEST (ShapeInputs, IsolatedVerticesTakeTheirNearestMeshVertexInputs)
{
  // Validation keeps isolated vertices (indices match the file). They must not enter the
  // spectrum: each would add a zero eigenvalue and shift every spectral channel.
  const Surface s = sgsoft_test::makeBumpyShape (1200);
  Surface with_extra = s;
  with_extra.vertices.conservativeResize (s.numVertices () + 1, 3);
  with_extra.vertices.row (s.numVertices ()) = s.vertices.row (17) * 1.001;
  const auto o = smallConfig ().inputs;
  const ShapeInputs a = computeShapeInputs (s, o), b = computeShapeInputs (with_extra, o);
  ASSERT_EQ (b.numVertices (), s.numVertices () + 1);
  EXPECT_LT ((b.features.topRows (s.numVertices ()) - a.features).norm () / a.features.norm (), 1e-4);
  EXPECT_LT ((b.features.row (s.numVertices ()) - a.features.row (17)).norm (), 1e-5);
  EXPECT_EQ (b.centres, a.centres);
  EXPECT_EQ (b.groups, a.groups);
  EXPECT_EQ (b.ungroup.centres.row (s.numVertices ()), a.ungroup.centres.row (17));
}

TEST (ShapeInputs, ALargerRefinementBasisComesFromTheSameSolveAndLeavesTheInputsAlone)
{
  // Refinement may ask for more eigenpairs than the model reads: one solve gives both, and the
  // spectral channels still come from the model's own count.
  const Surface s = sgsoft_test::makeBumpyShape (1200);
  const auto o = smallConfig ().inputs;
  const int extra = o.spectral.eigenpairs + 24;
  const ShapeInputs a = computeShapeInputs (s, o), b = computeShapeInputs (s, o, nullptr, extra);
  ASSERT_EQ (a.eigenpairs.vectors.cols (), o.spectral.eigenpairs);
  ASSERT_EQ (b.eigenpairs.vectors.cols (), extra);
  EXPECT_LT ((b.features - a.features).norm () / a.features.norm (), 1e-5);
  for (int k = 0; k < o.spectral.eigenpairs; ++k)
    EXPECT_NEAR (b.eigenpairs.values[k], a.eigenpairs.values[k], 1e-6 * (1.0 + a.eigenpairs.values[k])) << k;
  for (int k = o.spectral.eigenpairs; k < extra; ++k)
    EXPECT_GE (b.eigenpairs.values[k], b.eigenpairs.values[k - 1] - 1e-9) << k;
  // A basis larger than a small surface holds is cut to what it holds (one fewer than its vertices).
  const Surface small = sgsoft_test::makeBumpyShape (150);
  const ShapeInputs c = computeShapeInputs (small, o, nullptr, 400);
  ASSERT_EQ (c.eigenpairs.vectors.cols (), small.numVertices () - 1);
  for (int k = 1; k < small.numVertices () - 1; ++k)
    EXPECT_GE (c.eigenpairs.values[k], c.eigenpairs.values[k - 1] - 1e-9) << k;
}

TEST (ShapeInputs, ASecondComponentTakesItsNearestVerticesInputsOfTheLargest)
{
  // A small island (a noise fragment of a scan) must not enter the spectrum or the patches:
  // the largest component is described alone, and the island's vertices take the inputs of
  // their nearest vertex there.
  const Surface body = sgsoft_test::makeBumpyShape (1200);
  const Surface island = sgsoft_test::makeSphere (40, 0.05);
  Surface both = body;
  const int n = body.numVertices ();
  both.vertices.conservativeResize (n + island.numVertices (), 3);
  both.vertices.bottomRows (island.numVertices ()) = island.vertices.rowwise () + Eigen::RowVector3d (1.6, 0.0, 0.0);
  both.faces.conservativeResize (body.numFaces () + island.numFaces (), 3);
  both.faces.bottomRows (island.numFaces ()) = island.faces.array () + n;

  ValidationOptions strict;
  Surface refused = both;
  EXPECT_THROW (validateSurface (refused, strict), SurfaceError);
  ValidationOptions allow;
  allow.allow_components = true;
  Surface kept = both;
  const ValidationReport report = validateSurface (kept, allow);
  EXPECT_EQ (report.components, 2);
  EXPECT_EQ (kept.numVertices (), both.numVertices ());
  ASSERT_FALSE (report.notes.empty ());

  const auto o = smallConfig ().inputs;
  const ShapeInputs a = computeShapeInputs (body, o), b = computeShapeInputs (kept, o);
  ASSERT_EQ (b.numVertices (), both.numVertices ());
  EXPECT_LT ((b.features.topRows (n) - a.features).norm () / a.features.norm (), 1e-4);
  EXPECT_EQ (b.centres, a.centres);
  // Each island vertex takes the inputs of its own nearest body vertex.
  for (int i = n; i < both.numVertices (); ++i)
  {
    Eigen::Index nearest;
    (body.vertices.rowwise () - both.vertices.row (i)).rowwise ().squaredNorm ().minCoeff (&nearest);
    EXPECT_LT ((b.features.row (i) - a.features.row (nearest)).norm (), 1e-5) << "island vertex " << i;
    EXPECT_EQ (b.eigenpairs.mass[i], 0.0);
  }
}

TEST (SGSoftModel, AModelGainingCentreDirectionsFirstComputesWhatItContinues)
{
  // The centre-direction modules start with zero output, so a continuation that adds them
  // begins where its source ended; the reverse (dropping them) is refused.
  const ModelConfig without = smallConfig ();
  ModelConfig with = without;
  with.inputs.centre_directions = true;
  EXPECT_TRUE (modelConfigFromJson (modelConfigToJson (with)).inputs.centre_directions);
  EXPECT_FALSE (modelConfigFromJson ("{}").inputs.centre_directions) << "older model files have none";
  const SGSoftModel source (without, 3);
  SGSoftModel target (with, 4);
  EXPECT_GT (target.parameterCount (), source.parameterCount ());
  target.copyParametersFrom (source);
  const Surface s = sgsoft_test::makeBumpyShape (800);
  const ShapeInputs in = computeShapeInputs (s, with.inputs);
  ASSERT_EQ (in.centre_directions.sine.rows (), static_cast<Eigen::Index> (in.centres.size ()));
  EXPECT_LT (sgsoft_test::relativeDifference (target.describe (in), source.describe (in)), 1e-6);
  SGSoftModel back (without, 5);
  EXPECT_THROW (back.copyParametersFrom (target), ModelError);
  // Inputs computed without the directions are refused by a model that reads them.
  try
  {
    target.describe (computeShapeInputs (s, without.inputs));
    ADD_FAILURE () << "inputs without centre directions were accepted";
  }
  catch (const ModelError& e)
  {
    EXPECT_NE (std::string (e.what ()).find ("centre directions"), std::string::npos) << e.what ();
  }
}

TEST (SGSoftModel, AModelGainingSeenDirectionsFirstComputesWhatItContinues)
{
  // The directions as the other centres see each one: gained like the directions themselves,
  // and refused without them.
  ModelConfig with = smallConfig ();
  with.inputs.centre_directions = true;
  ModelConfig seen = with;
  seen.inputs.seen_directions = true;
  EXPECT_TRUE (modelConfigFromJson (modelConfigToJson (seen)).inputs.seen_directions);
  EXPECT_FALSE (modelConfigFromJson ("{}").inputs.seen_directions) << "older model files have none";
  EXPECT_THROW (modelConfigFromJson (R"({"inputs": {"seen_directions": true}})"), std::exception);
  const SGSoftModel source (with, 3);
  SGSoftModel target (seen, 4);
  EXPECT_GT (target.parameterCount (), source.parameterCount ());
  target.copyParametersFrom (source);
  const Surface s = sgsoft_test::makeBumpyShape (800);
  ShapeInputs in = computeShapeInputs (s, seen.inputs);
  EXPECT_LT (sgsoft_test::relativeDifference (target.describe (in), source.describe (in)), 1e-6);
  SGSoftModel back (with, 5);
  EXPECT_THROW (back.copyParametersFrom (target), ModelError);
  in.centre_directions.seen_means.resize (0, 0);
  try
  {
    target.describe (in);
    ADD_FAILURE () << "inputs without seen means were accepted";
  }
  catch (const ModelError& e)
  {
    EXPECT_NE (std::string (e.what ()).find ("seen_means"), std::string::npos) << e.what ();
  }
}
