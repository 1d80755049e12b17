/**
 * \file descriptor_method.h
 * \brief The one interface correspondence methods implement for the benchmark harness.
 */
#pragma once

#include <pcl_sgsoft/descriptors/laplacian.h>
#include <pcl_sgsoft/mesh/surface.h>
#include <pcl_sgsoft/descriptors/descriptor_matching.h>

#include <functional>
#include <memory>
#include <string>
#include <vector>

namespace pcl {
namespace sgsoft {

/** \brief Settings a method may use; each method documents which. */
struct MethodOptions
{
  double radius = 0.0;    ///< support radius in units of sqrt(area); 0 = the method's tuned default
  std::string model_path; ///< learned methods: the model file; empty = the shipped default
  int threads = 2;
};

/** \brief A shape's descriptors with what map refinement and the left-right decision use. */
struct ShapeDescription
{
  DescriptorMatrix descriptors;
  Eigenpairs basis; ///< unit-area Laplacian eigenpairs; empty unless asked for
  /** Descriptors of the shape's mirror image (computed on call); empty for methods that cannot. */
  std::function<DescriptorMatrix ()> mirrored;
};

/** \brief Per-vertex descriptors; correspondences are their nearest neighbours.
 * Each shape is described on its own, so descriptors are computed once per shape. */
class DescriptorMethod
{
public:
  using Ptr = std::shared_ptr<DescriptorMethod>;
  virtual ~DescriptorMethod () = default;

  /** \brief Short name used on the command line and in reports. */
  virtual std::string
  name () const = 0;

  /** \brief One descriptor row per vertex of \a surface (in its own coordinates). */
  virtual DescriptorMatrix
  compute (const Surface& surface) const = 0;

  /** \brief compute(), and the first \a basis_size unit-area Laplacian eigenpairs when it is
   * above 0 (methods that compute them anyway hand theirs over). */
  virtual ShapeDescription
  describe (const Surface& surface, int basis_size) const;

  /** \brief How descriptors are compared. */
  virtual DescriptorMetric
  metric () const
  {
    return DescriptorMetric::Euclidean;
  }
};

/** \brief Makes a method by name. \throws std::invalid_argument listing the known names. */
DescriptorMethod::Ptr
makeDescriptorMethod (const std::string& name, const MethodOptions& options = MethodOptions ());

/** \brief Registers a method factory under \a name (the library registers its own on first use; PCL's FPFH and SHOT: registerPclBaselines()). */
void
registerDescriptorMethod (const std::string& name,
                          std::function<DescriptorMethod::Ptr (const MethodOptions&)> factory);

/** \brief Names of all registered methods. */
std::vector<std::string>
descriptorMethodNames ();

} // namespace sgsoft
} // namespace pcl
