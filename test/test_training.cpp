// Smoke training on a generated dataset: the loss goes down, runs repeat, and a killed run resumes;
// and the Eigen inference path computes what the LibTorch modules do.
#include "support/test_shapes.h"
#include "support/tiny_benchmark.h"

#include "model/sgsoft_model_impl.h" // private headers: the check of the inference path
#include "train/torch_bridge.h"

#include <pcl_sgsoft/model/sgsoft_model.h>
#include <pcl_sgsoft/model/shape_inputs.h>
#include <pcl_sgsoft/train/mapped_set.h>
#include <pcl_sgsoft/train/trainer.h>

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <filesystem>
#include <random>

using namespace pcl::sgsoft;

namespace {

TrainConfig
smokeConfig (const std::string& dir)
{
  TrainConfig c;
  c.seed = 11;
  c.output = dir + "/model.sgsoft";
  c.checkpoint_dir = dir + "/checkpoints";
  c.data.dataset = dir + "/../data";
  c.data.template_shape = "blob0";
  c.data.shapes = {"blob1", "blob2"};
  c.data.parts = 4;
  c.data.cache_dir = dir + "/../cache";
  c.validation_shapes = {"blob3"};
  c.model.inputs.centres = 24;
  c.model.inputs.group_size = 12;
  c.model.inputs.spectral.eigenpairs = 16;
  c.model.vertex_width = 16;
  c.model.token_width = 16;
  c.model.layers = 1;
  c.model.heads = 2;
  c.model.ffn_width = 32;
  c.model.descriptor_dim = 8;
  c.model.parts = 4;
  c.model.distance_quantiles = 4;
  c.steps = 40;
  c.warmup_steps = 2;
  c.part_only_steps = 0; // the full loss from the start, so its trend is comparable
  c.blend_steps = 0;
  c.sample_vertices = 128;
  c.lr = 5e-3;
  c.log_every = 10;
  c.checkpoint_every = 10;
  c.validate_every = 40;
  return c;
}

const std::string&
workDirectory ()
{
  static const std::string dir = [] {
    const std::string d = sgsoft_test::freshDirectory ("training");
    sgsoft_test::writeTinyBenchmark (d + "/data", 4, 300);
    return d;
  }();
  return dir;
}

} // namespace

TEST (Training, SmokeRunLowersItsLossAndWritesAModel)
{
  const auto c = smokeConfig (workDirectory () + "/a");
  const auto r = trainModel (c, true);
  EXPECT_EQ (r.steps, 40);
  EXPECT_LT (r.last_loss, r.first_loss);
  EXPECT_GE (r.validation_error, 0.0);
  const auto model = SGSoftModel::load (c.output);
  EXPECT_EQ (model->config ().descriptor_dim, 8);
  EXPECT_NE (model->metadata.find ("blob0"), std::string::npos);
  // A model file validated on its own gives the figure the run reported.
  EXPECT_NEAR (validateModel (c, *model), r.validation_error, 1e-6);
  std::vector<std::pair<std::string, double>> per_shape;
  validateModel (c, *model, &per_shape);
  ASSERT_EQ (per_shape.size (), 1u);
  EXPECT_EQ (per_shape[0].first, "blob3");
  EXPECT_NEAR (per_shape[0].second, r.validation_error, 1e-6) << "one shape: its error is the run's";
  auto no_validation = c;
  no_validation.validation_shapes.clear ();
  EXPECT_THROW (validateModel (no_validation, *model), std::runtime_error);
}

TEST (Training, SameSeedSameRunAndResumeMatchesAnUninterruptedRun)
{
  const auto straight = smokeConfig (workDirectory () + "/b");
  const auto r1 = trainModel (straight, true);

  auto interrupted = smokeConfig (workDirectory () + "/c");
  interrupted.stop_after = 20; // "killed" after 20 steps, then started again
  trainModel (interrupted, true);
  interrupted.stop_after = -1;
  const auto r2 = trainModel (interrupted, false);
  EXPECT_EQ (r2.steps, 40);

  const Surface s = sgsoft_test::makeBumpyShape (500);
  const auto a = SGSoftModel::load (straight.output), b = SGSoftModel::load (interrupted.output);
  const auto inputs = computeShapeInputs (s, a->config ().inputs);
  EXPECT_LT ((a->describe (inputs) - b->describe (inputs)).cwiseAbs ().maxCoeff (), 1e-4f);
  EXPECT_NEAR (r1.last_loss, r2.last_loss, 1e-3);
}

