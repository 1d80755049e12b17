/**
 * \file sgsoft_method.h
 * \brief The learned SGSoft descriptors as a benchmark method ("sgsoft").
 */
#pragma once

#include <pcl_sgsoft/eval/descriptor_method.h>
#include <pcl_sgsoft/model/sgsoft_model.h>

namespace pcl {
namespace sgsoft {

/** \brief The shipped model used when no model file is named. */
std::string
defaultModelPath ();

/** \brief One forward pass per shape; descriptors compared by cosine similarity. */
class SGSoftMethod : public DescriptorMethod
{
public:
  /** \throws ModelError when the model file is missing or bad. */
  explicit SGSoftMethod (const MethodOptions& options = MethodOptions ());
  std::string
  name () const override
  {
    return "sgsoft";
  }
  DescriptorMatrix
  compute (const Surface& surface) const override
  {
    return model_->describe (surface);
  }
  /** The basis comes from the eigensolve of the network's inputs (one solve for both); the
   * mirrored descriptors are one more forward pass over the mirrored inputs. */
  ShapeDescription
  describe (const Surface& surface, int basis_size) const override;
  DescriptorMetric
  metric () const override
  {
    return DescriptorMetric::Cosine;
  }

private:
  SGSoftModel::Ptr model_;
};

} // namespace sgsoft
} // namespace pcl
