#include <pcl_sgsoft/eval/pcl_baselines.h>
#include <pcl_sgsoft/mesh/pcl_conversions.h>
#include <pcl_sgsoft/mesh/surface_properties.h>

#include <pcl/features/fpfh_omp.h>
#include <pcl/features/normal_3d_omp.h>
#include <pcl/features/shot_omp.h>

#include <cmath>

namespace pcl {
namespace sgsoft {
namespace {

/** Normals from the mesh when it has faces (consistently oriented), from PCL otherwise. */
pcl::PointCloud<pcl::Normal>::Ptr
normalsOf (const Surface& surface, const pcl::PointCloud<pcl::PointXYZ>::Ptr& cloud, int threads)
{
  pcl::PointCloud<pcl::Normal>::Ptr normals (new pcl::PointCloud<pcl::Normal>);
  if (!surface.isPointCloud ())
  {
    const auto n = vertexNormals (surface);
    normals->resize (cloud->size ());
    for (int i = 0; i < surface.numVertices (); ++i)
      (*normals)[static_cast<std::size_t> (i)] =
          pcl::Normal (static_cast<float> (n (i, 0)), static_cast<float> (n (i, 1)), static_cast<float> (n (i, 2)));
    return normals;
  }
  pcl::NormalEstimationOMP<pcl::PointXYZ, pcl::Normal> ne (static_cast<unsigned> (threads));
  ne.setInputCloud (cloud);
  ne.setKSearch (16);
  ne.compute (*normals);
  return normals;
}

/** Runs a PCL feature estimator with mesh (or estimated) normals at \a radius x sqrt(area).
 * Non-finite values (SHOT leaves NaN where a support has too few points) become zero,
 * so such rows match poorly, as they should. */
template <typename Estimator, typename Signature, int Size, typename Values> DescriptorMatrix
estimateFeatures (const Surface& surface, double radius, int threads, Values Signature::*values)
{
  auto cloud = toPointCloud (surface);
  Estimator estimator (static_cast<unsigned> (threads));
  estimator.setInputCloud (cloud);
  estimator.setInputNormals (normalsOf (surface, cloud, threads));
  estimator.setRadiusSearch (radius * surfaceScale (surface));
  pcl::PointCloud<Signature> out;
  estimator.compute (out);
  DescriptorMatrix d (static_cast<Eigen::Index> (out.size ()), Size);
  for (std::size_t i = 0; i < out.size (); ++i)
    for (int k = 0; k < Size; ++k)
    {
      const float v = (out[i].*values)[k];
      d (static_cast<Eigen::Index> (i), k) = std::isfinite (v) ? v : 0.0f;
    }
  return d;
}

} // namespace

FpfhMethod::FpfhMethod (const MethodOptions& options)
  : radius_ (options.radius > 0 ? options.radius : kFpfhDefaultRadius), threads_ (options.threads)
{}

DescriptorMatrix
FpfhMethod::compute (const Surface& surface) const
{
  using Estimator = pcl::FPFHEstimationOMP<pcl::PointXYZ, pcl::Normal, pcl::FPFHSignature33>;
  return estimateFeatures<Estimator, pcl::FPFHSignature33, 33> (surface, radius_, threads_,
                                                                &pcl::FPFHSignature33::histogram);
}

ShotMethod::ShotMethod (const MethodOptions& options)
  : radius_ (options.radius > 0 ? options.radius : kShotDefaultRadius), threads_ (options.threads)
{}

DescriptorMatrix
ShotMethod::compute (const Surface& surface) const
{
  using Estimator = pcl::SHOTEstimationOMP<pcl::PointXYZ, pcl::Normal, pcl::SHOT352>;
  return estimateFeatures<Estimator, pcl::SHOT352, 352> (surface, radius_, threads_, &pcl::SHOT352::descriptor);
}

void
registerPclBaselines ()
{
  registerDescriptorMethod ("fpfh", [] (const MethodOptions& o) { return std::make_shared<FpfhMethod> (o); });
  registerDescriptorMethod ("shot", [] (const MethodOptions& o) { return std::make_shared<ShotMethod> (o); });
}

} // namespace sgsoft
} // namespace pcl