TEST (Training, TestShapesAreRefused)
{
  TrainConfig c = smokeConfig (workDirectory () + "/d");
  const std::string faust = workDirectory () + "/faust_like";
  std::filesystem::create_directories (faust + "/vtx_5k/corres");
  for (const char* name : {"tr_reg_000", "tr_reg_085"})
  {
    sgsoft_test::writeText (faust + "/vtx_5k/" + name + ".off", "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n");
    sgsoft_test::writeText (faust + "/vtx_5k/corres/" + name + ".vts", "1\n2\n3\n");
    sgsoft_test::writeText (faust + "/vtx_5k/corres/" + name + ".sym.vts", "1\n2\n3\n");
  }
  c.data.dataset = faust;
  c.data.template_shape = "tr_reg_000";
  c.data.shapes = {"tr_reg_085"};
  c.data.parts = 1;
  try
  {
    trainModel (c, true);
    FAIL () << "training on a test shape must fail";
  }
  catch (const std::exception& e)
  {
    EXPECT_NE (std::string (e.what ()).find ("test shape"), std::string::npos) << e.what ();
  }
}

TEST (MappedSet, TemplateMapsAreReadCheckedAndFiltered)
{
  const std::string dir = sgsoft_test::freshDirectory ("template_map");
  sgsoft_test::writeText (dir + "/ok.map", "3\n1\n-1\n0\n");
  EXPECT_EQ (readTemplateMap (dir + "/ok.map", 4, 4), (std::vector<int>{3, 1, -1, 0}));
  auto errorOf = [&] (const std::string& text, int source, int target) {
    sgsoft_test::writeText (dir + "/bad.map", text);
    try
    {
      readTemplateMap (dir + "/bad.map", source, target);
    }
    catch (const std::exception& e)
    {
      return std::string (e.what ());
    }
    return std::string ("no error");
  };
  EXPECT_NE (errorOf ("0\n1\n", 3, 4).find ("2 lines"), std::string::npos);
  EXPECT_NE (errorOf ("0\n9\n", 2, 4).find ("outside"), std::string::npos);
  EXPECT_NE (errorOf ("0\nx\n", 2, 4).find ("line 2"), std::string::npos);
  EXPECT_THROW (readTemplateMap (dir + "/missing.map", 2, 2), std::runtime_error);

  // Four points on a line, 1 apart; the mirror is i -> 3 - i on both sides.
  DistanceMatrix d (4, 4);
  for (int i = 0; i < 4; ++i)
    for (int j = 0; j < 4; ++j)
      d (i, j) = static_cast<float> (std::abs (i - j));
  const std::vector<int> mirror{3, 2, 1, 0};
  EXPECT_DOUBLE_EQ (mirrorInconsistency ({0, 1, 2, 3}, mirror, mirror, d, 1.0), 0.0);
  EXPECT_DOUBLE_EQ (mirrorInconsistency ({0, 1, 2, 3}, mirror, mirror, d, 2.0), 0.0);
  // Vertex 0 sent to the other end (a left-right swap there): x = 0 and x = 3 are off by 3.
  EXPECT_DOUBLE_EQ (mirrorInconsistency ({3, 1, 2, 3}, mirror, mirror, d, 1.0), 1.5);

  std::vector<int> map{0, 1, 2, 3};
  const std::vector<int> inverse{0, 3, 2, 1}; // 1 and 3 come back 2 away
  EXPECT_EQ (keepCycleConsistent (map, inverse, d, 1.0), 2);
  EXPECT_EQ (map, (std::vector<int>{0, -1, 2, -1}));
}

