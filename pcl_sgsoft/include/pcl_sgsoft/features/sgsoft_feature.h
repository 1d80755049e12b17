/**
 * \file sgsoft_feature.h
 * \brief pcl::SGSoftFeatureEstimation: learned SGSoft descriptors as a pcl::Feature.
 */
#pragma once

#include <pcl_sgsoft/descriptors/laplacian.h>
#include <pcl_sgsoft/mesh/working_proxy.h>
#include <pcl_sgsoft/model/sgsoft_model.h>
#include <pcl_sgsoft/point_types.h>

#include <pcl/PolygonMesh.h>
#include <pcl/Vertices.h>
#include <pcl/features/feature.h>

#include <string>
#include <vector>

namespace pcl {

/** \brief Estimates SGSoft descriptors: one network pass over the whole search surface.
 *
 * Give the surface as a cloud (setInputCloud, or setSearchSurface when descriptors are
 * wanted only for some points) plus its triangles (setInputPolygons or setInputMesh);
 * without triangles the cloud is treated as a bare point cloud (graph geodesics).
 * setIndices selects the points described, always computed with the whole surface.
 * Input points that are not surface vertices take the descriptor of their nearest vertex.
 * The descriptors do not depend on the position, orientation or scale of the input.
 * A search surface larger than the working resolution (setWorkingResolution(), 8000 vertices by
 * default) is described through a simplified proxy (sgsoft::buildWorkingProxy()) and the
 * descriptors carried back to every vertex; its spectral basis is then the proxy's.
 */
template <typename PointInT, typename PointOutT = pcl::SGSoftSignature64>
class SGSoftFeatureEstimation : public Feature<PointInT, PointOutT>
{
public:
  using Ptr = shared_ptr<SGSoftFeatureEstimation<PointInT, PointOutT>>;
  using ConstPtr = shared_ptr<const SGSoftFeatureEstimation<PointInT, PointOutT>>;
  using PointCloudOut = typename Feature<PointInT, PointOutT>::PointCloudOut;
  using PointCloudIn = typename Feature<PointInT, PointOutT>::PointCloudIn;

  SGSoftFeatureEstimation () { Feature<PointInT, PointOutT>::feature_name_ = "SGSoftFeatureEstimation"; }

  /** \brief Uses an already loaded model (shared between estimators without reloading). */
  void
  setModel (const sgsoft::SGSoftModel::ConstPtr& model)
  {
    model_ = model;
  }

  /** \brief Loads the model from a file. \throws sgsoft::ModelError when it cannot be used. */
  void
  setModelPath (const std::string& path);

  /** \brief The model in use (the shipped default unless one was set). */
  sgsoft::SGSoftModel::ConstPtr
  getModel ();

  /** \brief Triangles (or polygons, fan-triangulated) over the search surface's points. */
  void
  setInputPolygons (const std::vector<pcl::Vertices>& polygons)
  {
    polygons_ = polygons;
  }

  /** \brief A whole mesh: its vertices become the search surface, its polygons the connectivity. */
  void
  setInputMesh (const pcl::PolygonMesh& mesh);

  /** \brief Search surfaces with more vertices than this are described through a working proxy
   * of this many vertices (0: always at full resolution, however large). */
  void
  setWorkingResolution (int vertices)
  {
    working_.vertices = vertices;
  }

  /** \brief Laplacian eigenpairs getSpectralBasis() keeps for map refinement (0, the default:
   * the model's own 64, which cost nothing more). Refinement's default basis
   * (sgsoft::ZoomOutOptions::final_size, 128) needs setBasisSize (128): one eigensolve gives both,
   * about 0.08 s more for a 5k shape. */
  void
  setBasisSize (int eigenpairs)
  {
    basis_size_ = eigenpairs;
  }

  /** \brief The working proxy of the last compute(), or null when the surface was described as it
   * is. With a proxy, getSpectralBasis() has one row per proxy vertex: refine the map between the
   * proxies and carry it to full resolution with sgsoft::liftedMapByPosition(). */
  const std::shared_ptr<const sgsoft::WorkingProxy>&
  getWorkingProxy () const
  {
    return proxy_;
  }

  /** \brief Descriptors of every search-surface vertex from the last compute(), one row each. */
  const sgsoft::DescriptorMatrix&
  getSurfaceDescriptors () const
  {
    return surface_descriptors_;
  }

  /** \brief Laplacian eigenpairs of the search surface from the last compute() (those the
   * network's spectral inputs come from, or setBasisSize() of them), one row per search-surface vertex (per proxy vertex when
   * getWorkingProxy() is set): for map refinement (CorrespondenceEstimationSGSoft::setSourceBasis,
   * sgsoft::zoomOut). */
  const sgsoft::Eigenpairs&
  getSpectralBasis () const
  {
    return spectral_basis_;
  }

protected:
  bool
  initCompute () override;

  void
  computeFeature (PointCloudOut& output) override;

private:
  sgsoft::SGSoftModel::ConstPtr model_;
  std::vector<pcl::Vertices> polygons_;
  typename PointCloudIn::Ptr mesh_cloud_;
  sgsoft::DescriptorMatrix surface_descriptors_;
  sgsoft::Eigenpairs spectral_basis_;
  sgsoft::WorkingResolutionOptions working_;
  int basis_size_ = 0;
  std::shared_ptr<const sgsoft::WorkingProxy> proxy_;
};

} // namespace pcl

#ifdef PCL_NO_PRECOMPILE
#include <pcl_sgsoft/features/impl/sgsoft_feature.hpp>
#endif
