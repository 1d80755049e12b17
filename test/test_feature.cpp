// pcl::SGSoftFeatureEstimation through PCL's own interface.
#include "support/test_shapes.h"

#include <pcl_sgsoft/features/sgsoft_feature.h>
#include <pcl_sgsoft/model/descriptor_file.h>
#include <pcl_sgsoft/mesh/pcl_conversions.h>

#include <pcl/io/pcd_io.h>
#include <pcl/kdtree/kdtree_flann.h>

#include <gtest/gtest.h>

using namespace pcl::sgsoft;

namespace {

SGSoftModel::ConstPtr
smallModel ()
{
  // The descriptor size must be the point type's.
  const ModelConfig c = sgsoft_test::smallModelConfig (pcl::SGSoftSignature64::descriptorSize (), 1);
  static const auto model = std::make_shared<const SGSoftModel> (c, 9);
  return model;
}

} // namespace

TEST (SGSoftFeatureEstimation, MeshDescriptorsMatchTheModelAndIndicesSelectRows)
{
  const Surface s = sgsoft_test::makeBumpyShape (1200);
  const pcl::PolygonMesh mesh = toPolygonMesh (s);
  pcl::SGSoftFeatureEstimation<pcl::PointXYZ> est;
  est.setModel (smallModel ());
  est.setInputMesh (mesh);
  pcl::PointCloud<pcl::SGSoftSignature64> all;
  est.compute (all);
  ASSERT_EQ (all.size (), static_cast<std::size_t> (s.numVertices ()));
  const DescriptorMatrix direct = smallModel ()->describe (s);
  for (int k = 0; k < 64; ++k)
    EXPECT_NEAR (all[10].descriptor[k], direct (10, k), 1e-5f);

  // A subset of the points, computed with the whole surface.
  pcl::IndicesPtr subset (new pcl::Indices{5, 500, 1000});
  est.setIndices (subset);
  pcl::PointCloud<pcl::SGSoftSignature64> some;
  est.compute (some);
  ASSERT_EQ (some.size (), 3u);
  for (int k = 0; k < 64; ++k)
    EXPECT_NEAR (some[1].descriptor[k], all[500].descriptor[k], 1e-5f);
}

TEST (SGSoftFeatureEstimation, LargeSurfacesGoThroughAWorkingProxy)
{
  const Surface s = sgsoft_test::makeBumpyShape (6000);
  const pcl::PolygonMesh mesh = toPolygonMesh (s);
  pcl::SGSoftFeatureEstimation<pcl::PointXYZ> est;
  est.setModel (smallModel ());
  est.setInputMesh (mesh);
  est.setWorkingResolution (1500);
  pcl::PointCloud<pcl::SGSoftSignature64> features;
  est.compute (features);
  ASSERT_EQ (features.size (), static_cast<std::size_t> (s.numVertices ()));
  ASSERT_TRUE (est.getWorkingProxy ());
  const auto& proxy = *est.getWorkingProxy ();
  EXPECT_LT (proxy.surface.numVertices (), 2000);
  // Every vertex has a unit descriptor, the proxy's blended, and the basis is the proxy's.
  for (const auto& f : features)
    ASSERT_NEAR (Eigen::Map<const Eigen::VectorXf> (f.descriptor, 64).norm (), 1.0f, 1e-4f);
  EXPECT_EQ (est.getSpectralBasis ().vectors.rows (), proxy.surface.numVertices ());
  const DescriptorMatrix at_proxy = smallModel ()->describe (proxy.surface);
  const DescriptorMatrix lifted = liftRows (proxy, at_proxy, true);
  EXPECT_LT ((lifted - est.getSurfaceDescriptors ()).cwiseAbs ().maxCoeff (), 1e-4f);
  // At or below the working resolution nothing changes.
  est.setWorkingResolution (0);
  est.compute (features);
  EXPECT_FALSE (est.getWorkingProxy ());
  EXPECT_EQ (est.getSpectralBasis ().vectors.rows (), s.numVertices ());
}

