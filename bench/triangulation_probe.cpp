// triangulation_probe stats MESH...: how each mesh is triangulated: what loading repaired, boundary
//   edges and Euler characteristic (2 for a closed genus-0 surface), vertex count, triangle shape
//   (median and 90th percentile of longest edge^2 / (4/sqrt(3) area), 1 = equilateral), the
//   density gradient (vertex areas regressed in log on position: mean area of the last tenth of
//   the vertices along that direction over the first tenth), the sd of log vertex area, and the
//   valence histogram.
// triangulation_probe remesh IN IN.vts OUT_PREFIX iso EDGE | graded EDGE RATIO SEED | decimate N:
//   re-triangulates a benchmark shape (edge in sqrt(area) units) and carries its ground truth to
//   the nearest new vertex, writing OUT_PREFIX.off and OUT_PREFIX.vts (for sgsoft_match --gt).
// A diagnostic for discretisation robustness: run by hand.
#include <pcl_sgsoft/eval/benchmark_dataset.h>
#include <pcl_sgsoft/mesh/surface_io.h>
#include <pcl_sgsoft/mesh/surface_properties.h>
#include <pcl_sgsoft/mesh/surface_validation.h>
#include <pcl_sgsoft/synth/augmentation.h>

#include <Eigen/Dense>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <map>
#include <set>

using namespace pcl::sgsoft;

