#include "../stopwatch.h"
#include <pcl_sgsoft/geodesics/farthest_point_sampling.h>
#include <pcl_sgsoft/model/shape_inputs.h>
#include <pcl_sgsoft/atomic_file.h>

#include "../binary_io.h"
#include "../descriptors/local_frame_work.h"
#include <pcl_sgsoft/threads.h>
#include <pcl_sgsoft/mesh/surface_properties.h>
#include <pcl_sgsoft/mesh/surface_validation.h>
#include <pcl_sgsoft/mesh/vertex_subset.h>

#include <chrono>
#include <exception>
#include <future>
#include <memory>
#include <cmath>
#include <fstream>
#include <algorithm>
#include <vector>
#include <string>
#include <stdexcept>

namespace pcl {
namespace sgsoft {
namespace {


constexpr char kInputsMagic[8] = {'S', 'G', 'I', 'N', 'P', 'U', 'T', '1'};

template <typename M> void
writeMatrix (std::ostream& out, const M& m)
{
  const std::int64_t r = m.rows (), c = m.cols ();
  out.write (reinterpret_cast<const char*> (&r), sizeof r);
  out.write (reinterpret_cast<const char*> (&c), sizeof c);
  out.write (reinterpret_cast<const char*> (m.data ()), static_cast<std::streamsize> (r * c * sizeof (typename M::Scalar)));
}

template <typename M> void
readMatrix (std::istream& in, M& m)
{
  std::int64_t r = 0, c = 0;
  in.read (reinterpret_cast<char*> (&r), sizeof r);
  in.read (reinterpret_cast<char*> (&c), sizeof c);
  // A vector type has one fixed dimension: a file that gives another is refused (Eigen would
  // otherwise report rows x 1 elements and allocate rows x c of them).
  const bool fixed_fits = (M::RowsAtCompileTime == Eigen::Dynamic || r == M::RowsAtCompileTime) &&
                          (M::ColsAtCompileTime == Eigen::Dynamic || c == M::ColsAtCompileTime);
  if (!in || !fixed_fits || r < 0 || c < 0 || r > (1ll << 32) || c > (1ll << 32) ||
      static_cast<std::uint64_t> (r) * static_cast<std::uint64_t> (c) * sizeof (typename M::Scalar) > remainingBytes (in))
    throw std::runtime_error ("corrupt or truncated shape-input file (a matrix larger than the file)");
  m.resize (r, c);
  in.read (reinterpret_cast<char*> (m.data ()), static_cast<std::streamsize> (r * c * sizeof (typename M::Scalar)));
}

} // namespace

int
inputChannels (const ShapeInputOptions& o)
{
  return o.spectral.hks_scales + o.spectral.wks_energies + localFrameDescriptorSize (o.local) +
         static_cast<int> (o.orientation.pairs.size ());
}

namespace {

/** Input columns of the local-frame moments a reflection negates, at every radius. */
std::vector<int>
oddMomentColumns (const ShapeInputOptions& o)
{
  const int first = o.spectral.hks_scales + o.spectral.wks_energies;
  std::vector<int> columns;
  for (std::size_t r = 0; r < o.local.radii.size (); ++r)
    for (int k : kLocalFrameOddMoments)
      columns.push_back (first + kLocalFrameValuesPerRadius * static_cast<int> (r) + k);
  return columns;
}

/** The inputs of a surface every vertex of which lies on a face (or of a cloud). */
ShapeInputs
inputsOfReferencedVertices (const Surface& surface, const ShapeInputOptions& o, ShapeInputTimings* timings,
                            int basis_size)
{
  ShapeInputTimings t;
  // The spectral inputs need more vertices than eigenpairs; say so here, naming the file,
  // rather than let the eigensolver fail deep inside. A refinement basis larger than a small
  // shape allows is cut to what it has (refinement then stops there, and says so).
  if (surface.numVertices () <= o.spectral.eigenpairs)
    throw SurfaceError ((surface.origin.empty () ? std::string ("the surface") : surface.origin) + ": " +
                        std::to_string (surface.numVertices ()) +
                        " vertices are described (the largest connected component), and the model needs at least " +
                        std::to_string (o.spectral.eigenpairs + 1) + " (subdivide or resample the shape)");
  const int eigenpairs = std::max (o.spectral.eigenpairs, std::min (basis_size, surface.numVertices () - 1));
  Surface unit = surface;
  normalizeToUnitArea (unit);
  const int n = unit.numVertices ();
  ShapeInputs in;

  // The geodesic, spectral and local stages are independent: they run side by side. On fewer
  // than three cores the spectral stage has one thread and the geodesics the other, and the local
  // frames are shared by both as each finishes its own stage: three stages on two cores slowed
  // each other (a 5k shape's inputs took 0.16 s of wall time that way, 0.14 s with the local
  // frames after the geodesics, and the spectral stage idle for the last 0.05 s of it).
  const bool local_beside = threadLimit () >= 3;
  std::unique_ptr<LocalFrameWork> shared_local;
  if (!local_beside)
    shared_local = std::make_unique<LocalFrameWork> (unit, o.local);
  DescriptorMatrix hks, wks, local;
  Eigenpairs eig;
  auto spectral = std::async (std::launch::async, [&] {
    const auto start = std::chrono::steady_clock::now ();
    eig = smallestEigenpairs (surfaceLaplacian (unit), eigenpairs);
    const Eigenpairs& model_eig = eigenpairs == o.spectral.eigenpairs ? eig : leadingEigenpairs (eig, o.spectral.eigenpairs);
    hks = heatKernelSignature (model_eig, o.spectral).array ().max (1e-12f).log ().matrix ();
    wks = waveKernelSignature (model_eig, o.spectral).array ().max (1e-12f).log ().matrix ();
    t.spectral = secondsSince (start);
    if (shared_local)
      shared_local->work ();
  });
  std::future<void> local_frames;
  if (local_beside)
    local_frames = std::async (std::launch::async, [&] {
      const auto start = std::chrono::steady_clock::now ();
      local = localFrameDescriptors (unit, o.local);
      t.local = secondsSince (start);
    });

  std::exception_ptr failed;
  try
  {
    const auto start = std::chrono::steady_clock::now ();
    const auto solver = makeGeodesicSolver (unit);
    const int g = std::min (o.centres, n);
    const auto fps = farthestPointSampling (*solver, g);
    in.centres = fps.centres;
    const int m = std::min (o.group_size, n);
    in.groups = groupVertices (fps.distances, m);
    in.group_distances.resize (g, m);
    for (int c = 0; c < g; ++c)
      for (int k = 0; k < m; ++k)
        in.group_distances (c, k) = std::max (0.0f, fps.distances (c, in.groups (c, k)));
    in.ungroup = ungroupingWeights (fps.distances, std::min (o.ungroup_k, g), o.ungroup_power, o.ungroup_eps);
    in.centre_distances.resize (g, g);
    for (int a = 0; a < g; ++a)
      for (int b = 0; b < g; ++b)
        in.centre_distances (a, b) = a == b ? 0.0f : std::max (0.0f, 0.5f * (fps.distances (a, in.centres[b]) +
                                                                            fps.distances (b, in.centres[a])));
    t.geodesics = secondsSince (start);
    if (shared_local)
    {
      const auto local_start = std::chrono::steady_clock::now ();
      shared_local->work ();
      t.local = secondsSince (local_start); // this thread's part
    }
  }
  catch (...)
  {
    failed = std::current_exception ();
  }
  // Every stage is waited for before any error is rethrown (the stages share this frame).
  spectral.wait ();
  if (local_frames.valid ())
    local_frames.wait ();
  if (failed)
    std::rethrow_exception (failed);
  spectral.get ();
  if (local_frames.valid ())
    local_frames.get ();
  if (shared_local)
    local = shared_local->take ();

  in.features.resize (n, hks.cols () + wks.cols () + local.cols ());
  in.features << hks, wks, local;
  in.eigenpairs = std::move (eig);
  completeShapeInputs (unit, o, in);
  if (timings)
    *timings = t;
  return in;
}

} // namespace

std::vector<int>
handednessColumns (const ShapeInputOptions& o)
{
  std::vector<int> columns;
  if (o.local.odd_moments)
    columns = oddMomentColumns (o);
  const int channels = inputChannels (o);
  for (int c = channels - static_cast<int> (o.orientation.pairs.size ()); c < channels; ++c)
    columns.push_back (c);
  return columns;
}

namespace {

/** The vertices the network sees: those on a face of the largest connected component (every
 * point of a cloud, whose graph geodesics bridge its pieces). */
std::vector<bool>
describedVertices (const Surface& surface)
{
  const int n = surface.numVertices ();
  std::vector<bool> described (static_cast<std::size_t> (n), surface.isPointCloud ());
  if (surface.isPointCloud ())
    return described;
  for (int f = 0; f < surface.numFaces (); ++f)
    for (int c = 0; c < 3; ++c)
      described[static_cast<std::size_t> (surface.faces (f, c))] = true;
  int count = 1;
  const std::vector<int> label = connectedComponents (surface, &count);
  if (count <= 1)
    return described;
  std::vector<int> size (static_cast<std::size_t> (count), 0);
  for (int i = 0; i < n; ++i)
    if (described[static_cast<std::size_t> (i)])
      ++size[static_cast<std::size_t> (label[static_cast<std::size_t> (i)])];
  const int largest = static_cast<int> (std::max_element (size.begin (), size.end ()) - size.begin ());
  for (int i = 0; i < n; ++i)
    described[static_cast<std::size_t> (i)] =
        described[static_cast<std::size_t> (i)] && label[static_cast<std::size_t> (i)] == largest;
  return described;
}

/** For every vertex, its row among the described vertices: its own, or its Euclidean-nearest one's. */
std::vector<int>
describingRows (const Surface& surface, const Surface& described, const std::vector<bool>& is_described)
{
  const std::vector<int>& referenced = described.original_index;
  std::vector<int> rows (is_described.size ()), others;
  for (std::size_t i = 0; i < is_described.size (); ++i)
    if (is_described[i])
      rows[i] = static_cast<int> (std::lower_bound (referenced.begin (), referenced.end (), static_cast<int> (i)) -
                                  referenced.begin ());
    else
      others.push_back (static_cast<int> (i));
  if (others.empty ())
    return rows;
  DescriptorMatrix query (static_cast<Eigen::Index> (others.size ()), 3);
  for (std::size_t k = 0; k < others.size (); ++k)
    query.row (static_cast<Eigen::Index> (k)) = surface.vertices.row (others[k]).cast<float> ();
  const auto nearest = exactNearestNeighbours (query, described.vertices.cast<float> (), DescriptorMetric::Euclidean);
  for (std::size_t k = 0; k < others.size (); ++k)
    rows[static_cast<std::size_t> (others[k])] = nearest.index[k];
  return rows;
}

} // namespace

ShapeInputs
computeShapeInputs (const Surface& surface, const ShapeInputOptions& o, ShapeInputTimings* timings, int basis_size)
{
  const int n = surface.numVertices ();
  const std::vector<bool> is_described = describedVertices (surface);
  if (std::find (is_described.begin (), is_described.end (), false) == is_described.end ())
    return inputsOfReferencedVertices (surface, o, timings, basis_size);

  // Isolated vertices (kept by validation so that indices match the file) have no area: left
  // in, each would add a zero eigenvalue with an eigenvector on that one vertex and shift every
  // spectral channel. Smaller connected components would do the same for their size. The
  // inputs are computed on the largest component; every other vertex takes its nearest
  // described vertex's.
  Surface described = surface;
  described.original_index.clear (); // so that keepVertices maps to this surface's indices
  keepVertices (described, is_described);
  const std::vector<int>& referenced = described.original_index;
  const ShapeInputs part = inputsOfReferencedVertices (described, o, timings, basis_size);
  const std::vector<int> rows = describingRows (surface, described, is_described);

  ShapeInputs in;
  in.features.resize (n, part.features.cols ());
  in.eigenpairs.values = part.eigenpairs.values;
  in.eigenpairs.vectors.resize (n, part.eigenpairs.vectors.cols ());
  in.eigenpairs.mass = Eigen::VectorXd::Zero (n);
  in.ungroup.centres.resize (n, part.ungroup.centres.cols ());
  in.ungroup.weights.resize (n, part.ungroup.weights.cols ());
  for (int i = 0; i < n; ++i)
  {
    const int row = rows[static_cast<std::size_t> (i)];
    in.features.row (i) = part.features.row (row);
    in.eigenpairs.vectors.row (i) = part.eigenpairs.vectors.row (row);
    if (is_described[static_cast<std::size_t> (i)])
      in.eigenpairs.mass[i] = part.eigenpairs.mass[row];
    in.ungroup.centres.row (i) = part.ungroup.centres.row (row);
    in.ungroup.weights.row (i) = part.ungroup.weights.row (row);
  }
  for (int c : part.centres)
    in.centres.push_back (referenced[static_cast<std::size_t> (c)]);
  in.groups = part.groups;
  for (Eigen::Index k = 0; k < in.groups.size (); ++k)
    in.groups.data ()[k] = referenced[static_cast<std::size_t> (in.groups.data ()[k])];
  in.group_distances = part.group_distances;
  in.centre_distances = part.centre_distances;
  in.centre_directions = part.centre_directions;
  return in;
}

void
completeShapeInputs (const Surface& surface, const ShapeInputOptions& o, ShapeInputs& in)
{
  if (!o.local.odd_moments)
    for (int c : oddMomentColumns (o))
      in.features.col (c).setZero ();
  if (o.centre_directions)
    in.centre_directions = centreDirections (surface, in.centres, in.centre_distances);
  if (o.orientation.pairs.empty ())
    return;
  const int spectral = o.spectral.hks_scales + o.spectral.wks_energies;
  const DescriptorMatrix orientation = orientationDescriptors (surface, in.features.leftCols (spectral), o.orientation);
  DescriptorMatrix all (in.features.rows (), in.features.cols () + orientation.cols ());
  all << in.features, orientation;
  in.features = std::move (all);
}

void
mirrorShapeInputs (const ShapeInputOptions& o, ShapeInputs& in)
{
  if (in.features.cols () != inputChannels (o))
    throw std::invalid_argument ("mirrorShapeInputs: the inputs have " + std::to_string (in.features.cols ()) +
                                 " channels, the options give " + std::to_string (inputChannels (o)));
  for (int c : handednessColumns (o))
    in.features.col (c) *= -1.0f;
  in.centre_directions.mirror ();
}

void
saveShapeInputs (const std::string& path, const ShapeInputs& in)
{
  writeFileAtomically (
      path,
      [&] (std::ostream& out) {
        out.write (kInputsMagic, 8);
        writeMatrix (out, in.features);
        writeMatrix (out, Eigen::Map<const Eigen::VectorXi> (in.centres.data (), static_cast<Eigen::Index> (in.centres.size ())));
        writeMatrix (out, in.groups);
        writeMatrix (out, in.group_distances);
        writeMatrix (out, in.ungroup.centres);
        writeMatrix (out, in.ungroup.weights);
        writeMatrix (out, in.centre_distances);
      },
      true);
}

namespace {

/** Refuses loaded inputs whose parts disagree in size or index outside their range, so that a
 * corrupt file never reaches the network. */
void
checkLoadedInputs (const std::string& path, const ShapeInputs& s)
{
  const auto n = s.features.rows ();
  const auto g = static_cast<Eigen::Index> (s.centres.size ());
  const auto in_range = [] (const auto& m, Eigen::Index end) {
    return m.size () == 0 || (m.minCoeff () >= 0 && m.maxCoeff () < end);
  };
  const bool consistent = s.groups.rows () == g && s.group_distances.rows () == g && s.ungroup.centres.rows () == n &&
                          s.ungroup.weights.rows () == n && s.ungroup.weights.cols () == s.ungroup.centres.cols () &&
                          std::all_of (s.centres.begin (), s.centres.end (), [n] (int c) { return c >= 0 && c < n; }) &&
                          in_range (s.groups, n) && in_range (s.ungroup.centres, g) && s.features.allFinite ();
  if (!consistent)
    throw std::runtime_error (path + ": corrupt shape-input file (sizes or indices disagree)");
}

} // namespace

ShapeInputs
loadShapeInputs (const std::string& path)
{
  std::ifstream in (path, std::ios::binary);
  if (!in)
    throw std::runtime_error (path + ": cannot open shape inputs");
  char magic[8];
  in.read (magic, 8);
  if (!in || std::string (magic, 8) != std::string (kInputsMagic, 8))
    throw std::runtime_error (path + ": not a shape-input file");
  ShapeInputs s;
  Eigen::VectorXi centres;
  try
  {
    readMatrix (in, s.features);
    readMatrix (in, centres);
    readMatrix (in, s.groups);
    readMatrix (in, s.group_distances);
    readMatrix (in, s.ungroup.centres);
    readMatrix (in, s.ungroup.weights);
    readMatrix (in, s.centre_distances);
  }
  catch (const std::exception& e)
  {
    throw std::runtime_error (path + ": " + e.what ());
  }
  if (!in)
    throw std::runtime_error (path + ": truncated shape-input file");
  s.centres.assign (centres.data (), centres.data () + centres.size ());
  checkLoadedInputs (path, s);
  return s;
}

} // namespace sgsoft
} // namespace pcl
