// The torch side of SGSoftModel, shared with the trainer.
#pragma once

#include "sgsoft_network.h"

#include <pcl_sgsoft/model/sgsoft_model.h>

namespace pcl {
namespace sgsoft {

struct SGSoftModel::Impl
{
  explicit Impl (const ModelConfig& c) : config (c), network (c) {}
  ModelConfig config;
  SGSoftNetwork network;
};

} // namespace sgsoft
} // namespace pcl
