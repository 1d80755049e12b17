// field_stats [MAKEHUMAN_DIR] [VERTICES...]: builds the MakeHuman template at each resolution
// (default 5000 and the full 13380-vertex body) and the correspondence field S~ on it, and
// prints what they cost: all-pairs geodesics time and memory, field build time, mean / min /
// max K_i, non-zeros, file size and load time, and the time of one sparse soft-target gather
// as the loss uses it (1024 sampled rows).
#include <pcl_sgsoft/field/correspondence_field.h>
#include <pcl_sgsoft/geodesics/heat_method.h>
#include <pcl_sgsoft/mesh/surface_properties.h>
#include <pcl_sgsoft/synth/human_template.h>

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <iostream>
#include <numeric>
#include <random>

using namespace pcl::sgsoft;

namespace {
double
since (std::chrono::steady_clock::time_point t)
{
  return std::chrono::duration<double> (std::chrono::steady_clock::now () - t).count ();
}
} // namespace

int
main (int argc, char** argv)
{
  const std::string makehuman = argc > 1 ? argv[1] : SGSOFT_DEFAULT_MAKEHUMAN_DIR;
  std::vector<int> sizes;
  for (int i = 2; i < argc; ++i)
    sizes.push_back (std::stoi (argv[i]));
  if (sizes.empty ())
    sizes = {5000, MakeHumanAssets::kBodyVertices};
  const HumanGenerator generator (std::make_shared<const MakeHumanAssets> (makehuman));
  for (int n : sizes)
  {
    auto t = std::chrono::steady_clock::now ();
    HumanTemplate tmpl;
    if (n >= MakeHumanAssets::kBodyVertices)
    {
      tmpl.surface = generator.generate (HumanShape ());
      tmpl.parts.labels = skinningPartLabels (generator.assets ());
    }
    else
      tmpl = buildHumanTemplate (generator, n);
    const double build_template = since (t);
    t = std::chrono::steady_clock::now ();
    const HeatMethodGeodesics heat (tmpl.surface);
    const DistanceMatrix d = heat.allPairs ();
    const double geodesics = since (t);
    t = std::chrono::steady_clock::now ();
    const CorrespondenceField field = buildCorrespondenceField (tmpl.surface, d, tmpl.parts.labels);
    const double build_field = since (t);
    const auto& k = field.neighbourhood_size;
    const double mean_k = std::accumulate (k.begin (), k.end (), 0.0) / static_cast<double> (k.size ());
    const std::string path = (std::filesystem::temp_directory_path () / "field_stats.sgfield").string ();
    saveCorrespondenceField (path, field);
    t = std::chrono::steady_clock::now ();
    const CorrespondenceField loaded = loadCorrespondenceField (path);
    const double load = since (t);
    // The loss gathers the S~ rows of the sampled anchors.
    std::mt19937 rng (1);
    std::uniform_int_distribution<int> pick (0, tmpl.surface.numVertices () - 1);
    t = std::chrono::steady_clock::now ();
    double checksum = 0;
    for (int s = 0; s < 1024; ++s)
      for (Eigen::SparseMatrix<float, Eigen::RowMajor>::InnerIterator it (loaded.weights, pick (rng)); it; ++it)
        checksum += it.value ();
    const double gather = since (t);
    std::cout << "template " << tmpl.surface.numVertices () << " vertices (built in " << build_template << " s)\n"
              << "  all-pairs heat geodesics: " << geodesics << " s, " << d.size () * sizeof (float) / 1e6 << " MB\n"
              << "  S~ build: " << build_field << " s; K_i mean " << mean_k << ", min " << *std::min_element (k.begin (), k.end ())
              << ", max " << *std::max_element (k.begin (), k.end ()) << "; non-zeros " << field.weights.nonZeros () << "\n"
              << "  S~ file: " << std::filesystem::file_size (path) / 1e6 << " MB, loads in " << 1000.0 * load << " ms\n"
              << "  loss gather of 1024 rows: " << 1000.0 * gather << " ms (row sums " << checksum / 1024 << ")\n";
  }
  return 0;
}
