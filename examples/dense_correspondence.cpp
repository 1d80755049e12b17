// Example (a): dense correspondence between two human meshes with the PCL classes.
//
//   pcl::PolygonMesh  ->  pcl::SGSoftFeatureEstimation (one network pass per shape)
//                     ->  pcl::registration::CorrespondenceEstimationSGSoft (exact cosine NN)
//
// Usage: example_dense_correspondence [SRC.off TGT.off SRC.vts TGT.vts]
// (defaults: the two shipped MakeHuman example shapes and their ground truth).
// Prints the mean geodesic error of the map; exits 1 if it is not clearly better than chance.
#include <pcl_sgsoft/eval/benchmark_dataset.h>
#include <pcl_sgsoft/eval/geodesic_error.h>
#include <pcl_sgsoft/features/sgsoft_feature.h>
#include <pcl_sgsoft/mesh/pcl_conversions.h>
#include <pcl_sgsoft/mesh/surface_io.h>
#include <pcl_sgsoft/registration/correspondence_estimation_sgsoft.h>

#include <pcl/conversions.h>

#include <iostream>

int
main (int argc, char** argv)
{
  const std::string data = SGSOFT_EXAMPLE_DATA;
  const std::string src_path = argc > 4 ? argv[1] : data + "/human_a.off", tgt_path = argc > 4 ? argv[2] : data + "/human_b.off";
  const std::string src_gt = argc > 4 ? argv[3] : data + "/human_a.vts", tgt_gt = argc > 4 ? argv[4] : data + "/human_b.vts";
  try
  {
    // Any mesh reader works; pcl_sgsoft's reads OFF/OBJ/PLY and hands over a pcl::PolygonMesh.
    const pcl::PolygonMesh source_mesh = pcl::sgsoft::toPolygonMesh (pcl::sgsoft::loadSurface (src_path));
    const pcl::PolygonMesh target_mesh = pcl::sgsoft::toPolygonMesh (pcl::sgsoft::loadSurface (tgt_path));

    // Features: setInputMesh gives the points and the connectivity (surface geodesics).
    using Estimator = pcl::SGSoftFeatureEstimation<pcl::PointXYZ>;
    auto source_features = pcl::make_shared<pcl::PointCloud<pcl::SGSoftSignature64>> ();
    auto target_features = pcl::make_shared<pcl::PointCloud<pcl::SGSoftSignature64>> ();
    Estimator estimator; // the shipped model unless setModelPath / setModel says otherwise
    estimator.setInputMesh (source_mesh);
    estimator.compute (*source_features);
    Estimator target_estimator;
    target_estimator.setModel (estimator.getModel ()); // share the loaded network
    target_estimator.setInputMesh (target_mesh);
    target_estimator.compute (*target_features);

    // Correspondences: every source vertex to its most similar target vertex.
    auto source_cloud = pcl::make_shared<pcl::PointCloud<pcl::PointXYZ>> ();
    auto target_cloud = pcl::make_shared<pcl::PointCloud<pcl::PointXYZ>> ();
    pcl::fromPCLPointCloud2 (source_mesh.cloud, *source_cloud);
    pcl::fromPCLPointCloud2 (target_mesh.cloud, *target_cloud);
    pcl::registration::CorrespondenceEstimationSGSoft<pcl::PointXYZ, pcl::PointXYZ> matcher;
    matcher.setInputSource (source_cloud);
    matcher.setInputTarget (target_cloud);
    matcher.setSourceFeatures (source_features);
    matcher.setTargetFeatures (target_features);
    pcl::Correspondences correspondences;
    matcher.determineCorrespondences (correspondences);

    std::vector<int> map (source_cloud->size (), -1);
    for (const auto& c : correspondences)
      map[static_cast<std::size_t> (c.index_query)] = c.index_match;
    const auto errors = pcl::sgsoft::geodesicErrorsOnSurface (pcl::sgsoft::fromPolygonMesh (target_mesh), map,
                                                              pcl::sgsoft::readVts (src_gt), pcl::sgsoft::readVts (tgt_gt));
    const double error = pcl::sgsoft::mean (errors);
    std::cout << correspondences.size () << " correspondences for " << source_cloud->size ()
              << " source vertices; mean geodesic error x100 = " << 100.0 * error << "\n";
    // A random map scores about 50 x100 on a human; anything close to that means something broke.
    return correspondences.size () == source_cloud->size () && error < 0.25 ? 0 : 1;
  }
  catch (const std::exception& e)
  {
    std::cerr << "example_dense_correspondence: " << e.what () << "\n";
    return 1;
  }
}
