// scan_pieces DATA_DIR NAME...: for each FAUST_r shape NAME, its one-view scan as sgsoft_eval
// --partial-views 1 makes it (same seed): the pieces of its 11-nearest-neighbour graph, the
// smallest Laplacian eigenvalues (one near zero per loose piece), and how many estimated point
// normals agree in sign with the mesh normal of their source vertex and face the sensor.
#include <pcl_sgsoft/descriptors/laplacian.h>
#include <pcl_sgsoft/descriptors/local_frame_descriptors.h>
#include <pcl_sgsoft/mesh/surface_io.h>
#include <pcl_sgsoft/mesh/surface_properties.h>
#include <pcl_sgsoft/eval/evaluation.h>

#include <pcl/kdtree/kdtree_flann.h>
#include <pcl/point_types.h>

#include <algorithm>
#include <iostream>
#include <map>
#include <numeric>

using namespace pcl::sgsoft;

namespace {

int
root (std::vector<int>& parent, int i)
{
  while (parent[static_cast<std::size_t> (i)] != i)
    i = parent[static_cast<std::size_t> (i)] = parent[static_cast<std::size_t> (parent[static_cast<std::size_t> (i)])];
  return i;
}

/** Sizes of the pieces of the symmetrised k-NN graph, largest first. */
std::vector<int>
pieceSizes (const Surface& cloud, int k)
{
  auto points = pcl::make_shared<pcl::PointCloud<pcl::PointXYZ>> ();
  for (int i = 0; i < cloud.numVertices (); ++i)
    points->push_back (pcl::PointXYZ (static_cast<float> (cloud.vertices (i, 0)), static_cast<float> (cloud.vertices (i, 1)),
                                      static_cast<float> (cloud.vertices (i, 2))));
  pcl::KdTreeFLANN<pcl::PointXYZ> tree;
  tree.setInputCloud (points);
  std::vector<int> parent (points->size ());
  std::iota (parent.begin (), parent.end (), 0);
  std::vector<int> index;
  std::vector<float> squared;
  for (int i = 0; i < static_cast<int> (points->size ()); ++i)
  {
    tree.nearestKSearch ((*points)[static_cast<std::size_t> (i)], k + 1, index, squared);
    for (int j : index)
      parent[static_cast<std::size_t> (root (parent, i))] = root (parent, j);
  }
  std::map<int, int> count;
  for (int i = 0; i < static_cast<int> (points->size ()); ++i)
    ++count[root (parent, i)];
  std::vector<int> sizes;
  for (const auto& [piece, n] : count)
    sizes.push_back (n);
  std::sort (sizes.rbegin (), sizes.rend ());
  return sizes;
}

} // namespace

int
main (int argc, char** argv)
{
  if (argc < 3)
  {
    std::cerr << "usage: scan_pieces DATA_DIR NAME...\n";
    return 1;
  }
  for (int a = 2; a < argc; ++a)
  {
    const std::string name = argv[a];
    const Surface shape = loadSurface (std::string (argv[1]) + "/FAUST_r/vtx_5k/" + name + ".off");
    const VirtualScan scan = benchmarkScan (shape, name, 1); // as sgsoft_eval's partial mode
    const Surface& cloud = scan.surface;
    const Eigen::MatrixXd truth = vertexNormals (shape);
    const auto estimated = pointCloudNormals (cloud);
    int agree = 0, facing = 0;
    for (int i = 0; i < cloud.numVertices (); ++i)
    {
      const Eigen::Vector3d n = estimated.row (i).transpose ().cast<double> ();
      agree += n.dot (truth.row (scan.source_vertex[static_cast<std::size_t> (i)]).transpose ()) > 0;
      facing += n.z () > 0; // the one-view sensor looks along -z
    }
    const std::vector<int> sizes = pieceSizes (cloud, 10);
    const Eigenpairs eig = smallestEigenpairs (surfaceLaplacian (cloud), 8);
    std::cout << name << ": " << cloud.numVertices () << " points, normals agreeing " << double (agree) / cloud.numVertices ()
              << ", facing the sensor " << double (facing) / cloud.numVertices () << ", " << sizes.size () << " pieces (";
    for (std::size_t k = 0; k < std::min<std::size_t> (3, sizes.size ()); ++k)
      std::cout << (k ? " " : "") << sizes[k];
    std::cout << "), eigenvalues";
    for (int k = 0; k < 4; ++k)
      std::cout << " " << eig.values[k];
    std::cout << "\n";
  }
  return 0;
}
