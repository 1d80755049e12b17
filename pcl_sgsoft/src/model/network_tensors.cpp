#include "network_tensors.h"

#include <pcl_sgsoft/geodesics/centre_directions.h>
#include <pcl_sgsoft/model/shape_inputs.h>

#include <algorithm>
#include <iterator>
#include <random>
#include <stdexcept>

namespace pcl {
namespace sgsoft {

const char* const kCentreDirectionModules[4] = {"direction_bias_mlp.", "direction_token_mlp.", "seen_bias_mlp.",
                                                "seen_token_mlp."};

long
NamedTensor::size () const
{
  long n = 1;
  for (long d : shape)
    n *= d;
  return n;
}

namespace {

/** How a tensor starts: as a Linear layer's weight or bias (fan_in), ones, zeros or a ramp. */
enum class Start
{
  Linear,
  Ones,
  Zeros,
  Slopes
};

struct Schema
{
  std::vector<NamedTensor> tensors;
  std::vector<Start> starts;
  std::vector<long> fan_in;

  void
  add (const std::string& name, std::vector<long> shape, Start start, long fan = 0)
  {
    tensors.push_back ({name, std::move (shape), {}});
    starts.push_back (start);
    fan_in.push_back (fan);
  }
  void
  linear (const std::string& name, long in, long out, bool zero = false)
  {
    add (name + ".weight", {out, in}, zero ? Start::Zeros : Start::Linear, in);
    add (name + ".bias", {out}, zero ? Start::Zeros : Start::Linear, in);
  }
  void
  layerNorm (const std::string& name, long width)
  {
    add (name + ".weight", {width}, Start::Ones);
    add (name + ".bias", {width}, Start::Zeros);
  }
  /** Linear, GELU, Linear (the last at zero when \a zero_output). */
  void
  mlp (const std::string& name, long in, long hidden, long out, bool zero_output = false)
  {
    linear (name + ".0", in, hidden);
    linear (name + ".2", hidden, out, zero_output);
  }
};

// LibTorch lists a module's own parameters first, then its children's in the order they were
// registered (sgsoft_network.cpp), and the trainer's tensorsOf() appends the buffers.
Schema
schemaOf (const ModelConfig& c)
{
  const long in = inputChannels (c.inputs), vw = c.vertex_width, w = c.token_width;
  const long scales = 2 * static_cast<long> (std::size (kCentreDirectionScales));
  Schema s;
  s.add ("distance_slope", {c.heads}, Start::Slopes);
  s.add ("aggregation_logits", {c.layers}, Start::Zeros);
  s.linear ("vertex_mlp.0", in, vw);
  s.layerNorm ("vertex_mlp.1", vw);
  s.linear ("vertex_mlp.3", vw, vw);
  s.mlp ("patch_mlp", vw + 1, w, w);
  s.mlp ("geodesic_mlp", c.distance_quantiles, w, w);
  for (int l = 0; l < c.layers; ++l)
  {
    const std::string layer = "layer" + std::to_string (l);
    s.layerNorm (layer + ".norm1", w);
    s.layerNorm (layer + ".norm2", w);
    s.linear (layer + ".qkv", w, 3 * w);
    s.linear (layer + ".out", w, w);
    s.linear (layer + ".ffn1", w, c.ffn_width);
    s.linear (layer + ".ffn2", c.ffn_width, w);
    s.layerNorm ("layer_norm" + std::to_string (l), w);
  }
  s.linear ("head1", w + vw, w);
  s.linear ("head2", w, c.descriptor_dim);
  s.linear ("part_head", w, c.parts);
  if (c.inputs.centre_directions)
  {
    s.mlp ("direction_bias_mlp", 3, 16, c.heads, true);
    s.mlp ("direction_token_mlp", scales, w, w, true);
  }
  if (c.inputs.seen_directions)
  {
    s.mlp ("seen_bias_mlp", 3, 16, c.heads, true);
    s.mlp ("seen_token_mlp", scales, w, w, true);
  }
  s.add ("input_mean", {in}, Start::Zeros);
  s.add ("input_std", {in}, Start::Ones);
  return s;
}

} // namespace

std::vector<NamedTensor>
networkTensorShapes (const ModelConfig& config)
{
  return schemaOf (config).tensors;
}

std::vector<NamedTensor>
initialNetworkTensors (const ModelConfig& config, std::uint64_t seed)
{
  Schema s = schemaOf (config);
  std::mt19937_64 rng (seed);
  for (std::size_t t = 0; t < s.tensors.size (); ++t)
  {
    auto& tensor = s.tensors[t];
    tensor.values.assign (static_cast<std::size_t> (tensor.size ()), 0.0f);
    switch (s.starts[t])
    {
    case Start::Linear: {
      const double bound = 1.0 / std::sqrt (static_cast<double> (std::max (1L, s.fan_in[t])));
      std::uniform_real_distribution<double> u (-bound, bound);
      for (float& v : tensor.values)
        v = static_cast<float> (u (rng));
      break;
    }
    case Start::Ones:
      std::fill (tensor.values.begin (), tensor.values.end (), 1.0f);
      break;
    case Start::Slopes:
      for (std::size_t i = 0; i < tensor.values.size (); ++i)
        tensor.values[i] = tensor.values.size () > 1
                               ? static_cast<float> (-1.0 + 3.0 * static_cast<double> (i) / (tensor.values.size () - 1))
                               : -1.0f;
      break;
    case Start::Zeros:
      break;
    }
  }
  return s.tensors;
}

const NamedTensor&
tensorNamed (const std::vector<NamedTensor>& tensors, const std::string& name)
{
  for (const auto& t : tensors)
    if (t.name == name)
      return t;
  throw std::out_of_range ("the network has no tensor " + name);
}

} // namespace sgsoft
} // namespace pcl
