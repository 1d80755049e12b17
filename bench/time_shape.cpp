// time_shape SHAPE [--model FILE] [--repeat N]: the inputs and network pass of one shape, each
// stage on one thread in turn (geodesic set-up, farthest-point solves, grouping, Laplacian
// eigenpairs (the model's, and refinement's larger basis), signatures, local frames, the last
// step, the network), medians in seconds.
// Tells where one shape's descriptors spend their time. A benchmark program, run by hand.
#include <pcl_sgsoft/descriptors/local_frame_descriptors.h>
#include <pcl_sgsoft/eval/sgsoft_method.h>
#include <pcl_sgsoft/descriptors/spectral_descriptors.h>
#include <pcl_sgsoft/geodesics/farthest_point_sampling.h>
#include <pcl_sgsoft/geodesics/grouping.h>
#include <pcl_sgsoft/mesh/surface_io.h>
#include <pcl_sgsoft/mesh/surface_properties.h>
#include <pcl_sgsoft/model/sgsoft_model.h>
#include <pcl_sgsoft/model/shape_inputs.h>
#include <pcl_sgsoft/registration/spectral_refinement.h>

#include <CLI/CLI.hpp>

#include <algorithm>
#include <chrono>
#include <iostream>
#include <map>

using namespace pcl::sgsoft;
using Clock = std::chrono::steady_clock;

int
main (int argc, char** argv)
{
  CLI::App app{"One shape's inputs and network pass, stage by stage on one thread (medians in seconds).", "time_shape"};
  std::string shape_path, model_path = defaultModelPath ();
  int repeat = 5;
  app.add_option ("SHAPE", shape_path, "Shape to describe")->required ();
  app.add_option ("--model", model_path, "Model file")->capture_default_str ();
  app.add_option ("--repeat", repeat, "Runs (the median is printed)")->capture_default_str ()->check (CLI::PositiveNumber);
  CLI11_PARSE (app, argc, argv);
  try
  {
    std::map<std::string, std::vector<double>> t;
    auto begin = Clock::now ();
    const auto model = SGSoftModel::load (model_path);
    t["0 model file (once)"].push_back (std::chrono::duration<double> (Clock::now () - begin).count ());
    const ShapeInputOptions& o = model->config ().inputs;
    begin = Clock::now ();
    Surface unit = loadSurface (shape_path);
    t["0 shape file, read and validated (once)"].push_back (std::chrono::duration<double> (Clock::now () - begin).count ());
    normalizeToUnitArea (unit);
    auto lap = [&] (const char* name, Clock::time_point& since) {
      const auto now = Clock::now ();
      t[name].push_back (std::chrono::duration<double> (now - since).count ());
      since = now;
    };
    const int refinement_basis = ZoomOutOptions ().final_size; // what the apps ask for
    for (int r = 0; r < repeat; ++r)
    {
      auto start = Clock::now ();
      const auto solver = makeGeodesicSolver (unit);
      lap ("1 geodesic set-up", start);
      const auto fps = farthestPointSampling (*solver, std::min (o.centres, unit.numVertices ()));
      lap ("2 farthest-point solves", start);
      const auto groups = groupVertices (fps.distances, o.group_size);
      const auto ungroup = ungroupingWeights (fps.distances, o.ungroup_k, o.ungroup_power, o.ungroup_eps);
      lap ("3 grouping", start);
      const auto lb = surfaceLaplacian (unit);
      lap ("4 Laplacian", start);
      const auto eig = smallestEigenpairs (lb, o.spectral.eigenpairs);
      lap ("5 eigenpairs", start);
      (void) smallestEigenpairs (lb, refinement_basis);
      lap ("5b eigenpairs for refinement (ZoomOutOptions::final_size; the model's are the first of them)", start);
      const auto hks = heatKernelSignature (eig, o.spectral);
      const auto wks = waveKernelSignature (eig, o.spectral);
      lap ("6 signatures", start);
      const auto local = localFrameDescriptors (unit, o.local);
      lap ("7 local frames", start);
      ShapeInputTimings stages;
      const auto inputs = computeShapeInputs (unit, o, &stages, refinement_basis);
      lap ("8 inputs, as the library computes them (wall, stages side by side)", start);
      t["8c of which geodesic stage (its own wall)"].push_back (stages.geodesics);
      t["8d of which spectral stage (its own wall)"].push_back (stages.spectral);
      t["8e of which local-frame stage (its own wall)"].push_back (stages.local);
      if (o.centre_directions)
        (void) centreDirections (unit, inputs.centres, inputs.centre_distances);
      lap ("8a of which centre directions", start);
      if (!o.orientation.pairs.empty ())
      {
        const int spectral = o.spectral.hks_scales + o.spectral.wks_energies;
        (void) orientationDescriptors (unit, inputs.features.leftCols (spectral), o.orientation);
      }
      lap ("8b of which orientation channels", start);
      const auto descriptors = model->describe (inputs);
      lap ("9 network", start);
      (void) groups, (void) ungroup, (void) hks, (void) wks, (void) local, (void) descriptors;
    }
    std::cout << "shape " << shape_path << " (" << unit.numVertices () << " vertices), " << repeat
              << " runs, medians in seconds:\n";
    for (auto& [name, v] : t)
    {
      std::sort (v.begin (), v.end ());
      std::cout << "  " << name << ": " << v[v.size () / 2] << "\n";
    }
  }
  catch (const std::exception& e)
  {
    std::cerr << "time_shape: " << e.what () << "\n";
    return 1;
  }
  return 0;
}
