// Loads nothing from disk: builds a small grid, computes geodesics and FPFH
// descriptors through the installed library, and checks a distance.
#include <pcl_sgsoft/eval/descriptor_method.h>
#include <pcl_sgsoft/geodesics/heat_method.h>
#include <pcl_sgsoft/mesh/pcl_conversions.h>

#include <cmath>
#include <iostream>

int
main ()
{
  pcl::PointCloud<pcl::PointXYZ> cloud;
  std::vector<pcl::Vertices> polygons;
  const int n = 30;
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i)
      cloud.push_back (pcl::PointXYZ (i / float (n - 1), j / float (n - 1), 0.0f));
  for (int j = 0; j + 1 < n; ++j)
    for (int i = 0; i + 1 < n; ++i)
    {
      const auto a = static_cast<pcl::index_t> (j * n + i);
      pcl::Vertices t1, t2;
      t1.vertices = {a, a + 1, a + n + 1};
      t2.vertices = {a, a + n + 1, a + n};
      polygons.push_back (t1);
      polygons.push_back (t2);
    }
  const auto surface = pcl::sgsoft::fromPointCloud (cloud, polygons, "consumer grid");
  const pcl::sgsoft::HeatMethodGeodesics heat (surface);
  const double d = heat.distancesFrom (0)[n - 1]; // along one edge of the unit square
  const auto fpfh = pcl::sgsoft::makeDescriptorMethod ("fpfh")->compute (surface);
  std::cout << "distance " << d << ", descriptors " << fpfh.rows () << " x " << fpfh.cols () << "\n";
  return std::abs (d - 1.0) < 0.05 && fpfh.rows () == n * n ? 0 : 1;
}
