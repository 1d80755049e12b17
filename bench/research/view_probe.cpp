// view_probe MODEL DATA_DIR SRC:TGT...: whether a one-view scan matches better onto virtual
// one-view scans of the target than onto its whole mesh. For each FAUST_r pair, the source's
// one-view scan (as sgsoft_eval --partial-views 1 makes it) is matched by plain nearest
// descriptors onto the target's whole mesh, and onto each of 8 virtual scans of the target from
// headings all round it (each scan's points carried back to the target vertices they came from).
// Printed per pair: the error of each (geodesic, x100 of sqrt(area)), and for each view two
// scores that need no ground truth: the mean cosine similarity of the matches and the share of
// mutual nearest neighbours.
#include <pcl_sgsoft/descriptors/descriptor_matching.h>
#include <pcl_sgsoft/eval/benchmark_dataset.h>
#include <pcl_sgsoft/eval/evaluation.h>
#include <pcl_sgsoft/eval/geodesic_error.h>
#include <pcl_sgsoft/mesh/surface_io.h>
#include <pcl_sgsoft/model/sgsoft_model.h>
#include <pcl_sgsoft/synth/virtual_scanner.h>

#include <cmath>
#include <iomanip>
#include <iostream>
#include <string>
#include <vector>

using namespace pcl::sgsoft;

namespace {

struct Matched
{
  std::vector<int> map; // per scan point, a target vertex
  double similarity = 0, mutual = 0;
};

Matched
match (const DescriptorMatrix& query, const DescriptorMatrix& reference, const std::vector<int>& reference_vertex)
{
  const auto forward = exactNearestNeighbours (query, reference, DescriptorMetric::Cosine);
  const auto backward = exactNearestNeighbours (reference, query, DescriptorMetric::Cosine);
  Matched m;
  for (std::size_t i = 0; i < forward.index.size (); ++i)
  {
    const int r = forward.index[i];
    m.map.push_back (reference_vertex.empty () ? r : reference_vertex[static_cast<std::size_t> (r)]);
    m.similarity += forward.score[i];
    m.mutual += backward.index[static_cast<std::size_t> (r)] == static_cast<int> (i);
  }
  m.similarity /= forward.index.size ();
  m.mutual /= forward.index.size ();
  return m;
}

} // namespace

int
main (int argc, char** argv)
{
  if (argc < 4)
  {
    std::cerr << "usage: view_probe MODEL DATA_DIR SRC:TGT...\n";
    return 1;
  }
  const auto model = SGSoftModel::load (argv[1]);
  const ShapeInputOptions& options = model->config ().inputs;
  const std::string dir = std::string (argv[2]) + "/FAUST_r/vtx_5k/";
  const std::string corres = std::string (argv[2]) + "/FAUST_r/vtx_5k/corres/";
  std::cout << std::fixed << std::setprecision (2);
  for (int a = 3; a < argc; ++a)
  {
    const std::string arg = argv[a];
    const std::string src = arg.substr (0, arg.find (':')), tgt = arg.substr (arg.find (':') + 1);
    const Surface x = loadSurface (dir + src + ".off"), y = loadSurface (dir + tgt + ".off");
    const auto gx = readVts (corres + src + ".vts"), gy = readVts (corres + tgt + ".vts");
    const VirtualScan scan = benchmarkScan (x, src, 1);
    std::vector<int> point_of (static_cast<std::size_t> (x.numVertices ()), -1);
    for (std::size_t i = scan.source_vertex.size (); i-- > 0;)
      point_of[static_cast<std::size_t> (scan.source_vertex[i])] = static_cast<int> (i);
    std::vector<int> source_gt, target_gt;
    for (std::size_t k = 0; k < gx.size (); ++k)
      if (point_of[static_cast<std::size_t> (gx[k])] >= 0)
      {
        source_gt.push_back (point_of[static_cast<std::size_t> (gx[k])]);
        target_gt.push_back (gy[k]);
      }
    const auto error = [&] (const std::vector<int>& map) {
      return 100.0 * mean (geodesicErrorsOnSurface (y, map, source_gt, target_gt));
    };
    const DescriptorMatrix scan_d = model->describe (computeShapeInputs (scan.surface, options));
    const Matched whole = match (scan_d, model->describe (computeShapeInputs (y, options)), {});
    std::cout << src << "->" << tgt << "  whole " << error (whole.map) << " (sim " << whole.similarity << ", mutual "
              << whole.mutual << ")\n";
    for (int h = 0; h < 8; ++h)
    {
      const double heading = 2 * M_PI * h / 8;
      VirtualScanOptions o;
      o.direction = Eigen::Vector3d (std::sin (heading), 0.0, -std::cos (heading));
      o.seed = 7 + h;
      const VirtualScan view = virtualScan (y, o);
      const Matched m = match (scan_d, model->describe (computeShapeInputs (view.surface, options)), view.source_vertex);
      std::cout << "   view " << h * 45 << "  " << error (m.map) << "  sim " << m.similarity << "  mutual " << m.mutual
                << "\n";
    }
  }
  return 0;
}
