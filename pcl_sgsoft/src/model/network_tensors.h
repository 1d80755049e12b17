// The SGSoft network's tensors by name, without LibTorch: what a model file holds and what the
// inference path (eigen_network.h) reads. The names, shapes and order are those of the LibTorch
// modules the trainer uses (sgsoft_network.h: parameters in registration order, then the input
// standardisation buffers); a test checks that the two agree.
#pragma once

#include <pcl_sgsoft/model/model_config.h>

#include <cstdint>
#include <string>
#include <vector>

namespace pcl {
namespace sgsoft {

/** One float32 tensor, row-major. */
struct NamedTensor
{
  std::string name;
  std::vector<long> shape;
  std::vector<float> values;

  long size () const;
};

/** Every tensor of a network of \a config, in order, with its shape and no values. */
std::vector<NamedTensor>
networkTensorShapes (const ModelConfig& config);

/** A fresh network's tensors drawn from \a seed as LibTorch's defaults draw them (Linear layers
 * uniform in +-1/sqrt(fan_in), layer norms 1 and 0, the centre-direction modules' last layers
 * zero, the attention slopes evenly from -1 to 2, input standardisation 0 and 1); the values
 * differ from LibTorch's own draw. */
std::vector<NamedTensor>
initialNetworkTensors (const ModelConfig& config, std::uint64_t seed);

/** The tensor called \a name. \throws std::out_of_range naming it when there is none. */
const NamedTensor&
tensorNamed (const std::vector<NamedTensor>& tensors, const std::string& name);

/** Names of the parameters that only models with centre directions have (prefixes): the
 * directions' own, then the seen directions'. A model may gain them (copyParametersFrom). */
extern const char* const kCentreDirectionModules[4];

} // namespace sgsoft
} // namespace pcl
