// time_pair SRC TGT [--model FILE] [--repeat N]: one pair from loaded meshes to the map with the
// SGSoft model, repeated; prints the median split (geodesics, spectral, local frames, network,
// retrieval, refinement, left-right decision), the model's size and the peak resident memory. A benchmark program: run by hand, not by ctest.
#include <pcl_sgsoft/eval/sgsoft_method.h>
#include <pcl_sgsoft/mesh/surface_io.h>
#include <pcl_sgsoft/model/sgsoft_model.h>
#include <pcl_sgsoft/model/shape_inputs.h>
#include <pcl_sgsoft/registration/dense_map.h>

#include <sys/resource.h>

#include <algorithm>
#include <CLI/CLI.hpp>

#include <chrono>
#include <future>
#include <iostream>
#include <map>

using namespace pcl::sgsoft;
using Clock = std::chrono::steady_clock;

int
main (int argc, char** argv)
{
  CLI::App app{"One pair from loaded meshes to the map, repeated: the median split.", "time_pair"};
  std::string source_path, target_path, model_path = defaultModelPath ();
  int repeat = 5;
  app.add_option ("SRC", source_path, "Source shape")->required ();
  app.add_option ("TGT", target_path, "Target shape")->required ();
  app.add_option ("--model", model_path, "Model file")->capture_default_str ();
  app.add_option ("--repeat", repeat, "Runs (the median is printed)")->capture_default_str ()->check (CLI::PositiveNumber);
  CLI11_PARSE (app, argc, argv);
  try
  {
    const auto model = SGSoftModel::load (model_path);
    const Surface src = loadSurface (source_path), tgt = loadSurface (target_path);
    std::map<std::string, std::vector<double>> t;
    for (int r = 0; r < repeat; ++r)
    {
      const auto start = Clock::now ();
      ShapeInputTimings ts, tt;
      // The two shapes' inputs are independent and are computed side by side.
      // With the eigenpairs refinement uses by default (as the apps ask for).
      const int basis = ZoomOutOptions ().final_size;
      auto target_inputs =
          std::async (std::launch::async, [&] { return computeShapeInputs (tgt, model->config ().inputs, &tt, basis); });
      const auto si = computeShapeInputs (src, model->config ().inputs, &ts, basis);
      const auto ti = target_inputs.get ();
      const auto inputs_done = Clock::now ();
      const auto ds = model->describe (si), dt = model->describe (ti);
      const auto network_done = Clock::now ();
      const auto nn = exactNearestNeighbours (ds, dt, DescriptorMetric::Cosine);
      const auto retrieval_done = Clock::now ();
      // Refinement (the apps' default) of the source -> target map, then the left-right
      // decision (--left-right: the mirrored source's network pass and two more refinements).
      DescribedShape source{&src, ds, si.eigenpairs}, target{&tgt, dt, ti.eigenpairs};
      DenseMapOptions refine;
      const auto refined = zoomOut (source.basis, target.basis, nn.index, refine.zoomout, &ds, &dt);
      const auto refine_done = Clock::now ();
      // As the apps make it (the alternatives only below DenseMapOptions::min_orientation), and
      // with the alternatives always made: the cost for a pair whose map needs them.
      DenseMapOptions decide;
      decide.left_right = true;
      const auto mirroredDescriptors = [&] {
        ShapeInputs mirrored = si;
        mirrorShapeInputs (model->config ().inputs, mirrored);
        return model->describe (mirrored);
      };
      const auto decided = denseMap (source, target, decide, mirroredDescriptors);
      DenseMapOptions always = decide;
      always.min_orientation = 1.0;
      const auto decided_always = denseMap (source, target, always, mirroredDescriptors);
      const auto end = Clock::now ();
      auto sec = [] (auto a, auto b) { return std::chrono::duration<double> (b - a).count (); };
      t["geodesics (per shape, in parallel)"].push_back (std::max (ts.geodesics, tt.geodesics));
      t["spectral (per shape)"].push_back (std::max (ts.spectral, tt.spectral));
      t["local frames (per shape)"].push_back (std::max (ts.local, tt.local));
      t["inputs, both shapes (wall)"].push_back (sec (start, inputs_done));
      t["network, two passes"].push_back (sec (inputs_done, network_done));
      t["retrieval"].push_back (sec (network_done, retrieval_done));
      t["refinement (default)"].push_back (sec (retrieval_done, refine_done));
      t["left-right decision (--left-right)"].push_back (decided.seconds_decision);
      t["left-right decision, alternatives made (--min-orientation 1)"].push_back (decided_always.seconds_decision);
      t["total, default (inputs, network, retrieval, refinement)"].push_back (sec (start, refine_done));
      (void) refined;
      (void) end;
    }
    std::cout << "pair " << source_path << " (" << src.numVertices () << " vertices) -> " << target_path << " ("
              << tgt.numVertices () << " vertices), model " << model_path << " (" << model->parameterCount ()
              << " parameters), " << repeat << " runs, medians in seconds:\n";
    for (auto& [name, v] : t)
    {
      std::sort (v.begin (), v.end ());
      std::cout << "  " << name << ": " << v[v.size () / 2] << "\n";
    }
    rusage usage{};
    getrusage (RUSAGE_SELF, &usage);
    std::cout << "  peak resident memory: " << usage.ru_maxrss / 1024.0 << " MB\n";
  }
  catch (const std::exception& e)
  {
    std::cerr << "time_pair: " << e.what () << "\n";
    return 1;
  }
  return 0;
}
