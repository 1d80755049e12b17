#include <pcl_sgsoft/field/correspondence_field.h>
#include <pcl_sgsoft/atomic_file.h>

#include "../binary_io.h"
#include <pcl_sgsoft/mesh/surface_properties.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <numeric>
#include <stdexcept>

namespace pcl {
namespace sgsoft {

CorrespondenceField
buildCorrespondenceField (const Surface& t, const DistanceMatrix& d, const std::vector<int>& labels,
                          const CorrespondenceFieldOptions& o)
{
  const int n = t.numVertices ();
  if (d.rows () != n || d.cols () != n)
    throw std::invalid_argument ("buildCorrespondenceField: distance matrix is " + std::to_string (d.rows ()) + " x " +
                                 std::to_string (d.cols ()) + ", template has " + std::to_string (n) + " vertices");
  if (static_cast<int> (labels.size ()) != n)
    throw std::invalid_argument ("buildCorrespondenceField: " + std::to_string (labels.size ()) +
                                 " part labels for " + std::to_string (n) + " vertices");
  const double scale = std::sqrt (totalArea (t));
  const double sigma = o.sigma * scale;
  const Eigen::VectorXd area = vertexAreas (t);
  std::vector<double> sorted (area.data (), area.data () + n);
  std::nth_element (sorted.begin (), sorted.begin () + n / 2, sorted.end ());
  const double median_area = sorted[static_cast<std::size_t> (n / 2)];
  // Curvature of the unit-area template, so (1 + |kappa|) does not depend on the template's units.
  const Eigen::VectorXd kappa = meanCurvatureMagnitude (t) * scale;

  CorrespondenceField field;
  field.neighbourhood_size.resize (static_cast<std::size_t> (n));
  std::vector<Eigen::Triplet<float>> triplets;
  std::vector<int> order (static_cast<std::size_t> (n));
  for (int i = 0; i < n; ++i)
  {
    const double rho = median_area / (area[i] + o.density_eps * median_area);
    const int k = o.adaptive_k ? std::clamp (static_cast<int> (std::lround (o.k_base * std::pow (rho, o.alpha))),
                                             o.k_min, o.k_max)
                               : o.k_base;
    const int kk = std::min (k, n);
    field.neighbourhood_size[static_cast<std::size_t> (i)] = kk;
    std::iota (order.begin (), order.end (), 0);
    std::partial_sort (order.begin (), order.begin () + kk, order.end (), [&] (int a, int b) {
      return d (i, a) < d (i, b) || (d (i, a) == d (i, b) && a < b);
    });
    double total = 0;
    std::vector<std::pair<int, double>> row;
    for (int m = 0; m < kk; ++m)
    {
      const int v = order[static_cast<std::size_t> (m)];
      if (o.same_part_mask && labels[static_cast<std::size_t> (v)] != labels[static_cast<std::size_t> (i)])
        continue;
      const double dist = v == i ? 0.0 : std::max (0.0f, d (i, v));
      double w = std::exp (-dist * dist / (sigma * sigma));
      if (o.saliency)
        w *= 1.0 + std::abs (kappa[v]);
      row.emplace_back (v, w);
      total += w;
    }
    if (row.empty () || total <= 0)
    {
      row = {{i, 1.0}}; // every row keeps at least its anchor
      total = 1.0;
    }
    for (const auto& [v, w] : row)
      triplets.emplace_back (i, v, static_cast<float> (w / total));
  }
  field.weights.resize (n, n);
  field.weights.setFromTriplets (triplets.begin (), triplets.end ());
  field.weights.makeCompressed ();
  return field;
}

namespace {
constexpr char kFieldMagic[8] = {'S', 'G', 'F', 'I', 'E', 'L', 'D', '1'};
}

void
saveCorrespondenceField (const std::string& path, const CorrespondenceField& f)
{
  const std::int64_t n = f.weights.rows (), nnz = f.weights.nonZeros ();
  writeFileAtomically (path, [&] (std::ostream& out) {
  out.write (kFieldMagic, 8);
  out.write (reinterpret_cast<const char*> (&n), sizeof n);
  out.write (reinterpret_cast<const char*> (&nnz), sizeof nnz);
  out.write (reinterpret_cast<const char*> (f.weights.outerIndexPtr ()), static_cast<std::streamsize> ((n + 1) * sizeof (int)));
  out.write (reinterpret_cast<const char*> (f.weights.innerIndexPtr ()), static_cast<std::streamsize> (nnz * sizeof (int)));
  out.write (reinterpret_cast<const char*> (f.weights.valuePtr ()), static_cast<std::streamsize> (nnz * sizeof (float)));
  out.write (reinterpret_cast<const char*> (f.neighbourhood_size.data ()), static_cast<std::streamsize> (n * sizeof (int)));
  }, true);
}

namespace {

/** Row offsets that start at 0, never decrease and end at nnz; columns inside [0, n). */
bool
validSparseStructure (const std::vector<int>& outer, const std::vector<int>& inner, std::int64_t n)
{
  if (outer.front () != 0 || outer.back () != static_cast<std::int64_t> (inner.size ()))
    return false;
  for (std::size_t r = 1; r < outer.size (); ++r)
    if (outer[r] < outer[r - 1])
      return false;
  return std::all_of (inner.begin (), inner.end (), [n] (int c) { return c >= 0 && c < n; });
}

} // namespace

CorrespondenceField
loadCorrespondenceField (const std::string& path)
{
  std::ifstream in (path, std::ios::binary);
  if (!in)
    throw std::runtime_error (path + ": cannot open correspondence field");
  char magic[8];
  std::int64_t n = 0, nnz = 0;
  in.read (magic, 8);
  in.read (reinterpret_cast<char*> (&n), sizeof n);
  in.read (reinterpret_cast<char*> (&nnz), sizeof nnz);
  if (!in || std::string (magic, 8) != std::string (kFieldMagic, 8) || n <= 0 || nnz < n || n > (1 << 30) || nnz > (1ll << 40) || nnz > n * n)
    throw std::runtime_error (path + ": not a correspondence field file");
  // The file's exact length follows from n and nnz: a truncated or padded file is refused here.
  const auto expected = static_cast<std::uint64_t> ((n + 1) * sizeof (int) + nnz * (sizeof (int) + sizeof (float)) +
                                                    n * sizeof (int));
  if (remainingBytes (in) != expected)
    throw std::runtime_error (path + ": truncated or corrupt correspondence field file (" +
                              std::to_string (remainingBytes (in)) + " bytes of data, " + std::to_string (expected) +
                              " expected)");
  std::vector<int> outer (static_cast<std::size_t> (n + 1)), inner (static_cast<std::size_t> (nnz));
  std::vector<float> values (static_cast<std::size_t> (nnz));
  CorrespondenceField f;
  f.neighbourhood_size.resize (static_cast<std::size_t> (n));
  in.read (reinterpret_cast<char*> (outer.data ()), static_cast<std::streamsize> ((n + 1) * sizeof (int)));
  in.read (reinterpret_cast<char*> (inner.data ()), static_cast<std::streamsize> (nnz * sizeof (int)));
  in.read (reinterpret_cast<char*> (values.data ()), static_cast<std::streamsize> (nnz * sizeof (float)));
  in.read (reinterpret_cast<char*> (f.neighbourhood_size.data ()), static_cast<std::streamsize> (n * sizeof (int)));
  if (!in || !validSparseStructure (outer, inner, n))
    throw std::runtime_error (path + ": corrupt correspondence field file (row offsets or column indices out of range)");
  f.weights = Eigen::Map<const Eigen::SparseMatrix<float, Eigen::RowMajor>> (n, n, nnz, outer.data (), inner.data (),
                                                                              values.data ());
  return f;
}

} // namespace sgsoft
} // namespace pcl
