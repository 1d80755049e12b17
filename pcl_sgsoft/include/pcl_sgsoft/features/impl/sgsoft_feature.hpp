/**
 * \file sgsoft_feature.hpp
 * \brief Implementation of pcl::SGSoftFeatureEstimation (instantiated in the library for common point types).
 */
#pragma once

#include <pcl_sgsoft/eval/sgsoft_method.h>
#include <pcl_sgsoft/features/sgsoft_feature.h>
#include <pcl_sgsoft/mesh/pcl_conversions.h>
#include <pcl_sgsoft/mesh/surface_validation.h>
#include <pcl_sgsoft/model/shape_inputs.h>

#include <pcl/conversions.h>
#include <pcl/kdtree/kdtree_flann.h>

namespace pcl {

template <typename PointInT, typename PointOutT> void
SGSoftFeatureEstimation<PointInT, PointOutT>::setModelPath (const std::string& path)
{
  model_ = sgsoft::SGSoftModel::load (path);
}

template <typename PointInT, typename PointOutT> sgsoft::SGSoftModel::ConstPtr
SGSoftFeatureEstimation<PointInT, PointOutT>::getModel ()
{
  if (!model_)
    model_ = sgsoft::SGSoftModel::load (sgsoft::defaultModelPath ());
  return model_;
}

template <typename PointInT, typename PointOutT> void
SGSoftFeatureEstimation<PointInT, PointOutT>::setInputMesh (const pcl::PolygonMesh& mesh)
{
  mesh_cloud_.reset (new PointCloudIn);
  pcl::fromPCLPointCloud2 (mesh.cloud, *mesh_cloud_);
  polygons_ = mesh.polygons;
  this->setSearchSurface (mesh_cloud_);
  if (!this->input_)
    this->setInputCloud (mesh_cloud_);
}

template <typename PointInT, typename PointOutT> bool
SGSoftFeatureEstimation<PointInT, PointOutT>::initCompute ()
{
  // No radius or k: the network sees the whole surface, so Feature's neighbourhood checks do not apply.
  if (!PCLBase<PointInT>::initCompute ())
  {
    PCL_ERROR ("[pcl::%s::initCompute] Init failed.\n", this->getClassName ().c_str ());
    return false;
  }
  if (!this->surface_)
  {
    this->fake_surface_ = true;
    this->surface_ = this->input_;
  }
  if (this->surface_->empty ())
  {
    PCL_ERROR ("[pcl::%s::initCompute] The search surface is empty.\n", this->getClassName ().c_str ());
    return false;
  }
  if (PointOutT::descriptorSize () != getModel ()->config ().descriptor_dim)
  {
    PCL_ERROR ("[pcl::%s::initCompute] The output point type holds %d values, the model gives %d.\n",
               this->getClassName ().c_str (), PointOutT::descriptorSize (), getModel ()->config ().descriptor_dim);
    return false;
  }
  return true;
}

template <typename PointInT, typename PointOutT> void
SGSoftFeatureEstimation<PointInT, PointOutT>::computeFeature (PointCloudOut& output)
{
  sgsoft::Surface surface = polygons_.empty () ? sgsoft::fromPointCloud (*this->surface_, "search surface")
                                               : sgsoft::fromPointCloud (*this->surface_, polygons_, "search surface");
  sgsoft::validateSurface (surface);
  proxy_.reset ();
  if (sgsoft::needsWorkingProxy (surface, working_))
  {
    auto proxy = std::make_shared<sgsoft::WorkingProxy> (sgsoft::buildWorkingProxy (surface, working_));
    sgsoft::ShapeInputs inputs = sgsoft::computeShapeInputs (proxy->surface, getModel ()->config ().inputs, nullptr, basis_size_);
    surface_descriptors_ = sgsoft::liftRows (*proxy, getModel ()->describe (inputs), true);
    spectral_basis_ = std::move (inputs.eigenpairs);
    proxy_ = std::move (proxy);
  }
  else
  {
    sgsoft::ShapeInputs inputs = sgsoft::computeShapeInputs (surface, getModel ()->config ().inputs, nullptr, basis_size_);
    surface_descriptors_ = getModel ()->describe (inputs);
    spectral_basis_ = std::move (inputs.eigenpairs);
  }

  // Input points that are surface vertices map to themselves; others to their nearest vertex.
  std::vector<int> vertex (this->indices_->size ());
  if (this->fake_surface_ || this->surface_ == this->input_)
    for (std::size_t i = 0; i < vertex.size (); ++i)
      vertex[i] = (*this->indices_)[i];
  else
  {
    pcl::KdTreeFLANN<PointInT> tree;
    tree.setInputCloud (this->surface_);
    pcl::Indices nn (1);
    std::vector<float> sq (1);
    for (std::size_t i = 0; i < vertex.size (); ++i)
    {
      tree.nearestKSearch ((*this->input_)[(*this->indices_)[i]], 1, nn, sq);
      vertex[i] = nn[0];
    }
  }
  output.resize (vertex.size ());
  output.width = static_cast<std::uint32_t> (vertex.size ());
  output.height = 1;
  output.is_dense = true;
  for (std::size_t i = 0; i < vertex.size (); ++i)
    for (int k = 0; k < PointOutT::descriptorSize (); ++k)
      output[i].descriptor[k] = surface_descriptors_ (vertex[i], k);
}

} // namespace pcl

#define PCL_INSTANTIATE_SGSoftFeatureEstimation(T) template class PCL_EXPORTS pcl::SGSoftFeatureEstimation<T, pcl::SGSoftSignature64>;