TEST (MappedSet, ConfigNeedsEveryFieldAndARegisteredRun)
{
  const std::string dir = sgsoft_test::freshDirectory ("mapped_config");
  const std::string base = R"({"output": "m.sgsoft", "checkpoint_dir": "c", "data": {"dataset": "d", "template": "t", "train": ["a"], )";
  const std::string full = R"("makehuman_onto_template": {"makehuman": "mh", "set_dir": "s", "cache_dir": "k", "template_map": "m.map", "fraction": 0.3}}})";
  sgsoft_test::writeText (dir + "/ok.json", base + full);
  const TrainConfig c = loadTrainConfig (dir + "/ok.json");
  EXPECT_EQ (c.mapped_set.template_map, "m.map");
  EXPECT_DOUBLE_EQ (c.mapped_set.fraction, 0.3);
  EXPECT_TRUE (c.mapped_set.inverse_map.empty ());
  sgsoft_test::writeText (dir + "/no_map.json", base + R"("makehuman_onto_template": {"makehuman": "mh", "set_dir": "s", "cache_dir": "k"}}})");
  EXPECT_THROW (loadTrainConfig (dir + "/no_map.json"), std::runtime_error);
  sgsoft_test::writeText (dir + "/bad_fraction.json", base + R"("makehuman_onto_template": {"makehuman": "mh", "set_dir": "s", "cache_dir": "k", "template_map": "m", "fraction": 1.0}}})");
  EXPECT_THROW (loadTrainConfig (dir + "/bad_fraction.json"), std::runtime_error);
  std::string synthetic = base + full;
  synthetic.replace (synthetic.find ("\"dataset\""), 0, R"("source": "makehuman", "makehuman": "mh", "set_dir": "s", )");
  sgsoft_test::writeText (dir + "/synthetic.json", synthetic);
  try
  {
    loadTrainConfig (dir + "/synthetic.json");
    FAIL () << "a synthetic run cannot take a mapped set";
  }
  catch (const std::exception& e)
  {
    EXPECT_NE (std::string (e.what ()).find ("registered-set runs"), std::string::npos) << e.what ();
  }
}

TEST (MappedSet, FurtherScansAreReadAndBadValuesRefused)
{
  const std::string dir = sgsoft_test::freshDirectory ("mapped_scans_config");
  const auto config = [] (const std::string& scans) {
    return R"({"output": "m.sgsoft", "checkpoint_dir": "c", "data": {"dataset": "d", "template": "t", "train": ["a"], )"
           R"("makehuman_onto_template": {"makehuman": "mh", "set_dir": "s", "cache_dir": "k", "template_map": "m.map", "fraction": 0.3, )" +
           scans + "}}}";
  };
  sgsoft_test::writeText (dir + "/ok.json", config (R"("scan_variants": 4, "scan_all_round": 0.25)"));
  const TrainConfig c = loadTrainConfig (dir + "/ok.json");
  EXPECT_EQ (c.mapped_set.set.scan_variants, 4);
  EXPECT_DOUBLE_EQ (c.mapped_set.set.scans.all_round, 0.25);
  sgsoft_test::writeText (dir + "/negative.json", config (R"("scan_variants": -1)"));
  EXPECT_THROW (loadTrainConfig (dir + "/negative.json"), std::runtime_error);
  sgsoft_test::writeText (dir + "/round.json", config (R"("scan_all_round": 1.5)"));
  EXPECT_THROW (loadTrainConfig (dir + "/round.json"), std::runtime_error);
}

TEST (Training, ContinuationStartsFromItsModelAndKeepsSnapshots)
{
  const auto first = smokeConfig (workDirectory () + "/e");
  trainModel (first, true);
  const auto start = SGSoftModel::load (first.output);
  const auto inputs = computeShapeInputs (sgsoft_test::makeBumpyShape (500), start->config ().inputs);

  // No steps: the continuation's model is its starting model, standardisation included.
  auto still = smokeConfig (workDirectory () + "/f");
  still.init_model = first.output;
  still.steps = 0;
  trainModel (still, true);
  EXPECT_EQ ((SGSoftModel::load (still.output)->describe (inputs) - start->describe (inputs)).cwiseAbs ().maxCoeff (), 0.0f);

  auto more = smokeConfig (workDirectory () + "/g");
  more.init_model = first.output;
  more.constant_lr = true;
  more.steps = 20;
  more.snapshot_every = 10;
  trainModel (more, true);
  const std::string snapshots = more.checkpoint_dir + "/snapshots/";
  EXPECT_TRUE (std::filesystem::exists (snapshots + "step_000010.sgsoft"));
  const auto last = SGSoftModel::load (snapshots + "step_000020.sgsoft");
  EXPECT_EQ ((last->describe (inputs) - SGSoftModel::load (more.output)->describe (inputs)).cwiseAbs ().maxCoeff (), 0.0f);
  EXPECT_GT ((last->describe (inputs) - start->describe (inputs)).cwiseAbs ().maxCoeff (), 1e-4f);
  EXPECT_NE (SGSoftModel::load (more.output)->metadata.find (first.output), std::string::npos) << "names its start";

  auto other = smokeConfig (workDirectory () + "/h");
  other.init_model = first.output;
  other.model.descriptor_dim = 16;
  EXPECT_THROW (trainModel (other, true), ModelError);
}

