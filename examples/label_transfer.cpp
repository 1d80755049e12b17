// Example (c): transferring per-vertex labels (here: body parts) from one shape to another.
// Each target vertex takes the label of the source vertex with the most similar SGSoft
// descriptor (the target-to-source direction, so every target vertex gets a label).
//
// Usage: example_label_transfer [SRC.off SRC.labels TGT.off TGT.labels]
// (defaults: the shipped example shapes, whose labels come from the generator's skinning parts).
// Prints the fraction of target vertices that get their true label; exits 1 below 50%.
#include <pcl_sgsoft/eval/benchmark_dataset.h>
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
  const bool given = argc > 4;
  const std::string src = given ? argv[1] : data + "/human_a.off", src_labels = given ? argv[2] : data + "/human_a.labels";
  const std::string tgt = given ? argv[3] : data + "/human_b.off", tgt_labels = given ? argv[4] : data + "/human_b.labels";
  try
  {
    const auto labels = pcl::sgsoft::readIntegerFile (src_labels, "labels");
    const auto truth = pcl::sgsoft::readIntegerFile (tgt_labels, "labels");
    const pcl::PolygonMesh source_mesh = pcl::sgsoft::toPolygonMesh (pcl::sgsoft::loadSurface (src));
    const pcl::PolygonMesh target_mesh = pcl::sgsoft::toPolygonMesh (pcl::sgsoft::loadSurface (tgt));

    pcl::SGSoftFeatureEstimation<pcl::PointXYZ> estimator;
    auto source_features = pcl::make_shared<pcl::PointCloud<pcl::SGSoftSignature64>> ();
    auto target_features = pcl::make_shared<pcl::PointCloud<pcl::SGSoftSignature64>> ();
    estimator.setInputMesh (source_mesh);
    estimator.compute (*source_features);
    pcl::SGSoftFeatureEstimation<pcl::PointXYZ> target_estimator;
    target_estimator.setModel (estimator.getModel ());
    target_estimator.setInputMesh (target_mesh);
    target_estimator.compute (*target_features);
    if (labels.size () != source_features->size () || truth.size () != target_features->size ())
      throw std::runtime_error ("one label per vertex is needed");

    // Target -> source: the target is the "source" of the estimator here.
    auto source_cloud = pcl::make_shared<pcl::PointCloud<pcl::PointXYZ>> ();
    auto target_cloud = pcl::make_shared<pcl::PointCloud<pcl::PointXYZ>> ();
    pcl::fromPCLPointCloud2 (source_mesh.cloud, *source_cloud);
    pcl::fromPCLPointCloud2 (target_mesh.cloud, *target_cloud);
    pcl::registration::CorrespondenceEstimationSGSoft<pcl::PointXYZ, pcl::PointXYZ> matcher;
    matcher.setInputSource (target_cloud);
    matcher.setInputTarget (source_cloud);
    matcher.setSourceFeatures (target_features);
    matcher.setTargetFeatures (source_features);
    pcl::Correspondences correspondences;
    matcher.determineCorrespondences (correspondences);

    std::size_t right = 0;
    for (const auto& c : correspondences)
      right += labels[static_cast<std::size_t> (c.index_match)] == truth[static_cast<std::size_t> (c.index_query)];
    const double accuracy = static_cast<double> (right) / static_cast<double> (truth.size ());
    std::cout << "transferred " << correspondences.size () << " labels; " << 100.0 * accuracy
              << "% of target vertices get their true body part\n";
    return accuracy >= 0.5 ? 0 : 1;
  }
  catch (const std::exception& e)
  {
    std::cerr << "example_label_transfer: " << e.what () << "\n";
    return 1;
  }
}
