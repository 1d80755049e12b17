#include <pcl_sgsoft/field/template_parts.h>

#include <algorithm>
#include <limits>
#include <stdexcept>

namespace pcl {
namespace sgsoft {

std::vector<int>
symmetryFromGroundTruth (const DistanceMatrix& d, const std::vector<int>& gt, const std::vector<int>& sym_gt)
{
  const int n = static_cast<int> (d.rows ());
  if (gt.size () != sym_gt.size ())
    throw std::invalid_argument ("symmetryFromGroundTruth: ground truths differ in length");
  std::vector<int> sym (static_cast<std::size_t> (n), -1);
  for (std::size_t k = 0; k < gt.size (); ++k)
    if (gt[k] >= 0 && gt[k] < n && sym_gt[k] >= 0 && sym_gt[k] < n)
      sym[static_cast<std::size_t> (gt[k])] = sym_gt[k];
  std::vector<int> covered;
  for (int v = 0; v < n; ++v)
    if (sym[static_cast<std::size_t> (v)] >= 0)
      covered.push_back (v);
  if (covered.empty ())
    throw std::invalid_argument ("symmetryFromGroundTruth: no vertex is covered by the ground truth");
  std::vector<int> out = sym;
  for (int v = 0; v < n; ++v)
    if (sym[static_cast<std::size_t> (v)] < 0)
    {
      int best = covered.front ();
      for (int c : covered)
        if (d (v, c) < d (v, best))
          best = c;
      out[static_cast<std::size_t> (v)] = sym[static_cast<std::size_t> (best)];
    }
  return out;
}

TemplateParts
symmetricGeodesicParts (const DistanceMatrix& d, const std::vector<int>& symmetry, int count, double midline_radius)
{
  const int n = static_cast<int> (d.rows ());
  if (count < 1 || count > n)
    throw std::invalid_argument ("symmetricGeodesicParts: bad part count " + std::to_string (count));
  std::vector<int> centres;
  TemplateParts parts;
  Eigen::VectorXf nearest = Eigen::VectorXf::Constant (n, std::numeric_limits<float>::infinity ());
  int next = 0;
  {
    Eigen::Index far;
    d.row (0).maxCoeff (&far); // start at an extremity, like farthest-point sampling
    next = static_cast<int> (far);
  }
  while (static_cast<int> (centres.size ()) < count)
  {
    const int mirror = symmetry[static_cast<std::size_t> (next)];
    const bool midline = d (next, mirror) <= midline_radius || static_cast<int> (centres.size ()) + 2 > count;
    const int p = static_cast<int> (centres.size ());
    centres.push_back (next);
    parts.mirror.push_back (p);
    nearest = nearest.cwiseMin (d.row (next).transpose ());
    if (!midline)
    {
      centres.push_back (mirror);
      parts.mirror[static_cast<std::size_t> (p)] = p + 1;
      parts.mirror.push_back (p);
      nearest = nearest.cwiseMin (d.row (mirror).transpose ());
    }
    Eigen::Index far;
    nearest.maxCoeff (&far);
    next = static_cast<int> (far);
  }
  parts.labels.resize (static_cast<std::size_t> (n));
  for (int v = 0; v < n; ++v)
  {
    int best = 0;
    for (int c = 1; c < static_cast<int> (centres.size ()); ++c)
      if (d (centres[static_cast<std::size_t> (c)], v) < d (centres[static_cast<std::size_t> (best)], v))
        best = c;
    parts.labels[static_cast<std::size_t> (v)] = best;
  }
  return parts;
}

double
involutionRate (const std::vector<int>& symmetry)
{
  int ok = 0;
  for (std::size_t v = 0; v < symmetry.size (); ++v)
  {
    const int m = symmetry[v];
    ok += m >= 0 && m < static_cast<int> (symmetry.size ()) && symmetry[static_cast<std::size_t> (m)] == static_cast<int> (v);
  }
  return symmetry.empty () ? 0.0 : static_cast<double> (ok) / static_cast<double> (symmetry.size ());
}

} // namespace sgsoft
} // namespace pcl
