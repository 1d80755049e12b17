// A user's project against the installed library: computes SGSoft features of a point
// cloud with pcl::SGSoftFeatureEstimation and the installed default model, plus geodesics
// on a small mesh. Loads no data files.
#include <pcl_sgsoft/features/sgsoft_feature.h>
#include <pcl_sgsoft/geodesics/heat_method.h>
#include <pcl_sgsoft/mesh/pcl_conversions.h>

#include <cmath>
#include <iostream>

int
main ()
{
  // A bumpy ellipsoid as a bare cloud (no polygons: point-cloud mode, graph geodesics).
  auto cloud = pcl::make_shared<pcl::PointCloud<pcl::PointXYZ>> ();
  const int n = 1500;
  for (int i = 0; i < n; ++i)
  {
    const double z = 1.0 - 2.0 * (i + 0.5) / n, r = std::sqrt (1.0 - z * z), phi = i * 2.399963229728653;
    const double bump = 1.0 + 0.1 * std::sin (3.0 * phi) * r;
    cloud->push_back (pcl::PointXYZ (static_cast<float> (1.6 * bump * r * std::cos (phi)),
                                     static_cast<float> (bump * r * std::sin (phi)), static_cast<float> (0.7 * z)));
  }
  pcl::SGSoftFeatureEstimation<pcl::PointXYZ> estimator;
  estimator.setInputCloud (cloud);
  pcl::PointCloud<pcl::SGSoftSignature64> features;
  estimator.compute (features);
  bool unit = features.size () == cloud->size ();
  for (const auto& f : features)
  {
    double norm = 0;
    for (float v : f.descriptor)
      norm += v * v;
    unit = unit && std::abs (std::sqrt (norm) - 1.0) < 1e-3;
  }
  std::cout << features.size () << " SGSoft descriptors of " << cloud->size () << " cloud points, unit length: "
            << (unit ? "yes" : "no") << "\n";

  // Geodesics along one edge of a unit grid through the installed library.
  pcl::PointCloud<pcl::PointXYZ> grid;
  std::vector<pcl::Vertices> polygons;
  const int g = 20;
  for (int j = 0; j < g; ++j)
    for (int i = 0; i < g; ++i)
      grid.push_back (pcl::PointXYZ (i / float (g - 1), j / float (g - 1), 0.0f));
  for (int j = 0; j + 1 < g; ++j)
    for (int i = 0; i + 1 < g; ++i)
    {
      const auto a = static_cast<pcl::index_t> (j * g + i);
      pcl::Vertices t1, t2;
      t1.vertices = {a, a + 1, a + g + 1};
      t2.vertices = {a, a + g + 1, a + g};
      polygons.push_back (t1);
      polygons.push_back (t2);
    }
  const pcl::sgsoft::HeatMethodGeodesics heat (pcl::sgsoft::fromPointCloud (grid, polygons, "consumer grid"));
  const double d = heat.distancesFrom (0)[g - 1];
  std::cout << "geodesic along the unit edge: " << d << "\n";
  return unit && std::abs (d - 1.0) < 0.05 ? 0 : 1;
}
