/**
 * \file spectral_methods.h
 * \brief HKS and WKS as benchmark baselines (intrinsic, hence blind to left and right).
 */
#pragma once

#include <pcl_sgsoft/descriptors/spectral_descriptors.h>
#include <pcl_sgsoft/eval/descriptor_method.h>

namespace pcl {
namespace sgsoft {

/** \brief Heat or wave kernel signature of the unit-area surface, compared by L2 distance. */
class SpectralMethod : public DescriptorMethod
{
public:
  enum class Kind
  {
    Hks,
    Wks
  };
  explicit SpectralMethod (Kind kind, const SpectralOptions& options = SpectralOptions ())
    : kind_ (kind), options_ (options)
  {}
  std::string
  name () const override
  {
    return kind_ == Kind::Hks ? "hks" : "wks";
  }
  DescriptorMatrix
  compute (const Surface& surface) const override;

private:
  Kind kind_;
  SpectralOptions options_;
};

} // namespace sgsoft
} // namespace pcl