TEST (SGSoftFeatureEstimation, RotatedInputGivesTheSameDescriptors)
{
  const Surface s = sgsoft_test::makeBumpyShape (1200);
  pcl::PointCloud<pcl::SGSoftSignature64> a, b;
  for (auto* out : {&a, &b})
  {
    pcl::SGSoftFeatureEstimation<pcl::PointXYZ> est;
    est.setModel (smallModel ());
    est.setInputMesh (toPolygonMesh (out == &a ? s : sgsoft_test::rigidlyMoved (s, 2.0)));
    est.compute (*out);
  }
  double diff = 0;
  for (std::size_t i = 0; i < a.size (); ++i)
    for (int k = 0; k < 64; ++k)
      diff += std::abs (a[i].descriptor[k] - b[i].descriptor[k]);
  EXPECT_LT (diff / (a.size () * 64), 1e-3);
}

TEST (SGSoftFeatureEstimation, PointTypeWorksWithPclKdTree)
{
  const Surface s = sgsoft_test::makeBumpyShape (600);
  pcl::SGSoftFeatureEstimation<pcl::PointXYZ> est;
  est.setModel (smallModel ());
  est.setInputMesh (toPolygonMesh (s));
  pcl::PointCloud<pcl::SGSoftSignature64>::Ptr features (new pcl::PointCloud<pcl::SGSoftSignature64>);
  est.compute (*features);
  pcl::KdTreeFLANN<pcl::SGSoftSignature64> tree;
  tree.setInputCloud (features);
  pcl::Indices nn;
  std::vector<float> sq;
  ASSERT_EQ (tree.nearestKSearch ((*features)[42], 1, nn, sq), 1);
  EXPECT_EQ (nn[0], 42);

  // PCD I/O: the registered fields round-trip exactly (binary) and the field is named.
  const std::string path = sgsoft_test::freshDirectory ("feature_pcd") + "/features.pcd";
  ASSERT_EQ (pcl::io::savePCDFileBinary (path, *features), 0);
  pcl::PointCloud<pcl::SGSoftSignature64> back;
  ASSERT_EQ (pcl::io::loadPCDFile (path, back), 0);
  ASSERT_EQ (back.size (), features->size ());
  for (std::size_t i = 0; i < back.size (); i += 37)
    for (int k = 0; k < 64; ++k)
      ASSERT_EQ (back[i].descriptor[k], (*features)[i].descriptor[k]);
  pcl::PCLPointCloud2 header;
  ASSERT_EQ (pcl::io::loadPCDFile (path, header), 0);
  ASSERT_EQ (header.fields.size (), 1u);
  EXPECT_EQ (header.fields[0].name, "sgsoft64");
  EXPECT_EQ (header.fields[0].count, 64u);
}

TEST (SGSoftFeatureEstimation, SignaturePcdWithoutPclIoReadsBackThroughPcl)
{
  // saveSignaturePcd writes the PCD itself (the library does not link PCL's io): PCL must read
  // it as the point type, value for value.
  DescriptorMatrix d = DescriptorMatrix::Random (123, 64);
  const std::string path = sgsoft_test::freshDirectory ("signature_pcd") + "/described.pcd";
  saveSignaturePcd (path, d);
  pcl::PointCloud<pcl::SGSoftSignature64> back;
  ASSERT_EQ (pcl::io::loadPCDFile (path, back), 0);
  ASSERT_EQ (back.size (), 123u);
  EXPECT_EQ (back.width, 123u);
  EXPECT_EQ (back.height, 1u);
  for (std::size_t i = 0; i < back.size (); ++i)
    for (int k = 0; k < 64; ++k)
      ASSERT_EQ (back[i].descriptor[k], d (static_cast<Eigen::Index> (i), k)) << "point " << i << ", value " << k;
  EXPECT_THROW (saveSignaturePcd (path, DescriptorMatrix::Random (5, 32)), std::runtime_error);
}

TEST (SGSoftFeatureEstimation, EmptyInputFailsCleanly)
{
  pcl::SGSoftFeatureEstimation<pcl::PointXYZ> est;
  est.setModel (smallModel ());
  est.setInputCloud (pcl::PointCloud<pcl::PointXYZ>::Ptr (new pcl::PointCloud<pcl::PointXYZ>));
  pcl::PointCloud<pcl::SGSoftSignature64> out;
  est.compute (out);
  EXPECT_TRUE (out.empty ());
}