namespace {

double
quantile (std::vector<double> v, double q)
{
  std::sort (v.begin (), v.end ());
  return v[static_cast<std::size_t> (q * static_cast<double> (v.size () - 1))];
}

void
printStats (const std::string& path)
{
  Surface s = readSurfaceUnchecked (path);
  const ValidationReport report = validateSurface (s);
  std::map<std::pair<int, int>, int> edge_faces;
  for (int f = 0; f < s.numFaces (); ++f)
    for (int c = 0; c < 3; ++c)
    {
      const int a = s.faces (f, c), b = s.faces (f, (c + 1) % 3);
      ++edge_faces[{std::min (a, b), std::max (a, b)}];
    }
  long boundary = 0;
  for (const auto& e : edge_faces)
    boundary += e.second == 1;
  const long euler = static_cast<long> (s.numVertices ()) - static_cast<long> (edge_faces.size ()) + s.numFaces ();
  std::vector<double> shape;
  for (int f = 0; f < s.numFaces (); ++f)
  {
    const Eigen::RowVector3d a = s.vertices.row (s.faces (f, 0)), b = s.vertices.row (s.faces (f, 1)),
                             c = s.vertices.row (s.faces (f, 2));
    const double longest = std::max ({(a - b).squaredNorm (), (b - c).squaredNorm (), (c - a).squaredNorm ()});
    const double area = 0.5 * (b - a).cross (c - a).norm ();
    shape.push_back (area > 0 ? longest / (4.0 / std::sqrt (3.0) * area) : 1e9);
  }
  // Density gradient: log vertex area against position, least squares, over the vertices on
  // faces (an isolated vertex, kept by validation, has no area).
  const Eigen::VectorXd areas = vertexAreas (s);
  std::vector<int> on_faces;
  for (int v = 0; v < s.numVertices (); ++v)
    if (areas (v) > 0)
      on_faces.push_back (v);
  const auto m = static_cast<Eigen::Index> (on_faces.size ());
  Eigen::MatrixXd positions (m, 3);
  Eigen::VectorXd log_area (m);
  for (Eigen::Index i = 0; i < m; ++i)
  {
    positions.row (i) = s.vertices.row (on_faces[static_cast<std::size_t> (i)]);
    log_area (i) = std::log (areas (on_faces[static_cast<std::size_t> (i)]));
  }
  const Eigen::MatrixXd centred = positions.rowwise () - positions.colwise ().mean ();
  const Eigen::VectorXd deviation = (log_area.array () - log_area.mean ()).matrix ();
  const Eigen::Vector3d slope = centred.colPivHouseholderQr ().solve (deviation);
  std::vector<std::pair<double, double>> along;
  for (Eigen::Index i = 0; i < m; ++i)
    along.emplace_back (centred.row (i).dot (slope), log_area (i));
  std::sort (along.begin (), along.end ());
  const std::size_t tenth = along.size () / 10;
  double low = 0, high = 0;
  for (std::size_t i = 0; i < tenth; ++i)
  {
    low += along[i].second;
    high += along[along.size () - 1 - i].second;
  }
  const double sd = std::sqrt (deviation.array ().square ().mean ());
  std::map<int, int> valence;
  {
    std::vector<std::set<int>> neighbours (static_cast<std::size_t> (s.numVertices ()));
    for (int f = 0; f < s.numFaces (); ++f)
      for (int c = 0; c < 3; ++c)
      {
        neighbours[static_cast<std::size_t> (s.faces (f, c))].insert (s.faces (f, (c + 1) % 3));
        neighbours[static_cast<std::size_t> (s.faces (f, (c + 1) % 3))].insert (s.faces (f, c));
      }
    for (const auto& n : neighbours)
      ++valence[static_cast<int> (n.size ())];
  }
  std::cout << path << ": faces dropped on loading " << report.degenerate_faces_dropped + report.duplicate_faces_dropped +
                   report.non_manifold_faces_dropped
            << ", isolated vertices " << report.isolated_vertices_kept << ", boundary edges " << boundary
            << ", Euler characteristic " << euler << "; " << s.numVertices () << " vertices; triangle shape median " << std::fixed
            << std::setprecision (2) << quantile (shape, 0.5) << ", p90 " << quantile (shape, 0.9)
            << "; density gradient (area of last over first tenth) " << std::exp ((high - low) / tenth)
            << "; sd log area " << sd << "; valence";
  for (const auto& [k, n] : valence)
    if (100.0 * n / s.numVertices () >= 0.1)
      std::cout << " " << k << ":" << std::setprecision (1) << 100.0 * n / s.numVertices () << "%";
  std::cout << std::defaultfloat << "\n";
}

int
remesh (int argc, char** argv)
{
  const Surface s = loadSurface (argv[2]);
  const std::vector<int> gt = readVts (argv[3]);
  const std::string prefix = argv[4], mode = argv[5];
  const AnchoredSurface start = anchorToItself (s);
  AnchoredSurface out;
  if (mode == "iso" && argc == 7)
    out = remeshIsotropic (start, std::stod (argv[6]));
  else if (mode == "graded" && argc == 9)
  {
    std::mt19937_64 rng (std::stoull (argv[8]));
    out = remeshGraded (start, std::stod (argv[6]), std::stod (argv[7]), rng);
  }
  else if (mode == "decimate" && argc == 7)
    out = decimate (start, std::stoi (argv[6]));
  else
    throw std::invalid_argument ("remesh needs iso EDGE, graded EDGE RATIO SEED or decimate N");
  saveOff (prefix + ".off", out.surface);
  std::ofstream vts (prefix + ".vts");
  for (int v : gt)
  {
    Eigen::Index nearest = 0;
    (out.surface.vertices.rowwise () - s.vertices.row (v)).rowwise ().squaredNorm ().minCoeff (&nearest);
    vts << nearest + 1 << "\n"; // .vts files are 1-based
  }
  std::cout << prefix << ".off: " << out.surface.numVertices () << " vertices\n";
  return 0;
}

} // namespace

int
main (int argc, char** argv)
{
  try
  {
    if (argc >= 3 && std::string (argv[1]) == "stats")
    {
      for (int i = 2; i < argc; ++i)
        printStats (argv[i]);
      return 0;
    }
    if (argc >= 7 && std::string (argv[1]) == "remesh")
      return remesh (argc, argv);
    std::cerr << "usage: triangulation_probe stats MESH...\n"
                 "       triangulation_probe remesh IN IN.vts OUT_PREFIX iso EDGE | graded EDGE RATIO SEED | decimate N\n";
    return 2;
  }
  catch (const std::exception& e)
  {
    std::cerr << "triangulation_probe: " << e.what () << "\n";
    return 1;
  }
}
