#include <pcl_sgsoft/geodesics/grouping.h>

#include <algorithm>
#include <cmath>
#include <numeric>
#include <stdexcept>
#include <string>
#include <vector>

namespace pcl {
namespace sgsoft {
namespace {

/** Indices of the \a k smallest entries of \a values, sorted ascending (ties by index). */
template <typename Row> std::vector<int>
smallestK (const Row& values, int k)
{
  std::vector<int> order (static_cast<std::size_t> (values.size ()));
  std::iota (order.begin (), order.end (), 0);
  auto less = [&] (int a, int b) { return values[a] < values[b] || (values[a] == values[b] && a < b); };
  std::partial_sort (order.begin (), order.begin () + k, order.end (), less);
  order.resize (static_cast<std::size_t> (k));
  return order;
}

} // namespace

IndexMatrix
groupVertices (const DistanceMatrix& centre_distances, int group_size)
{
  if (group_size < 1 || group_size > centre_distances.cols ())
    throw std::invalid_argument ("groupVertices: group size " + std::to_string (group_size) + " not in [1, " +
                                 std::to_string (centre_distances.cols ()) + "]");
  IndexMatrix groups (centre_distances.rows (), group_size);
  for (Eigen::Index g = 0; g < centre_distances.rows (); ++g)
  {
    const auto nearest = smallestK (centre_distances.row (g), group_size);
    for (int m = 0; m < group_size; ++m)
      groups (g, m) = nearest[static_cast<std::size_t> (m)];
  }
  return groups;
}

UngroupingWeights
ungroupingWeights (const DistanceMatrix& centre_distances, int k, double power, double eps)
{
  const auto g_count = static_cast<int> (centre_distances.rows ());
  if (k < 1 || k > g_count)
    throw std::invalid_argument ("ungroupingWeights: k = " + std::to_string (k) + " not in [1, " +
                                 std::to_string (g_count) + "]");
  const Eigen::Index n = centre_distances.cols ();
  UngroupingWeights out;
  out.centres.resize (n, k);
  out.weights.resize (n, k);
  for (Eigen::Index i = 0; i < n; ++i)
  {
    const Eigen::VectorXf column = centre_distances.col (i);
    const auto nearest = smallestK (column, k);
    double total = 0.0;
    for (int j = 0; j < k; ++j)
    {
      const double d = std::max (0.0, static_cast<double> (column[nearest[static_cast<std::size_t> (j)]]));
      const double w = 1.0 / (std::pow (d, power) + eps);
      out.centres (i, j) = nearest[static_cast<std::size_t> (j)];
      out.weights (i, j) = static_cast<float> (w);
      total += w;
    }
    out.weights.row (i) /= static_cast<float> (total);
  }
  return out;
}

} // namespace sgsoft
} // namespace pcl
