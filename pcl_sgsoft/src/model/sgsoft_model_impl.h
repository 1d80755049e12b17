// What an SGSoftModel holds: its configuration and its tensors by name, and the Eigen inference
// network built from them. Shared with the trainer's LibTorch bridge (train/torch_bridge.h),
// which copies the tensors into LibTorch modules and back.
#pragma once

#include "eigen_network.h"
#include "network_tensors.h"

#include <pcl_sgsoft/model/sgsoft_model.h>

#include <memory>

namespace pcl {
namespace sgsoft {

struct SGSoftModel::Impl
{
  Impl (const ModelConfig& c, std::vector<NamedTensor> t) : config (c), tensors (std::move (t)) { rebuild (); }

  /** Builds the inference network again; call it after changing the tensors. */
  void
  rebuild ()
  {
    network = std::make_unique<EigenNetwork> (config, tensors);
  }

  ModelConfig config;
  std::vector<NamedTensor> tensors; ///< networkTensorShapes() order
  std::unique_ptr<EigenNetwork> network;
};

} // namespace sgsoft
} // namespace pcl
