#include <pcl_sgsoft/mesh/vertex_subset.h>

namespace pcl {
namespace sgsoft {

void
keepVertices (Surface& s, const std::vector<bool>& keep)
{
  std::vector<int> new_index (keep.size (), -1);
  int n = 0;
  for (std::size_t i = 0; i < keep.size (); ++i)
    if (keep[i])
      new_index[i] = n++;
  Eigen::Matrix<double, Eigen::Dynamic, 3, Eigen::RowMajor> v (n, 3);
  std::vector<int> original (static_cast<std::size_t> (n));
  for (std::size_t i = 0; i < keep.size (); ++i)
    if (keep[i])
    {
      v.row (new_index[i]) = s.vertices.row (static_cast<Eigen::Index> (i));
      original[static_cast<std::size_t> (new_index[i])] =
          s.original_index.empty () ? static_cast<int> (i) : s.original_index[i];
    }
  std::vector<Eigen::Vector3i> faces;
  for (int f = 0; f < s.numFaces (); ++f)
  {
    const Eigen::Vector3i t (new_index[s.faces (f, 0)], new_index[s.faces (f, 1)], new_index[s.faces (f, 2)]);
    if (t.minCoeff () >= 0)
      faces.push_back (t);
  }
  s.vertices = v;
  s.original_index = original;
  s.faces.resize (static_cast<Eigen::Index> (faces.size ()), 3);
  for (std::size_t f = 0; f < faces.size (); ++f)
    s.faces.row (static_cast<Eigen::Index> (f)) = faces[f].transpose ();
}

} // namespace sgsoft
} // namespace pcl
