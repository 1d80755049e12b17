// independent_metric: re-scores saved maps with a second, independent implementation
// of the benchmark metric, to check the harness.
//
//   independent_metric --dataset DIR --maps DIR --report HARNESS.json [--tolerance 0.02]
//
// Shares nothing with the harness but the mesh loader: its own .vts and .map
// readers, its own heat method (Eigen, cotangent Laplacian on the input
// triangles, no intrinsic Delaunay, sources solved in blocks) and its own
// averaging. Exits 1 when the overall mean differs from the harness's by more
// than the tolerance (relative).
#include <pcl_sgsoft/mesh/surface_io.h>

#include <Eigen/Geometry>
#include <Eigen/Sparse>
#include <Eigen/SparseCholesky>
#include <nlohmann/json.hpp>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>

namespace fs = std::filesystem;
using pcl::sgsoft::Surface;

namespace {

std::vector<long>
readIntegers (const fs::path& p)
{
  std::ifstream in (p);
  if (!in)
    throw std::runtime_error ("cannot open " + p.string ());
  std::vector<long> v;
  long x;
  while (in >> x)
    v.push_back (x);
  return v;
}

/** Heat-method distances from every vertex: row s = distances from s. */
Eigen::MatrixXf
allPairsHeat (const Surface& s)
{
  const int n = s.numVertices (), nf = s.numFaces ();
  std::vector<Eigen::Triplet<double>> lt, mt;
  Eigen::VectorXd mass = Eigen::VectorXd::Zero (n);
  double edge_sum = 0;
  Eigen::MatrixXd cot (nf, 3); // cot of the angle at corner c of face f
  Eigen::VectorXd area (nf);
  for (int f = 0; f < nf; ++f)
  {
    const Eigen::Vector3d p[3] = {s.vertices.row (s.faces (f, 0)), s.vertices.row (s.faces (f, 1)),
                                  s.vertices.row (s.faces (f, 2))};
    area[f] = 0.5 * (p[1] - p[0]).cross (p[2] - p[0]).norm ();
    for (int c = 0; c < 3; ++c)
    {
      const Eigen::Vector3d u = p[(c + 1) % 3] - p[c], v = p[(c + 2) % 3] - p[c];
      cot (f, c) = u.dot (v) / std::max (u.cross (v).norm (), 1e-300);
      edge_sum += u.norm ();
      mass[s.faces (f, c)] += area[f] / 3.0;
    }
    for (int c = 0; c < 3; ++c)
    {
      const int i = s.faces (f, (c + 1) % 3), j = s.faces (f, (c + 2) % 3);
      const double w = 0.5 * cot (f, c);
      lt.emplace_back (i, j, -w);
      lt.emplace_back (j, i, -w);
      lt.emplace_back (i, i, w);
      lt.emplace_back (j, j, w);
    }
  }
  const double h = edge_sum / (3.0 * nf);
  const double t = h * h;
  Eigen::SparseMatrix<double> L (n, n), M (n, n);
  L.setFromTriplets (lt.begin (), lt.end ());
  for (int i = 0; i < n; ++i)
    mt.emplace_back (i, i, std::max (mass[i], 1e-12));
  M.setFromTriplets (mt.begin (), mt.end ());
  Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>> heat (M + t * L);
  Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>> poisson (L + 1e-10 * M);

  Eigen::MatrixXf out (n, n);
  const int block = 128;
  for (int start = 0; start < n; start += block)
  {
    const int b = std::min (block, n - start);
    Eigen::MatrixXd rhs = Eigen::MatrixXd::Zero (n, b);
    for (int k = 0; k < b; ++k)
      rhs (start + k, k) = 1.0;
    const Eigen::MatrixXd u = heat.solve (rhs);
    Eigen::MatrixXd div = Eigen::MatrixXd::Zero (n, b);
    for (int f = 0; f < nf; ++f)
    {
      const int id[3] = {s.faces (f, 0), s.faces (f, 1), s.faces (f, 2)};
      const Eigen::Vector3d p[3] = {s.vertices.row (id[0]), s.vertices.row (id[1]), s.vertices.row (id[2])};
      const Eigen::Vector3d normal = (p[1] - p[0]).cross (p[2] - p[0]).normalized ();
      for (int k = 0; k < b; ++k)
      {
        Eigen::Vector3d grad = Eigen::Vector3d::Zero ();
        for (int c = 0; c < 3; ++c)
          grad += u (id[c], k) * normal.cross (p[(c + 2) % 3] - p[(c + 1) % 3]);
        const double len = grad.norm ();
        if (len <= 0)
          continue;
        const Eigen::Vector3d x = -grad / len;
        for (int c = 0; c < 3; ++c)
        {
          const Eigen::Vector3d e1 = p[(c + 1) % 3] - p[c], e2 = p[(c + 2) % 3] - p[c];
          div (id[c], k) += 0.5 * (cot (f, (c + 2) % 3) * e1.dot (x) + cot (f, (c + 1) % 3) * e2.dot (x));
        }
      }
    }
    // L is positive semi-definite (minus the Laplace-Beltrami), so L phi = -div.
    const Eigen::MatrixXd phi = poisson.solve (-div);
    for (int k = 0; k < b; ++k)
    {
      Eigen::VectorXd d = phi.col (k);
      d.array () -= d[start + k];
      out.row (start + k) = d.cwiseMax (0.0).cast<float> ().transpose ();
    }
  }
  return out;
}

} // namespace

