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

} // namespace

FpfhMethod::FpfhMethod (const MethodOptions& options)
  : radius_ (options.radius > 0 ? options.radius : kFpfhDefaultRadius), threads_ (options.threads)
{}

DescriptorMatrix
FpfhMethod::compute (const Surface& surface) const
{
  auto cloud = toPointCloud (surface);
  auto normals = normalsOf (surface, cloud, threads_);
  pcl::FPFHEstimationOMP<pcl::PointXYZ, pcl::Normal, pcl::FPFHSignature33> fpfh (static_cast<unsigned> (threads_));
  fpfh.setInputCloud (cloud);
  fpfh.setInputNormals (normals);
  fpfh.setRadiusSearch (radius_ * surfaceScale (surface));
  pcl::PointCloud<pcl::FPFHSignature33> out;
  fpfh.compute (out);
  DescriptorMatrix d (static_cast<Eigen::Index> (out.size ()), 33);
  for (std::size_t i = 0; i < out.size (); ++i)
    for (int k = 0; k < 33; ++k)
    {
      const float v = out[i].histogram[k];
      d (static_cast<Eigen::Index> (i), k) = std::isfinite (v) ? v : 0.0f;
    }
  return d;
}

ShotMethod::ShotMethod (const MethodOptions& options)
  : radius_ (options.radius > 0 ? options.radius : kShotDefaultRadius), threads_ (options.threads)
{}

DescriptorMatrix
ShotMethod::compute (const Surface& surface) const
{
  auto cloud = toPointCloud (surface);
  auto normals = normalsOf (surface, cloud, threads_);
  pcl::SHOTEstimationOMP<pcl::PointXYZ, pcl::Normal, pcl::SHOT352> shot (static_cast<unsigned> (threads_));
  shot.setInputCloud (cloud);
  shot.setInputNormals (normals);
  shot.setRadiusSearch (radius_ * surfaceScale (surface));
  pcl::PointCloud<pcl::SHOT352> out;
  shot.compute (out);
  DescriptorMatrix d (static_cast<Eigen::Index> (out.size ()), 352);
  // SHOT leaves NaN where a support has too few points: those rows become zero (they then match poorly, as they should).
  for (std::size_t i = 0; i < out.size (); ++i)
    for (int k = 0; k < 352; ++k)
    {
      const float v = out[i].descriptor[k];
      d (static_cast<Eigen::Index> (i), k) = std::isfinite (v) ? v : 0.0f;
    }
  return d;
}

} // namespace sgsoft
} // namespace pcl
