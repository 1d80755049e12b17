#include "sgsoft_model_impl.h"

#include <pcl_sgsoft/atomic_file.h>

#include "../binary_io.h"
#include "../blas_threads.h"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>

namespace pcl {
namespace sgsoft {
namespace {

// The model file: 8 magic bytes, the length of a JSON header (uint64), the header (format,
// version, configuration, metadata, and each tensor's name and shape), the tensors' float32
// values in the header's order, and a 64-bit FNV-1a checksum of everything before it.
// Little-endian, as every machine this library builds on.
constexpr char kMagic[8] = {'S', 'G', 'M', 'O', 'D', 'E', 'L', '2'};
const char* kFormatName = "pcl_sgsoft-model";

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

std::string
readWholeFile (const std::string& path)
{
  std::ifstream in (path, std::ios::binary | std::ios::ate);
  if (!in)
    throw ModelError (path + ": cannot open model file");
  // One read into a buffer of the file's size: a string stream grows and copies its buffer
  // several times, which was half of loading a model.
  std::string bytes (static_cast<std::size_t> (std::max<std::streamoff> (0, in.tellg ())), '\0');
  in.seekg (0);
  if (!in.read (bytes.data (), static_cast<std::streamsize> (bytes.size ())))
    throw ModelError (path + ": cannot read model file");
  return bytes;
}

/** Magic bytes, header length and checksum: what every model file has besides its header and tensors. */
constexpr std::size_t kFixedBytes = sizeof kMagic + 2 * sizeof (std::uint64_t);

/** The header length a model file's first bytes (\a start, at least the magic and the length
 * when \a file_size allows) give, checked against the file's size. */
std::uint64_t
headerLength (const std::string& path, const char* start, std::uint64_t file_size)
{
  if (file_size < kFixedBytes || std::memcmp (start, kMagic, sizeof kMagic) != 0)
    throw ModelError (path + ": not a pcl_sgsoft model (truncated or corrupt)");
  std::uint64_t length = 0;
  std::memcpy (&length, start + sizeof kMagic, sizeof length);
  if (length > file_size - kFixedBytes)
    throw ModelError (path + ": not a readable model file (header length past the end)");
  return length;
}

/** A model file's JSON header, its configuration and metadata. */
struct ModelHeader
{
  nlohmann::json json;
  ModelConfig config;
  std::string metadata;
};

ModelHeader
parseHeader (const std::string& path, const char* text, std::size_t length)
{
  ModelHeader header;
  std::string config_json;
  try
  {
    header.json = nlohmann::json::parse (text, text + length);
    if (header.json.value ("format", std::string ()) != kFormatName)
      throw ModelError (path + ": not a pcl_sgsoft model (format '" + header.json.value ("format", std::string ()) + "')");
    const int version = header.json.value ("version", -1);
    if (version != SGSoftModel::kFormatVersion)
      throw ModelError (path + ": model format version " + std::to_string (version) + ", this library reads version " +
                        std::to_string (SGSoftModel::kFormatVersion));
    config_json = header.json.at ("config").get<std::string> ();
    header.metadata = header.json.at ("metadata").get<std::string> ();
  }
  catch (const ModelError&)
  {
    throw;
  }
  catch (const std::exception&)
  {
    throw ModelError (path + ": not a pcl_sgsoft model (missing format, version or configuration)");
  }
  try
  {
    header.config = modelConfigFromJson (config_json);
  }
  catch (const std::exception& e)
  {
    throw ModelError (path + ": " + e.what ());
  }
  return header;
}

/** The tensors a file's header lists, checked against the configuration's, with their values. */
std::vector<NamedTensor>
readTensors (const std::string& path, const nlohmann::json& listed, const ModelConfig& config, const std::string& bytes,
             std::size_t at, std::size_t end)
{
  std::vector<NamedTensor> tensors = networkTensorShapes (config);
  if (!listed.is_array () || listed.size () != tensors.size ())
    throw ModelError (path + ": network parameters missing or of the wrong shape for its configuration");
  for (std::size_t t = 0; t < tensors.size (); ++t)
  {
    const auto& entry = listed[t];
    if (!entry.is_object () || entry.value ("name", std::string ()) != tensors[t].name ||
        entry.value ("shape", std::vector<long> ()) != tensors[t].shape)
      throw ModelError (path + ": network parameters missing or of the wrong shape for its configuration (at " +
                        tensors[t].name + ")");
    const auto bytes_needed = static_cast<std::size_t> (tensors[t].size ()) * sizeof (float);
    if (end - at < bytes_needed)
      throw ModelError (path + ": truncated model file");
    tensors[t].values.resize (static_cast<std::size_t> (tensors[t].size ()));
    if (bytes_needed > 0)
      std::memcpy (tensors[t].values.data (), bytes.data () + at, bytes_needed);
    at += bytes_needed;
  }
  if (at != end)
    throw ModelError (path + ": model file has " + std::to_string (end - at) + " bytes after its tensors");
  for (const auto& t : tensors)
    for (float v : t.values)
      if (!std::isfinite (v))
        throw ModelError (path + ": tensor " + t.name + " holds a non-finite value");
  return tensors;
}

} // namespace

SGSoftModel::SGSoftModel (const ModelConfig& config, std::uint64_t seed)
    : SGSoftModel (std::make_unique<Impl> (config, initialNetworkTensors (config, seed)))
{
}

SGSoftModel::SGSoftModel (std::unique_ptr<Impl> impl) : impl_ (std::move (impl))
{
  keepEigenOnOneThread ();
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
  for (const auto& t : impl_->tensors)
    if (t.name != "input_mean" && t.name != "input_std") // buffers, not parameters
      n += t.size ();
  return n;
}

void
SGSoftModel::save (const std::string& path) const
{
  nlohmann::json listed = nlohmann::json::array ();
  for (const auto& t : impl_->tensors)
    listed.push_back ({{"name", t.name}, {"shape", t.shape}});
  const nlohmann::json header{{"format", kFormatName},
                              {"version", kFormatVersion},
                              {"config", modelConfigToJson (impl_->config)},
                              {"metadata", metadata},
                              {"tensors", listed}};
  const std::string text = header.dump ();
  std::string bytes (kMagic, sizeof kMagic);
  const std::uint64_t length = text.size ();
  bytes.append (reinterpret_cast<const char*> (&length), sizeof length);
  bytes += text;
  for (const auto& t : impl_->tensors)
    bytes.append (reinterpret_cast<const char*> (t.values.data ()), t.values.size () * sizeof (float));
  const std::uint64_t checksum = fnv1a (bytes);
  bytes.append (reinterpret_cast<const char*> (&checksum), sizeof checksum);
  try
  {
    writeFileAtomically (path, [&] (std::ostream& out) { out.write (bytes.data (), static_cast<std::streamsize> (bytes.size ())); },
                         true);
  }
  catch (const std::exception& e)
  {
    throw ModelError (path + ": cannot write model (" + e.what () + ")");
  }
}

SGSoftModel::Ptr
SGSoftModel::average (const std::vector<ConstPtr>& models)
{
  if (models.empty ())
    throw ModelError ("average: no models given");
  for (const auto& m : models)
    if (!sameTensors (models.front ()->config (), m->config ()))
      throw ModelError ("average: the models have different configurations");
  std::vector<NamedTensor> tensors = models.front ()->impl_->tensors;
  for (std::size_t t = 0; t < tensors.size (); ++t)
  {
    auto& values = tensors[t].values;
    for (std::size_t i = 0; i < values.size (); ++i)
    {
      double sum = 0;
      for (const auto& m : models)
        sum += m->impl_->tensors[t].values[i];
      values[i] = static_cast<float> (sum / static_cast<double> (models.size ()));
    }
  }
  return Ptr (new SGSoftModel (std::make_unique<Impl> (models.front ()->config (), std::move (tensors))));
}

void
SGSoftModel::copyParametersFrom (const SGSoftModel& other)
{
  if (!canContinue (config (), other.config ()))
    throw ModelError ("copyParametersFrom: the models have different configurations");
  for (auto& t : impl_->tensors)
  {
    const NamedTensor* from = nullptr;
    for (const auto& o : other.impl_->tensors)
      if (o.name == t.name)
        from = &o;
    if (from)
      t.values = from->values;
    else if (!isCentreDirectionTensor (t.name))
      throw ModelError ("copyParametersFrom: the source model has no tensor " + t.name);
  }
  impl_->rebuild ();
}

SGSoftModel::Ptr
SGSoftModel::load (const std::string& path)
{
  if (!std::filesystem::exists (path))
    throw ModelError (path + ": model file not found");
  const std::string bytes = readWholeFile (path);
  if (bytes.compare (0, 4, "PK\x03\x04") == 0)
    throw ModelError (path + ": a model in the old LibTorch format (version 1); convert it with "
                             "'sgsoft_train --upgrade-model " + path + " NEW.sgsoft'");
  const std::uint64_t length = headerLength (path, bytes.data (), bytes.size ());
  std::uint64_t checksum = 0;
  std::memcpy (&checksum, bytes.data () + bytes.size () - sizeof checksum, sizeof checksum);
  if (checksum != fnv1a (bytes.data (), bytes.size () - sizeof checksum))
    throw ModelError (path + ": not a readable model file (truncated or corrupt: checksum mismatch)");
  const std::size_t end = bytes.size () - sizeof checksum, header_start = sizeof kMagic + sizeof length;
  const ModelHeader header = parseHeader (path, bytes.data () + header_start, static_cast<std::size_t> (length));
  auto tensors = readTensors (path, header.json.value ("tensors", nlohmann::json ()), header.config, bytes,
                              header_start + static_cast<std::size_t> (length), end);
  Ptr model;
  try
  {
    model.reset (new SGSoftModel (std::make_unique<Impl> (header.config, std::move (tensors))));
  }
  catch (const std::exception& e)
  {
    throw ModelError (path + ": " + e.what ());
  }
  model->metadata = header.metadata;
  return model;
}

ModelConfig
SGSoftModel::readConfig (const std::string& path)
{
  std::ifstream in (path, std::ios::binary | std::ios::ate);
  if (!in)
    throw ModelError (path + ": cannot open model file");
  const auto size = static_cast<std::uint64_t> (std::max<std::streamoff> (0, in.tellg ()));
  char start[sizeof kMagic + sizeof (std::uint64_t)] = {};
  in.seekg (0);
  if (size >= kFixedBytes && !in.read (start, sizeof start))
    throw ModelError (path + ": cannot read model file");
  const std::uint64_t length = headerLength (path, start, size);
  std::string text (static_cast<std::size_t> (length), '\0');
  if (!in.read (text.data (), static_cast<std::streamsize> (length)))
    throw ModelError (path + ": cannot read model file");
  return parseHeader (path, text.data (), text.size ()).config;
}

std::string
SGSoftModel::identity () const
{
  // Configuration, then each tensor's name and bytes in order: the same fingerprint as the
  // LibTorch-format models had, so descriptor files written with them stay valid.
  std::uint64_t h = fnv1a (modelConfigToJson (impl_->config));
  for (const auto& t : impl_->tensors)
  {
    h = fnv1a (t.name, h);
    h = fnv1a (reinterpret_cast<const char*> (t.values.data ()), t.values.size () * sizeof (float), h);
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
  DescriptorMatrix result;
  try
  {
    result = impl_->network->describe (inputs);
  }
  catch (const std::invalid_argument& e)
  {
    throw ModelError (e.what ());
  }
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
