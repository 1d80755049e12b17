// Between an SGSoftModel (tensors by name, Eigen inference) and the LibTorch modules the trainer
// optimises. Part of pcl_sgsoft_train, the only library that links LibTorch.
#pragma once

#include "../model/sgsoft_network.h"

#include <pcl_sgsoft/model/sgsoft_model.h>

#include <string>

namespace pcl {
namespace sgsoft {

/** LibTorch modules holding \a model's tensors (a copy). */
SGSoftNetwork
toTorchNetwork (const SGSoftModel& model);

/** Copies \a network's tensors into \a model (same configuration). */
void
copyTorchNetwork (SGSoftNetwork& network, SGSoftModel& model);

/** The tensor names, shapes and order of LibTorch's modules for \a config, as the trainer lists
 * them (parameters in registration order, then the buffers), for checking network_tensors.h. */
std::vector<std::pair<std::string, std::vector<long>>>
torchTensorShapes (const ModelConfig& config);

/** Reads a model file of the LibTorch format (version 1, written before the library had its own
 * format). \throws ModelError naming the file. */
SGSoftModel::Ptr
loadLibTorchModel (const std::string& path);

} // namespace sgsoft
} // namespace pcl
