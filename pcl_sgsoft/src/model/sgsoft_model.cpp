#include "sgsoft_model_impl.h"
#include <pcl_sgsoft/atomic_file.h>

#include "../binary_io.h"
#include "threading.h"
#include "../blas_threads.h"

#include <filesystem>
#include <fstream>

namespace pcl {
namespace sgsoft {
namespace {

const char* kFormatName = "pcl_sgsoft-model";

std::string
readString (torch::serialize::InputArchive& archive, const std::string& key)
{
  c10::IValue v;
  archive.read (key, v);
  return v.toStringRef ();
}

/** Whether models of configurations \a a and \a b have the same tensors: they may differ in
 * whether the odd local-frame moments are kept (LocalFrameOptions::odd_moments), which changes
 * the inputs' values, not their number. */
bool
sameTensors (const ModelConfig& a, const ModelConfig& b)
{
  ModelConfig comparable = b;
  comparable.inputs.local.odd_moments = a.inputs.local.odd_moments;
  return modelConfigToJson (comparable) == modelConfigToJson (a);
}

/** Whether a model of configuration \a target can continue one of \a source: the same tensors,
 * or those and the centre-direction or seen-direction modules, which \a target adds (they start
 * at zero output). */
bool
canContinue (const ModelConfig& target, const ModelConfig& source)
{
  ModelConfig comparable = source;
  if (target.inputs.centre_directions)
    comparable.inputs.centre_directions = true;
  if (target.inputs.seen_directions)
    comparable.inputs.seen_directions = true;
  return sameTensors (target, comparable);
}

bool
isCentreDirectionTensor (const std::string& name)
{
  for (const char* prefix : kCentreDirectionModules)
    if (name.rfind (prefix, 0) == 0)
      return true;
  return false;
}

} // namespace

SGSoftModel::SGSoftModel (const ModelConfig& config, std::uint64_t seed)
{
  torch::manual_seed (seed);
  static const bool threads_set = [] {
    configureThreads (availableCores ());
    return true;
  }();
  (void) threads_set;
  impl_.reset (new Impl (config));
}

SGSoftModel::~SGSoftModel () = default;

const ModelConfig&
SGSoftModel::config () const
{
  return impl_->config;
}

long
SGSoftModel::parameterCount () const
{
  long n = 0;
  for (const auto& p : impl_->network->parameters ())
    n += p.numel ();
  return n;
}

void
SGSoftModel::save (const std::string& path) const
{
  torch::serialize::OutputArchive archive;
  archive.write ("format", c10::IValue (std::string (kFormatName)));
  archive.write ("version", c10::IValue (static_cast<int64_t> (kFormatVersion)));
  archive.write ("config", c10::IValue (modelConfigToJson (impl_->config)));
  archive.write ("metadata", c10::IValue (metadata));
  torch::serialize::OutputArchive net;
  impl_->network->save (net);
  archive.write ("network", net);
  try
  {
    replaceFileAtomically (path, [&] (const std::string& temporary) { archive.save_to (temporary); });
  }
  catch (const std::exception& e)
  {
    throw ModelError (path + ": cannot write model (" + e.what () + ")");
  }
}

namespace {

/** Parameters and buffers (the input standardisation) alike, by name. */
torch::OrderedDict<std::string, torch::Tensor>
tensorsOf (const SGSoftNetwork& network)
{
  auto all = network->named_parameters (true);
  for (const auto& b : network->named_buffers (true))
    all.insert (b.key (), b.value ());
  return all;
}

} // namespace

SGSoftModel::Ptr
SGSoftModel::average (const std::vector<ConstPtr>& models)
{
  if (models.empty ())
    throw ModelError ("average: no models given");
  for (const auto& m : models)
    if (!sameTensors (models.front ()->config (), m->config ()))
      throw ModelError ("average: the models have different configurations");
  auto out = std::make_shared<SGSoftModel> (models.front ()->config ());
  torch::NoGradGuard no_grad;
  std::vector<torch::OrderedDict<std::string, torch::Tensor>> sources;
  for (const auto& m : models)
    sources.push_back (tensorsOf (m->impl_->network));
  for (auto& item : tensorsOf (out->impl_->network))
  {
    auto sum = torch::zeros_like (item.value (), torch::kDouble);
    for (const auto& source : sources)
      sum += source[item.key ()].to (torch::kDouble);
    item.value ().copy_ ((sum / static_cast<double> (models.size ())).to (item.value ().dtype ()));
  }
  return out;
}

void
SGSoftModel::copyParametersFrom (const SGSoftModel& other)
{
  if (!canContinue (config (), other.config ()))
    throw ModelError ("copyParametersFrom: the models have different configurations");
  torch::NoGradGuard no_grad;
  const auto source = tensorsOf (other.impl_->network);
  for (auto& item : tensorsOf (impl_->network))
    if (const auto* from = source.find (item.key ()))
      item.value ().copy_ (*from);
    else if (!isCentreDirectionTensor (item.key ()))
      throw ModelError ("copyParametersFrom: the source model has no tensor " + item.key ());
}

SGSoftModel::Ptr
SGSoftModel::load (const std::string& path)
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
    throw ModelError (path + ": not a readable model file (truncated or corrupt)");
  }
  std::string format;
  int64_t version = -1;
  std::string config_json, metadata;
  try
  {
    format = readString (archive, "format");
    c10::IValue v;
    archive.read ("version", v);
    version = v.toInt ();
    config_json = readString (archive, "config");
    metadata = readString (archive, "metadata");
  }
  catch (const std::exception&)
  {
    throw ModelError (path + ": not a pcl_sgsoft model (missing format, version or configuration)");
  }
  if (format != kFormatName)
    throw ModelError (path + ": not a pcl_sgsoft model (format '" + format + "')");
  if (version != kFormatVersion)
    throw ModelError (path + ": model format version " + std::to_string (version) + ", this library reads version " +
                      std::to_string (kFormatVersion));
  ModelConfig config;
  try
  {
    config = modelConfigFromJson (config_json);
  }
  catch (const std::exception& e)
  {
    throw ModelError (path + ": " + e.what ());
  }
  auto model = std::make_shared<SGSoftModel> (config);
  model->metadata = metadata;
  try
  {
    torch::serialize::InputArchive net;
    archive.read ("network", net);
    model->impl_->network->load (net);
  }
  catch (const std::exception&)
  {
    throw ModelError (path + ": network parameters missing or of the wrong shape for its configuration");
  }
  model->impl_->network->eval ();
  return model;
}

