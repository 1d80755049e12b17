#include "torch_bridge.h"

#include "../model/sgsoft_model_impl.h"

#include <pcl_sgsoft/train/trainer.h>

#include <cstring>

#include <filesystem>
#include <stdexcept>

namespace pcl {
namespace sgsoft {
namespace {

/** Parameters and buffers (the input standardisation) alike, by name, in the model's order. */
torch::OrderedDict<std::string, torch::Tensor>
tensorsOf (const SGSoftNetwork& network)
{
  auto all = network->named_parameters (true);
  for (const auto& b : network->named_buffers (true))
    all.insert (b.key (), b.value ());
  return all;
}

std::string
readString (torch::serialize::InputArchive& archive, const std::string& key)
{
  c10::IValue v;
  archive.read (key, v);
  return v.toStringRef ();
}

} // namespace

SGSoftNetwork
toTorchNetwork (const SGSoftModel& model)
{
  SGSoftNetwork network (model.config ());
  torch::NoGradGuard no_grad;
  auto tensors = tensorsOf (network);
  for (const auto& t : model.impl ().tensors)
  {
    auto* target = tensors.find (t.name);
    if (!target || target->numel () != t.size ())
      throw ModelError ("toTorchNetwork: the LibTorch modules have no tensor " + t.name + " of its size");
    target->copy_ (torch::from_blob (const_cast<float*> (t.values.data ()), target->sizes (), torch::kFloat32));
  }
  network->eval ();
  return network;
}

void
copyTorchNetwork (SGSoftNetwork& network, SGSoftModel& model)
{
  const auto tensors = tensorsOf (network);
  for (auto& t : model.impl ().tensors)
  {
    const auto* source = tensors.find (t.name);
    if (!source || source->numel () != t.size ())
      throw ModelError ("copyTorchNetwork: the LibTorch modules have no tensor " + t.name + " of its size");
    const auto values = source->detach ().contiguous ().to (torch::kCPU, torch::kFloat32);
    std::memcpy (t.values.data (), values.data_ptr<float> (), sizeof (float) * static_cast<std::size_t> (t.size ()));
  }
  model.impl ().rebuild ();
}

std::vector<std::pair<std::string, std::vector<long>>>
torchTensorShapes (const ModelConfig& config)
{
  std::vector<std::pair<std::string, std::vector<long>>> out;
  for (const auto& item : tensorsOf (SGSoftNetwork (config)))
    out.emplace_back (item.key (), std::vector<long> (item.value ().sizes ().begin (), item.value ().sizes ().end ()));
  return out;
}

SGSoftModel::Ptr
loadLibTorchModel (const std::string& path)
{
  if (!std::filesystem::exists (path))
    throw ModelError (path + ": model file not found");
  torch::serialize::InputArchive archive;
  try
  {
    archive.load_from (path);
  }
  catch (const std::exception&)
  {
    throw ModelError (path + ": not a readable LibTorch-format model file");
  }
  ModelConfig config;
  std::string metadata;
  try
  {
    if (readString (archive, "format") != "pcl_sgsoft-model")
      throw ModelError (path + ": not a pcl_sgsoft model");
    config = modelConfigFromJson (readString (archive, "config"));
    metadata = readString (archive, "metadata");
  }
  catch (const ModelError&)
  {
    throw;
  }
  catch (const std::exception& e)
  {
    throw ModelError (path + ": not a pcl_sgsoft model (" + e.what () + ")");
  }
  SGSoftNetwork network (config);
  try
  {
    torch::serialize::InputArchive net;
    archive.read ("network", net);
    network->load (net);
  }
  catch (const std::exception&)
  {
    throw ModelError (path + ": network parameters missing or of the wrong shape for its configuration");
  }
  auto model = std::make_shared<SGSoftModel> (config);
  model->metadata = metadata;
  copyTorchNetwork (network, *model);
  return model;
}

std::string
upgradeModelFile (const std::string& in, const std::string& out)
{
  const auto model = loadLibTorchModel (in);
  model->save (out);
  return model->identity ();
}

} // namespace sgsoft
} // namespace pcl