TEST (Training, ScheduleAndSnapshotFieldsAreChecked)
{
  const std::string dir = sgsoft_test::freshDirectory ("schedule_config");
  const std::string base = R"({"output": "m.sgsoft", "checkpoint_dir": "c", "data": {"dataset": "d", "template": "t", "train": ["a"]}, )";
  sgsoft_test::writeText (dir + "/ok.json", base + R"("lr_schedule": "constant", "snapshot_every": 500, "init_model": "start.sgsoft"})");
  const TrainConfig c = loadTrainConfig (dir + "/ok.json");
  EXPECT_TRUE (c.constant_lr);
  EXPECT_EQ (c.snapshot_every, 500);
  EXPECT_EQ (c.init_model, "start.sgsoft");
  sgsoft_test::writeText (dir + "/bad_schedule.json", base + R"("lr_schedule": "linear"})");
  try
  {
    loadTrainConfig (dir + "/bad_schedule.json");
    FAIL () << "an unknown schedule must be refused";
  }
  catch (const std::exception& e)
  {
    EXPECT_NE (std::string (e.what ()).find ("lr_schedule"), std::string::npos) << e.what ();
  }
  sgsoft_test::writeText (dir + "/bad_snapshots.json", base + R"("snapshot_every": -1})");
  EXPECT_THROW (loadTrainConfig (dir + "/bad_snapshots.json"), std::runtime_error);
  sgsoft_test::writeText (dir + "/self.json", base + R"("init_model": "m.sgsoft"})");
  EXPECT_THROW (loadTrainConfig (dir + "/self.json"), std::runtime_error);
}

TEST (Training, StagesAreMergePatchesChainedIntoOneRun)
{
  const std::string dir = sgsoft_test::freshDirectory ("stages_config");
  const std::string base = R"({"output": "m.sgsoft", "checkpoint_dir": "c", "lr": 0.002, "steps": 100,
                                "data": {"dataset": "d", "template": "t", "train": ["a"]}, )";
  sgsoft_test::writeText (dir + "/staged.json", base + R"("stages": [{"name": "first", "steps": 10},
      {"lr": 0.0005, "model": {"inputs": {"centre_directions": true}}}, {"steps": 5, "init_model": "other.sgsoft"}]})");
  auto stages = loadTrainStages (dir + "/staged.json");
  ASSERT_EQ (stages.size (), 3u);
  EXPECT_EQ (stages[0].name, "first");
  EXPECT_EQ (stages[1].name, "stage 2");
  EXPECT_EQ (stages[0].config.steps, 10);
  EXPECT_EQ (stages[1].config.steps, 100) << "a stage keeps what it does not change";
  EXPECT_DOUBLE_EQ (stages[1].config.lr, 0.0005);
  EXPECT_FALSE (stages[0].config.model.inputs.centre_directions);
  EXPECT_TRUE (stages[1].config.model.inputs.centre_directions) << "nested keys merge";
  chainStages (stages);
  EXPECT_EQ (stages[0].config.output, "c/stage1.sgsoft");
  EXPECT_EQ (stages[0].config.checkpoint_dir, "c/stage1");
  EXPECT_TRUE (stages[0].config.init_model.empty ());
  EXPECT_EQ (stages[1].config.init_model, "c/stage1.sgsoft");
  EXPECT_EQ (stages[2].config.init_model, "other.sgsoft") << "a stage's own init_model wins";
  EXPECT_EQ (stages[2].config.output, "m.sgsoft");
  EXPECT_EQ (stages[2].config.checkpoint_dir, "c/stage3");

  EXPECT_THROW (loadTrainConfig (dir + "/staged.json"), std::runtime_error) << "stages are never silently ignored";
  EXPECT_EQ (loadTrainStages (dir + "/staged.json").size (), 3u);
  sgsoft_test::writeText (dir + "/own_output.json", base + R"("stages": [{"output": "x.sgsoft"}]})");
  EXPECT_THROW (loadTrainStages (dir + "/own_output.json"), std::runtime_error);
  sgsoft_test::writeText (dir + "/empty.json", base + R"("stages": []})");
  EXPECT_THROW (loadTrainStages (dir + "/empty.json"), std::runtime_error);
  sgsoft_test::writeText (dir + "/bad_stage.json", base + R"("stages": [{"lr": "fast"}]})");
  try
  {
    loadTrainStages (dir + "/bad_stage.json");
    FAIL () << "a bad field in a stage must be refused";
  }
  catch (const std::exception& e)
  {
    EXPECT_NE (std::string (e.what ()).find ("stage 1"), std::string::npos) << e.what ();
  }
}