std::string
SGSoftModel::identity () const
{
  std::uint64_t h = fnv1a (modelConfigToJson (impl_->config));
  for (const auto& item : tensorsOf (impl_->network))
  {
    h = fnv1a (item.key (), h);
    const auto t = item.value ().contiguous ().to (torch::kCPU);
    h = fnv1a (static_cast<const char*> (t.data_ptr ()), static_cast<std::size_t> (t.numel () * t.element_size ()), h);
  }
  char hex[17];
  std::snprintf (hex, sizeof hex, "%016llx", static_cast<unsigned long long> (h));
  return hex;
}

DescriptorMatrix
SGSoftModel::describe (const ShapeInputs& inputs) const
{
  const int expected = inputChannels (impl_->config.inputs);
  if (inputs.features.cols () != expected)
    throw ModelError ("shape inputs have " + std::to_string (inputs.features.cols ()) + " channels, the model expects " +
                      std::to_string (expected));
  const auto g = static_cast<Eigen::Index> (inputs.centres.size ());
  if (impl_->config.inputs.centre_directions &&
      (inputs.centre_directions.sine.rows () != g || inputs.centre_directions.sine.cols () != g))
    throw ModelError ("the model reads centre directions and the shape inputs have none for their " + std::to_string (g) +
                      " centres (compute them with the model's input options)");
  if (impl_->config.inputs.seen_directions &&
      (inputs.centre_directions.seen_means.rows () != g || inputs.centre_directions.seen_means.cols () !=
                                                               inputs.centre_directions.means.cols ()))
    throw ModelError ("the model reads the centre directions as the others see them and the shape inputs have no "
                      "seen_means for their " + std::to_string (g) + " centres");
  // A NaN never leaves describe(): non-finite inputs or outputs are an error instead.
  if (!inputs.features.allFinite ())
    throw ModelError ("shape inputs are not all finite (a degenerate surface?)");
  torch::NoGradGuard no_grad;
  const auto out = impl_->network->forward (toTensors (inputs));
  const auto d = out.descriptors.contiguous ();
  DescriptorMatrix result (d.size (0), d.size (1));
  std::memcpy (result.data (), d.data_ptr<float> (), sizeof (float) * static_cast<std::size_t> (d.numel ()));
  if (!result.allFinite ())
    throw ModelError ("the network gave non-finite descriptors for these inputs");
  return result;
}

DescriptorMatrix
SGSoftModel::describe (const Surface& surface) const
{
  return describe (computeShapeInputs (surface, impl_->config.inputs));
}

} // namespace sgsoft
} // namespace pcl
