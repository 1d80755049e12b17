// lifted_recall SRC TGT [--model FILE] [--working-resolution N] [--samples K]: how often the
// coarse-to-fine search of a raw map through working proxies (liftedMap()) finds the exact cosine
// nearest neighbour among all target vertices, on K source vertices spread over the shape, and
// what each costs. A benchmark program: run by hand, not by ctest.
#include <pcl_sgsoft/eval/sgsoft_method.h>
#include <pcl_sgsoft/mesh/surface_io.h>
#include <pcl_sgsoft/mesh/surface_validation.h>
#include <pcl_sgsoft/model/sgsoft_model.h>
#include <pcl_sgsoft/model/shape_inputs.h>
#include <pcl_sgsoft/registration/lifted_map.h>

#include <CLI/CLI.hpp>

#include <chrono>
#include <iostream>

using namespace pcl::sgsoft;

int
main (int argc, char** argv)
{
  CLI::App app{"Recall and cost of the coarse-to-fine search through working proxies against exact search.",
               "lifted_recall"};
  std::string source_path, target_path, model_path = defaultModelPath ();
  WorkingResolutionOptions working;
  int samples = 2000;
  app.add_option ("SRC", source_path, "Source shape")->required ();
  app.add_option ("TGT", target_path, "Target shape")->required ();
  app.add_option ("--model", model_path, "Model file")->capture_default_str ();
  app.add_option ("--working-resolution", working.vertices, "Proxy size")->capture_default_str ()->check (CLI::PositiveNumber);
  app.add_option ("--samples", samples, "Source vertices checked against exact search")->capture_default_str ()->check (CLI::PositiveNumber);
  CLI11_PARSE (app, argc, argv);
  try
  {
    const auto model = SGSoftModel::load (model_path);
    ValidationOptions load;
    load.allow_components = true;
    const Surface source = loadSurface (source_path, load), target = loadSurface (target_path, load);
    auto described = [&] (const Surface& s, WorkingProxy& proxy) {
      proxy = buildWorkingProxy (s, working);
      const DescriptorMatrix at_proxy = model->describe (computeShapeInputs (proxy.surface, model->config ().inputs));
      return std::make_pair (at_proxy, liftRows (proxy, at_proxy, true));
    };
    WorkingProxy sp, tp;
    const auto [source_proxy_d, source_d] = described (source, sp);
    const auto [target_proxy_d, target_d] = described (target, tp);
    using Clock = std::chrono::steady_clock;
    const auto start = Clock::now ();
    const auto proxy_map = exactNearestNeighbours (source_proxy_d, target_proxy_d, DescriptorMetric::Cosine).index;
    const LiftedShape a{&sp, source_d, &source}, b{&tp, target_d, &target};
    const auto lifted = liftedMap (a, b, proxy_map);
    const double seconds = std::chrono::duration<double> (Clock::now () - start).count ();
    const auto exact_start = Clock::now ();
    const double recall = liftedSearchRecall (a, b, lifted.index, samples);
    const double exact_seconds = std::chrono::duration<double> (Clock::now () - exact_start).count ();
    const int k = std::min (samples, source.numVertices ());
    std::cout << source_path << " (" << source.numVertices () << ", proxy " << sp.surface.numVertices () << ") -> " << target_path
              << " (" << target.numVertices () << ", proxy " << tp.surface.numVertices () << "): coarse-to-fine search "
              << seconds << " s for all " << source.numVertices () << " vertices; recall@1 against exact search "
              << recall << " on " << k << " vertices; exact search " << exact_seconds / k * source.numVertices ()
              << " s for all (extrapolated from the " << k << ")\n";
  }
  catch (const std::exception& e)
  {
    std::cerr << "lifted_recall: " << e.what () << "\n";
    return 1;
  }
  return 0;
}