TEST (Training, AContinuationMayGainCentreDirectionsAndHoldTheOtherHandednessChannelsBack)
{
  const auto first = smokeConfig (workDirectory () + "/i");
  trainModel (first, true);
  const auto start = SGSoftModel::load (first.output);

  // With no steps, the model that gains the centre directions (and the seen directions)
  // computes what its start does.
  auto still = smokeConfig (workDirectory () + "/j");
  still.init_model = first.output;
  still.model.inputs.centre_directions = true;
  still.model.inputs.seen_directions = true;
  still.steps = 0;
  trainModel (still, true);
  const Surface shape = sgsoft_test::makeBumpyShape (500);
  const auto gained = SGSoftModel::load (still.output);
  ASSERT_TRUE (gained->config ().inputs.centre_directions);
  EXPECT_LT (sgsoft_test::relativeDifference (gained->describe (computeShapeInputs (shape, gained->config ().inputs)),
                                              start->describe (computeShapeInputs (shape, start->config ().inputs))),
             1e-6);

  // Training on, with the other left-right channels held back on half the steps and the centre
  // directions zeroed on a quarter, moves it and stays finite.
  auto more = still;
  more.output = workDirectory () + "/k/model.sgsoft";
  more.checkpoint_dir = workDirectory () + "/k/checkpoints";
  more.steps = 20;
  more.handedness_dropout = 0.5;
  more.direction_dropout = 0.25;
  const TrainResult r = trainModel (more, true);
  EXPECT_TRUE (std::isfinite (r.last_loss));
  const auto trained = SGSoftModel::load (more.output);
  ShapeInputs in = computeShapeInputs (shape, trained->config ().inputs);
  const DescriptorMatrix trained_descriptors = trained->describe (in);
  EXPECT_GT (sgsoft_test::relativeDifference (trained_descriptors,
                                              gained->describe (computeShapeInputs (shape, gained->config ().inputs))),
             1e-4);
  // It has learnt to read the directions as the others see each centre (their means alone).
  in.centre_directions.seen_means *= -1.0f;
  EXPECT_GT (sgsoft_test::relativeDifference (trained->describe (in), trained_descriptors), 1e-6);
}

TEST (Training, CueDropoutIsChecked)
{
  const std::string dir = sgsoft_test::freshDirectory ("dropout_config");
  const std::string base = R"({"output": "m.sgsoft", "checkpoint_dir": "c", "data": {"dataset": "d", "template": "t", "train": ["a"]}, )";
  sgsoft_test::writeText (dir + "/ok.json", base + R"("handedness_dropout": 0.25, "model": {"inputs": {"centre_directions": true}}})");
  EXPECT_EQ (loadTrainConfig (dir + "/ok.json").handedness_dropout, 0.25);
  sgsoft_test::writeText (dir + "/range.json", base + R"("handedness_dropout": 1.5, "model": {"inputs": {"centre_directions": true}}})");
  EXPECT_THROW (loadTrainConfig (dir + "/range.json"), std::runtime_error);
  sgsoft_test::writeText (dir + "/blind.json",
                          base + R"("handedness_dropout": 0.5})");
  try
  {
    loadTrainConfig (dir + "/blind.json");
    FAIL () << "a dropout that would leave no left-right cue must be refused";
  }
  catch (const std::exception& e)
  {
    EXPECT_NE (std::string (e.what ()).find ("handedness_dropout"), std::string::npos) << e.what ();
  }
  // The centre directions' own dropout: both cues dropped on one step would leave none.
  const std::string directions = R"("model": {"inputs": {"centre_directions": true}}})";
  sgsoft_test::writeText (dir + "/both.json", base + R"("handedness_dropout": 0.5, "direction_dropout": 0.5, )" + directions);
  EXPECT_EQ (loadTrainConfig (dir + "/both.json").direction_dropout, 0.5);
  sgsoft_test::writeText (dir + "/over.json", base + R"("handedness_dropout": 0.5, "direction_dropout": 0.6, )" + directions);
  sgsoft_test::writeText (dir + "/no_directions.json", base + R"("direction_dropout": 0.3})");
  for (const char* bad : {"/over.json", "/no_directions.json"})
    try
    {
      loadTrainConfig (dir + bad);
      FAIL () << bad << " must be refused";
    }
    catch (const std::exception& e)
    {
      EXPECT_NE (std::string (e.what ()).find ("direction_dropout"), std::string::npos) << e.what ();
    }
}

