// scan_oracle MODEL DATA_DIR NAME...: which inputs break on a one-view scan. For each FAUST_r
// shape NAME, its one-view scan as sgsoft_eval --partial-views 1 makes it (same seed) is matched
// (plain nearest descriptors) onto the whole mesh of the same shape, with its inputs as computed
// on the scan, and with groups of its per-point input channels replaced by those the whole shape
// (as a bare cloud of its vertices, the kind of input a scan is) gives the same points: spectral
// (log HKS and WKS), local-frame moments, orientation channels, all of them. A last row takes the
// whole cloud's descriptors of the scanned points: what the network gives them when geodesics,
// patches and every channel see the whole body. Error: distance on the mesh between the matched
// and the true vertex, x100 of sqrt(area); and the share of points matched within 0.05.
#include <pcl_sgsoft/descriptors/descriptor_matching.h>
#include <pcl_sgsoft/mesh/surface_io.h>
#include <pcl_sgsoft/mesh/surface_properties.h>
#include <pcl_sgsoft/model/sgsoft_model.h>
#include <pcl_sgsoft/eval/evaluation.h>

#include <iomanip>
#include <iostream>
#include <string>
#include <vector>

using namespace pcl::sgsoft;

namespace {

struct Score
{
  double mean = 0, within = 0;
};

Score
scoreMap (const Surface& mesh, const std::vector<int>& map, const std::vector<int>& truth)
{
  const double scale = std::sqrt (totalArea (mesh));
  Score s;
  for (std::size_t i = 0; i < map.size (); ++i)
  {
    const double d = (mesh.vertices.row (map[i]) - mesh.vertices.row (truth[i])).norm () / scale;
    s.mean += d;
    s.within += d < 0.05;
  }
  s.mean *= 100.0 / map.size ();
  s.within /= map.size ();
  return s;
}

/** \a scan's inputs with columns [first, first + count) taken from \a whole's rows of the same points. */
ShapeInputs
withColumnsOf (const ShapeInputs& scan, const ShapeInputs& whole, const std::vector<int>& source_vertex, int first, int count)
{
  ShapeInputs out = scan;
  for (std::size_t i = 0; i < source_vertex.size (); ++i)
    out.features.row (static_cast<Eigen::Index> (i)).segment (first, count) =
        whole.features.row (source_vertex[i]).segment (first, count);
  return out;
}

} // namespace

int
main (int argc, char** argv)
{
  if (argc < 4)
  {
    std::cerr << "usage: scan_oracle MODEL DATA_DIR NAME...\n";
    return 1;
  }
  const auto model = SGSoftModel::load (argv[1]);
  const ShapeInputOptions& options = model->config ().inputs;
  const int spectral = options.spectral.hks_scales + options.spectral.wks_energies;
  const int channels = inputChannels (options);
  const int orientation = static_cast<int> (options.orientation.pairs.size ());
  const int local = channels - spectral - orientation;
  std::cout << "shape\tpoints\tscan\t+spectral\t+local\t+orientation\t+all_channels\twhole_cloud   (mean x100 / share within 0.05)\n"
            << std::fixed << std::setprecision (2);
  for (int a = 3; a < argc; ++a)
  {
    const std::string name = argv[a];
    const Surface mesh = loadSurface (std::string (argv[2]) + "/FAUST_r/vtx_5k/" + name + ".off");
    const VirtualScan scan = benchmarkScan (mesh, name, 1); // as sgsoft_eval's partial mode
    Surface cloud;
    cloud.vertices = mesh.vertices;
    const DescriptorMatrix target = model->describe (computeShapeInputs (mesh, options));
    const ShapeInputs scan_inputs = computeShapeInputs (scan.surface, options);
    ShapeInputs cloud_inputs;
    try
    {
      cloud_inputs = computeShapeInputs (cloud, options);
    }
    catch (const std::exception& e)
    {
      std::cout << name << "\twhole cloud: " << e.what () << "\n";
      continue;
    }
    const auto matched = [&] (const DescriptorMatrix& d) {
      return scoreMap (mesh, exactNearestNeighbours (d, target, DescriptorMetric::Cosine).index, scan.source_vertex);
    };
    const auto run = [&] (const ShapeInputs& in) { return matched (model->describe (in)); };
    const DescriptorMatrix whole = model->describe (cloud_inputs);
    DescriptorMatrix whole_rows (static_cast<Eigen::Index> (scan.source_vertex.size ()), whole.cols ());
    for (std::size_t i = 0; i < scan.source_vertex.size (); ++i)
      whole_rows.row (static_cast<Eigen::Index> (i)) = whole.row (scan.source_vertex[i]);
    const Score scores[] = {run (scan_inputs),
                            run (withColumnsOf (scan_inputs, cloud_inputs, scan.source_vertex, 0, spectral)),
                            run (withColumnsOf (scan_inputs, cloud_inputs, scan.source_vertex, spectral, local)),
                            run (withColumnsOf (scan_inputs, cloud_inputs, scan.source_vertex, spectral + local, orientation)),
                            run (withColumnsOf (scan_inputs, cloud_inputs, scan.source_vertex, 0, channels)),
                            matched (whole_rows)};
    std::cout << name << "\t" << scan.surface.numVertices ();
    for (const Score& s : scores)
      std::cout << "\t" << s.mean << " / " << s.within;
    std::cout << "\n";
  }
  return 0;
}
