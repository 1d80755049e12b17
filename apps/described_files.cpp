#include "described_files.h"
#include "parallel_items.h"

#include <pcl_sgsoft/eval/sgsoft_method.h>
#include <pcl_sgsoft/model/model_config.h>
#include <pcl_sgsoft/mesh/surface_io.h>
#include <pcl_sgsoft/threads.h>

#include <algorithm>
#include <chrono>
#include <future>
#include <filesystem>
#include <numeric>
#include <stdexcept>

namespace sgsoft_apps {

using namespace pcl::sgsoft;

namespace {

double
since (std::chrono::steady_clock::time_point t)
{
  return std::chrono::duration<double> (std::chrono::steady_clock::now () - t).count ();
}

DescribedFile
readDescriptorFile (const std::string& path)
{
  DescribedFile d;
  d.path = path;
  d.from_descriptor_file = true;
  const auto t = std::chrono::steady_clock::now ();
  DescriptorFile f = loadDescriptorFile (path);
  d.shape.descriptors = std::move (f.descriptors);
  d.shape.basis = std::move (f.basis);
  d.file_index = std::move (f.original_index);
  d.file_vertices = f.file_vertices;
  d.model_identity = f.model;
  d.seconds_load = since (t);
  return d;
}

/** Runs \a step; errors from deep inside name the file. */
template <typename Step> void
namingTheFile (const DescribedFile& d, const Step& step)
{
  try
  {
    step ();
  }
  catch (const std::exception& e)
  {
    const std::string what = e.what ();
    if (what.find (d.path) != std::string::npos)
      throw;
    throw std::runtime_error (d.path + ": cannot be described (" + what + ")");
  }
}

/** Network inputs and descriptors of \a surface, into \a shape (with its basis). */
void
describeSurface (DescribedFile& d, const Surface& surface, DescribedShape& shape, const LazyModel& model,
                 int basis_size)
{
  // The inputs need only the configuration: the tensors may still be loading meanwhile. The
  // model's own errors name the model file, outside namingTheFile.
  const auto& options = model.config ().inputs;
  namingTheFile (d, [&] { d.inputs = computeShapeInputs (surface, options, nullptr, basis_size); });
  const auto& network = model.get ();
  namingTheFile (d, [&] { shape.descriptors = network.describe (d.inputs); });
  shape.basis = std::move (d.inputs.eigenpairs);
  shape.surface = &surface;
  d.inputs.eigenpairs = Eigenpairs ();
}

/** A shape above the working resolution: the proxy is described, and its descriptors lifted. */
void
describeThroughProxy (DescribedFile& d, const LazyModel& model, const WorkingResolutionOptions& working,
                      int basis_size)
{
  auto t = std::chrono::steady_clock::now ();
  namingTheFile (d, [&] {
    d.proxy = std::make_shared<WorkingProxy> (buildWorkingProxy (*d.surface, working));
  });
  d.seconds_proxy = since (t);
  d.notes.push_back (d.path + ": " + std::to_string (d.surface->numVertices ()) + " vertices, described through a " +
                     std::to_string (d.proxy->surface.numVertices ()) + "-vertex working proxy (--working-resolution)");
  describeSurface (d, d.proxy->surface, d.proxy_shape, model, basis_size);
  t = std::chrono::steady_clock::now ();
  d.shape.descriptors = liftRows (*d.proxy, d.proxy_shape.descriptors, true);
  d.seconds_proxy += since (t);
}

} // namespace

LazyModel::LazyModel (std::string path) : path_ (std::move (path)) {}

LazyModel::LazyModel (SGSoftModel::ConstPtr model) : given_ (true), model_ (std::move (model)) {}

void
LazyModel::load () const
{
  if (!model_)
    model_ = SGSoftModel::load (path ());
  identity_ = model_->identity ();
}

const SGSoftModel&
LazyModel::get () const
{
  // A load that throws leaves the flag unset: the next caller tries again and reports the error.
  std::call_once (loaded_, [this] { load (); });
  return *model_;
}

const ModelConfig&
LazyModel::config () const
{
  std::call_once (config_read_, [this] {
    if (given_)
      config_ = model_->config ();
    else
      try
      {
        config_ = SGSoftModel::readConfig (path ());
      }
      catch (const ModelError&)
      {
        config_ = get ().config (); // throws the whole file's error, as any other use of the model would
      }
  });
  return config_;
}

const std::string&
LazyModel::identity () const
{
  get ();
  return identity_;
}

void
LazyModel::prefetch () const
{
  if (prefetching_.valid ())
    return;
  // What it throws is thrown again by the get() that needs the model.
  prefetching_ = std::async (std::launch::async, [this] {
                   try
                   {
                     get ();
                   }
                   catch (...)
                   {
                   }
                 }).share ();
}

std::string
LazyModel::path () const
{
  return path_.empty () ? defaultModelPath () : path_;
}

bool
LazyModel::named () const
{
  return !path_.empty ();
}

int
describingWorkers ()
{
  return std::max (2, pcl::sgsoft::threadLimit () / 2);
}

DescribedFile
describeFile (const std::string& path, const LazyModel& model, const ShapeLoadOptions& load_options,
              bool accept_descriptor_files)
{
  if (accept_descriptor_files && isDescriptorFile (path))
    return readDescriptorFile (path);
  model.prefetch (); // loads beside the shape file's reading
  DescribedFile d;
  d.path = path;
  auto t = std::chrono::steady_clock::now ();
  ValidationReport report;
  d.surface = std::make_shared<Surface> (loadSurface (path, load_options.validation, &report));
  for (const auto& note : report.notes)
    d.notes.push_back (path + ": " + note);
  d.file_vertices = report.input_vertices;
  d.file_index = d.surface->original_index;
  if (d.file_index.empty ())
  {
    d.file_index.resize (static_cast<std::size_t> (d.surface->numVertices ()));
    std::iota (d.file_index.begin (), d.file_index.end (), 0);
  }
  d.seconds_load = since (t);
  t = std::chrono::steady_clock::now ();
  if (needsWorkingProxy (*d.surface, load_options.working))
  {
    describeThroughProxy (d, model, load_options.working, load_options.basis_size);
    d.shape.surface = d.surface.get ();
  }
  else
    describeSurface (d, *d.surface, d.shape, model, load_options.basis_size);
  d.model_identity = model.identity ();
  d.seconds_describe = since (t);
  return d;
}

namespace {

bool
sameInputs (const ModelConfig& a, const ModelConfig& b)
{
  ModelConfig b_inputs_on_a = a;
  b_inputs_on_a.inputs = b.inputs;
  return modelConfigToJson (a) == modelConfigToJson (b_inputs_on_a);
}

} // namespace

DescribedFile
describedByAnotherModel (const DescribedFile& d, const LazyModel& model, const LazyModel& other,
                         const ShapeLoadOptions& load_options)
{
  if (d.from_descriptor_file)
    throw std::runtime_error (d.path + ": a descriptor file holds one model's descriptors (give the shape file)");
  if (!sameInputs (model.config (), other.config ()))
    return describeFile (d.path, other, load_options, false);
  const auto t = std::chrono::steady_clock::now ();
  DescribedFile out = d;
  out.notes.clear (); // said once, for the first description
  const auto& network = other.get ();
  if (d.proxy)
  {
    out.proxy_shape.descriptors = network.describe (d.inputs);
    out.shape.descriptors = liftRows (*d.proxy, out.proxy_shape.descriptors, true);
  }
  else
    out.shape.descriptors = network.describe (d.inputs);
  out.model_identity = other.identity ();
  out.seconds_load = out.seconds_proxy = 0;
  out.seconds_describe = since (t);
  return out;
}

std::vector<DescribedFile>
describeFiles (const std::vector<std::string>& paths, const LazyModel& model, const ShapeLoadOptions& load_options,
               bool accept_descriptor_files)
{
  const auto needsModel = [&] (const std::string& path) { return !(accept_descriptor_files && isDescriptorFile (path)); };
  if (std::any_of (paths.begin (), paths.end (), needsModel))
    model.prefetch (); // from here the shapes' threads may share the model
  std::vector<DescribedFile> described (paths.size ());
  forEachItem (static_cast<long> (paths.size ()), describingWorkers (), [&] (long i) {
    described[static_cast<std::size_t> (i)] = describeFile (paths[static_cast<std::size_t> (i)], model, load_options,
                                                            accept_descriptor_files);
  });
  return described;
}

DescriptorFile
toDescriptorFile (const DescribedFile& d, const LazyModel& model, bool with_basis)
{
  DescribedFile copy;
  copy.path = d.path;
  copy.from_descriptor_file = d.from_descriptor_file;
  copy.model_identity = d.model_identity;
  copy.file_vertices = d.file_vertices;
  copy.file_index = d.file_index;
  copy.shape.descriptors = d.shape.descriptors;
  if (with_basis)
    copy.shape.basis = d.shape.basis;
  return toDescriptorFile (std::move (copy), model, with_basis);
}

DescriptorFile
toDescriptorFile (DescribedFile&& d, const LazyModel& model, bool with_basis)
{
  DescriptorFile f;
  f.model = d.model_identity;
  f.model_file = std::filesystem::path (model.path ()).filename ().string ();
  f.shape = d.path;
  f.shape_hash = d.from_descriptor_file ? 0 : fileHash (d.path);
  f.file_vertices = d.file_vertices;
  f.descriptors = std::move (d.shape.descriptors);
  f.original_index = std::move (d.file_index);
  if (with_basis)
    f.basis = std::move (d.shape.basis);
  return f;
}

void
checkSameModel (const DescribedFile& a, const DescribedFile& b, const LazyModel& model)
{
  if (a.model_identity != b.model_identity)
    throw std::runtime_error (b.path + ": described by model " + b.model_identity + ", but " + a.path + " by model " +
                              a.model_identity + " (describe both with the same model)");
  if (model.named () && a.from_descriptor_file && a.model_identity != model.identity ())
    throw std::runtime_error (a.path + ": described by model " + a.model_identity + ", not by " + model.path () + " (" +
                              model.identity () + ")");
}

MirroredDescriptors
mirroredDescriptors (const DescribedFile& d, const LazyModel& model)
{
  if (d.from_descriptor_file)
    return {};
  return [&d, &model] {
    ShapeInputs mirrored = d.inputs;
    mirrorShapeInputs (model.get ().config ().inputs, mirrored);
    return model.get ().describe (mirrored);
  };
}

} // namespace sgsoft_apps