// ---- the Eigen inference path against LibTorch's modules -------------------------------------

namespace {

/** Descriptors of \a inputs by the LibTorch modules holding \a model's tensors. */
DescriptorMatrix
torchDescriptors (const SGSoftModel& model, const ShapeInputs& inputs)
{
  SGSoftNetwork network = toTorchNetwork (model);
  torch::NoGradGuard no_grad;
  const auto d = network->forward (toTensors (inputs)).descriptors.contiguous ();
  DescriptorMatrix out (d.size (0), d.size (1));
  std::memcpy (out.data (), d.data_ptr<float> (), sizeof (float) * static_cast<std::size_t> (d.numel ()));
  return out;
}

/** A model whose every tensor is drawn at random (the zero-initialised modules too, so that all
 * of the network is exercised). */
std::unique_ptr<SGSoftModel>
randomisedModel (const ModelConfig& config, std::uint64_t seed)
{
  auto owned = std::make_unique<SGSoftModel> (config, seed);
  SGSoftModel& model = *owned;
  std::mt19937_64 rng (seed);
  std::normal_distribution<float> n (0.0f, 0.3f);
  for (auto& t : model.impl ().tensors)
    for (float& v : t.values)
      v = t.name == "input_std" ? 0.5f + std::abs (n (rng)) : v + n (rng) * 0.5f;
  model.impl ().rebuild ();
  return owned;
}

} // namespace

TEST (InferencePath, TensorNamesShapesAndOrderAreLibTorchs)
{
  for (bool directions : {false, true})
  {
    ModelConfig c = sgsoft_test::smallModelConfig ();
    c.inputs.centre_directions = c.inputs.seen_directions = directions;
    const auto ours = networkTensorShapes (c);
    const auto torchs = torchTensorShapes (c);
    ASSERT_EQ (ours.size (), torchs.size ());
    for (std::size_t t = 0; t < ours.size (); ++t)
    {
      EXPECT_EQ (ours[t].name, torchs[t].first);
      EXPECT_EQ (ours[t].shape, torchs[t].second) << ours[t].name;
    }
  }
}

TEST (InferencePath, EigenForwardIsLibTorchsToFloatRounding)
{
  const Surface shape = sgsoft_test::makeBumpyShape (900);
  for (int variant = 0; variant < 3; ++variant)
  {
    ModelConfig c = sgsoft_test::smallModelConfig (16, 2);
    c.inputs.centre_directions = c.inputs.seen_directions = variant >= 1;
    c.use_grouping = c.use_geodesic_encoding = variant != 2;
    const auto model_owned = randomisedModel (c, 7 + static_cast<std::uint64_t> (variant));
    const SGSoftModel& model = *model_owned;
    const ShapeInputs inputs = computeShapeInputs (shape, c.inputs);
    const DescriptorMatrix eigen = model.describe (inputs), torch = torchDescriptors (model, inputs);
    ASSERT_EQ (eigen.rows (), torch.rows ());
    EXPECT_LT ((eigen - torch).cwiseAbs ().maxCoeff (), 2e-5f) << "variant " << variant;
  }
}

TEST (InferencePath, TrainedModelSavesWhatItsModulesLearnt)
{
  // A copy into the modules and back is exact, and the identity follows the tensors.
  const auto model_owned = randomisedModel (sgsoft_test::smallModelConfig (), 3);
  const SGSoftModel& model = *model_owned;
  SGSoftNetwork network = toTorchNetwork (model);
  SGSoftModel back (model.config (), 99);
  EXPECT_NE (back.identity (), model.identity ());
  copyTorchNetwork (network, back);
  EXPECT_EQ (back.identity (), model.identity ());
}