int
main (int argc, char** argv)
{
  std::string dataset, maps, report;
  double tolerance = 0.02;
  for (int i = 1; i + 1 < argc; i += 2)
  {
    const std::string a = argv[i];
    if (a == "--dataset")
      dataset = argv[i + 1];
    else if (a == "--maps")
      maps = argv[i + 1];
    else if (a == "--report")
      report = argv[i + 1];
    else if (a == "--tolerance")
      tolerance = std::stod (argv[i + 1]);
  }
  if (dataset.empty () || maps.empty () || report.empty ())
  {
    std::cerr << "usage: independent_metric --dataset DIR --maps DIR --report HARNESS.json [--tolerance 0.02]\n";
    return 2;
  }
  try
  {
    fs::path mesh_dir;
    for (const char* sub : {"vtx_5k", "shapes_test", "shapes", "."})
      if (fs::is_directory (fs::path (dataset) / sub / "corres") || (std::string (sub) != "." && fs::is_directory (fs::path (dataset) / sub)))
      {
        mesh_dir = fs::path (dataset) / sub;
        break;
      }
    const fs::path corres = fs::is_directory (mesh_dir / "corres") ? mesh_dir / "corres" : fs::path (dataset) / "corres";
    auto meshOf = [&] (const std::string& name) {
      for (const char* ext : {".off", ".ply", ".obj"})
        if (fs::exists (mesh_dir / (name + ext)))
          return (mesh_dir / (name + ext)).string ();
      throw std::runtime_error ("no mesh for " + name);
    };

    std::ifstream in (report);
    const auto harness = nlohmann::json::parse (in);
    std::map<std::string, std::vector<std::pair<std::string, double>>> by_target; // target -> (source, harness error)
    for (const auto& p : harness["results"][0]["per_pair"])
      by_target[p["target"].get<std::string> ()].emplace_back (p["source"].get<std::string> (),
                                                                p["mean_error"].get<double> ());
    double own_sum = 0, harness_sum = 0, worst = 0;
    int pairs = 0;
    for (const auto& [target, sources] : by_target)
    {
      const Surface t = pcl::sgsoft::loadSurface (meshOf (target));
      double area = 0;
      for (int f = 0; f < t.numFaces (); ++f)
        area += 0.5 * (Eigen::Vector3d (t.vertices.row (t.faces (f, 1)) - t.vertices.row (t.faces (f, 0))))
                          .cross (Eigen::Vector3d (t.vertices.row (t.faces (f, 2)) - t.vertices.row (t.faces (f, 0))))
                          .norm ();
      const Eigen::MatrixXf d = allPairsHeat (t);
      const auto tgt_gt = readIntegers (corres / (target + ".vts"));
      for (const auto& [source, harness_error] : sources)
      {
        const auto src_gt = readIntegers (corres / (source + ".vts"));
        const auto map = readIntegers (fs::path (maps) / (source + "__" + target + ".map"));
        double sum = 0;
        for (std::size_t k = 0; k < src_gt.size (); ++k)
          sum += d (tgt_gt[k] - 1, map[static_cast<std::size_t> (src_gt[k] - 1)]);
        const double own = sum / static_cast<double> (src_gt.size ()) / std::sqrt (area);
        const double rel = std::abs (own - harness_error) / std::max (harness_error, 1e-9);
        worst = std::max (worst, harness_error > 1e-6 ? rel : 0.0);
        own_sum += own;
        harness_sum += harness_error;
        ++pairs;
        std::cout << source << " -> " << target << ": harness " << 100 * harness_error << "  independent " << 100 * own
                  << "\n";
      }
    }
    const double own_mean = own_sum / pairs, harness_mean = harness_sum / pairs;
    const double rel = std::abs (own_mean - harness_mean) / std::max (harness_mean, 1e-9);
    std::cout << "pairs " << pairs << "  mean x100: harness " << 100 * harness_mean << "  independent "
              << 100 * own_mean << "  relative difference " << rel << "  (worst pair " << worst << ")\n";
    return rel <= tolerance ? 0 : 1;
  }
  catch (const std::exception& e)
  {
    std::cerr << "independent_metric: " << e.what () << "\n";
    return 1;
  }
}
