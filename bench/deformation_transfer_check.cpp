// deformation_transfer_check [--pairs N] [--seed S] [--work DIR] [--model FILE]: deformation
// transfer measured against ground truth on generated MakeHuman bodies. Each pair is two random
// bodies A and B and one random pose: A's change from rest to the pose is carried onto B at rest
// and compared with B generated in that pose (mean vertex distance over sqrt(area), centroids
// aligned), with three correspondences from B to A: the true one (both bodies have the
// template's vertices: the bound), SGSoft's (sgsoft_match's pipeline, default model,
// refinement on) and PCL FPFH's (nearest histograms at the tuned radius). The shapes are
// written to WORK (OFF: both bodies at rest and posed) so that the apps can read them. A benchmark program: run by hand.
#include "../apps/app_support.h"

#include <pcl_sgsoft/eval/pcl_baselines.h>
#include <pcl_sgsoft/eval/sgsoft_method.h>
#include <pcl_sgsoft/mesh/surface_io.h>
#include <pcl_sgsoft/mesh/surface_properties.h>
#include <pcl_sgsoft/registration/deformation_transfer.h>
#include <pcl_sgsoft/synth/human_generator.h>

#include <CLI/CLI.hpp>

#include <algorithm>
#include <filesystem>
#include <iomanip>
#include <iostream>
#include <random>

using namespace pcl::sgsoft;
using Vertices = Eigen::Matrix<double, Eigen::Dynamic, 3, Eigen::RowMajor>;

namespace {

double
alignedDistance (const Vertices& a, const Surface& truth)
{
  const Eigen::RowVector3d shift = truth.vertices.colwise ().mean () - a.colwise ().mean ();
  return ((a.rowwise () + shift) - truth.vertices).rowwise ().norm ().mean () / std::sqrt (totalArea (truth));
}

double
mean (const std::vector<double>& v)
{
  double s = 0;
  for (double x : v)
    s += x;
  return v.empty () ? 0.0 : s / static_cast<double> (v.size ());
}

} // namespace

int
main (int argc, char** argv)
{
  CLI::App app{"Deformation transfer against ground truth on generated MakeHuman bodies.", "deformation_transfer_check"};
  int pairs = 20;
  std::uint64_t seed = 1;
  std::string work = "build/deformation_transfer_check", model_path, makehuman = SGSOFT_DEFAULT_MAKEHUMAN_DIR;
  app.add_option ("--pairs", pairs, "Pose pairs")->capture_default_str ()->check (CLI::PositiveNumber);
  app.add_option ("--seed", seed, "Seed of the bodies and poses")->capture_default_str ();
  app.add_option ("--work", work, "Folder for the generated shapes")->capture_default_str ();
  app.add_option ("--model", model_path, "Model file (default: the shipped default model)");
  app.add_option ("--makehuman", makehuman, "MakeHuman data folder")->capture_default_str ();
  CLI11_PARSE (app, argc, argv);
  try
  {
    std::filesystem::create_directories (work);
    const HumanGenerator generator (std::make_shared<const MakeHumanAssets> (makehuman));
    const sgsoft_apps::LazyModel model (model_path);
    const FpfhMethod fpfh;
    std::mt19937_64 rng (seed);
    std::vector<double> at_rest, truth, sgsoft, pcl_fpfh;
    std::cout << "pair  at rest  true map  SGSoft  FPFH   (mean vertex distance / sqrt(area), x100)\n";
    for (int k = 0; k < pairs; ++k)
    {
      const HumanShape a = HumanGenerator::randomShape (rng), b = HumanGenerator::randomShape (rng);
      const HumanPose pose = HumanGenerator::randomPose (rng);
      const Surface a_rest = generator.generate (a), a_posed = generator.generate (a, pose);
      const Surface b_rest = generator.generate (b), b_posed = generator.generate (b, pose);
      const std::string a_path = work + "/pair" + std::to_string (k) + "_a_rest.off",
                        b_path = work + "/pair" + std::to_string (k) + "_b_rest.off";
      saveOff (a_path, a_rest);
      saveOff (b_path, b_rest);
      saveOff (work + "/pair" + std::to_string (k) + "_a_posed.off", a_posed);
      saveOff (work + "/pair" + std::to_string (k) + "_b_posed.off", b_posed);

      std::vector<int> identity (static_cast<std::size_t> (b_rest.numVertices ()));
      for (std::size_t i = 0; i < identity.size (); ++i)
        identity[i] = static_cast<int> (i);
      const auto m = sgsoft_apps::matchFiles (a_path, b_path, model, DenseMapOptions (), sgsoft_apps::Directions::Backward);
      const auto histograms = exactNearestNeighbours (fpfh.compute (b_rest), fpfh.compute (a_rest), DescriptorMetric::Euclidean);

      at_rest.push_back (100 * alignedDistance (b_rest.vertices, b_posed));
      truth.push_back (100 * alignedDistance (transferDeformation (a_rest, a_posed, b_rest, identity), b_posed));
      sgsoft.push_back (100 * alignedDistance (transferDeformation (a_rest, a_posed, b_rest, m.target_to_source), b_posed));
      pcl_fpfh.push_back (100 * alignedDistance (transferDeformation (a_rest, a_posed, b_rest, histograms.index), b_posed));
      std::cout << std::fixed << std::setprecision (2) << std::setw (4) << k << "  " << std::setw (7) << at_rest.back ()
                << "  " << std::setw (8) << truth.back () << "  " << std::setw (6) << sgsoft.back () << "  "
                << std::setw (5) << pcl_fpfh.back () << std::endl;
    }
    std::cout << std::fixed << std::setprecision (2) << "mean  " << std::setw (7) << mean (at_rest) << "  "
              << std::setw (8) << mean (truth) << "  " << std::setw (6) << mean (sgsoft) << "  " << std::setw (5)
              << mean (pcl_fpfh) << "\n"
              << "SGSoft / true map " << mean (sgsoft) / mean (truth) << ", FPFH / SGSoft " << mean (pcl_fpfh) / mean (sgsoft)
              << " (" << pairs << " pairs, seed " << seed << ")\n";
  }
  catch (const std::exception& e)
  {
    std::cerr << "deformation_transfer_check: " << e.what () << "\n";
    return 1;
  }
  return 0;
}
