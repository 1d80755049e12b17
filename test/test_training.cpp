// Smoke training on a generated dataset: the loss goes down, runs repeat, and a killed run resumes.
#include "support/test_shapes.h"
#include "support/tiny_benchmark.h"

#include <pcl_sgsoft/model/sgsoft_model.h>
#include <pcl_sgsoft/train/trainer.h>

#include <gtest/gtest.h>

#include <filesystem>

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
