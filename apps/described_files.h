// Shapes as the matching apps take them: shape files (loaded, then described by the model) or
// descriptor files (sgsoft_describe's output, matched without the network).
#pragma once

#include <pcl_sgsoft/mesh/surface_validation.h>
#include <pcl_sgsoft/mesh/working_proxy.h>
#include <pcl_sgsoft/model/descriptor_file.h>
#include <pcl_sgsoft/model/sgsoft_model.h>
#include <pcl_sgsoft/model/shape_inputs.h>
#include <pcl_sgsoft/registration/dense_map.h>

#include <memory>
#include <future>
#include <mutex>
#include <string>
#include <vector>

namespace sgsoft_apps {

/** The model a run uses, loaded on first use: a run on descriptor files alone never loads it. */
class LazyModel
{
public:
  /** \a path: a model file, or empty for the shipped default. */
  explicit LazyModel (std::string path);
  /** An already loaded model. */
  explicit LazyModel (pcl::sgsoft::SGSoftModel::ConstPtr model);

  const pcl::sgsoft::SGSoftModel&
  get () const;

  /** The model's configuration, read from the model file's header alone when the model has not
   * loaded yet: a shape's inputs can be computed while the tensors are still loading. */
  const pcl::sgsoft::ModelConfig&
  config () const;

  /** SGSoftModel::identity() of the model, computed once (it hashes every tensor). */
  const std::string&
  identity () const;

  /** Starts loading the model (and its identity) on a thread of its own, so that reading the
   * shapes overlaps it; get() and identity() wait for it. Once prefetch() has been called, or the
   * model has been loaded, get() and identity() may be called from any thread. */
  void
  prefetch () const;

  /** The model file (the default's path when none was named). */
  std::string
  path () const;

  /** True when a model was named (--model) rather than left to the default. */
  bool
  named () const;

private:
  void
  load () const;

  std::string path_;
  bool given_ = false; // constructed from a loaded model
  mutable std::once_flag config_read_;
  mutable pcl::sgsoft::ModelConfig config_;
  mutable std::once_flag loaded_;
  mutable pcl::sgsoft::SGSoftModel::ConstPtr model_;
  mutable std::string identity_;
  mutable std::shared_future<void> prefetching_; // last: destroyed first, while model_ still exists
};

/** How the apps load a shape file: validation and repair, then the working resolution above
 * which it is described through a proxy. */
struct ShapeLoadOptions
{
  pcl::sgsoft::ValidationOptions validation;
  pcl::sgsoft::WorkingResolutionOptions working;
  /** Laplacian eigenpairs kept for refinement (computeShapeInputs()'s basis_size; 0: the model's). */
  int basis_size = 0;
};

/** A shape file or a descriptor file, described. */
struct DescribedFile
{
  std::string path;
  bool from_descriptor_file = false;
  std::shared_ptr<pcl::sgsoft::Surface> surface; ///< the loaded shape (null for descriptor files)
  pcl::sgsoft::ShapeInputs inputs;              ///< network inputs (shape files; the proxy's when there is one), for the mirror image
  pcl::sgsoft::DescribedShape shape;            ///< descriptors of every vertex; basis and surface when described directly
  /** Set when the shape is larger than the working resolution: the network saw this proxy, and
   * shape.descriptors are its descriptors lifted to every vertex (shape.basis stays empty). */
  std::shared_ptr<pcl::sgsoft::WorkingProxy> proxy;
  pcl::sgsoft::DescribedShape proxy_shape; ///< the proxy as the matcher sees it (with proxy)
  double seconds_proxy = 0;                ///< building the proxy and lifting the descriptors
  std::vector<int> file_index;                  ///< the file's vertex of each described row
  int file_vertices = 0;                        ///< vertices in the shape file
  std::string model_identity;                   ///< SGSoftModel::identity() of the describing model
  std::vector<std::string> notes;               ///< what loading repaired or decided, "FILE: note"
  double seconds_load = 0, seconds_describe = 0;

  int
  rows () const
  {
    return static_cast<int> (shape.descriptors.rows ());
  }
};

/** Loads and describes \a path. Descriptor files (.sgdesc) are read as they are when
 * \a accept_descriptor_files; shape files are validated with \a load_options and described by
 * \a model (errors name the file), through a working proxy when larger than the working resolution. */
DescribedFile
describeFile (const std::string& path, const LazyModel& model, const ShapeLoadOptions& load_options,
              bool accept_descriptor_files = true);

/** \a d (a shape file described by \a model) described by \a other too: its network inputs are
 * reused when both models read the same inputs (the network pass is then all it costs), else
 * the file is described again. \throws std::runtime_error for a descriptor file */
DescribedFile
describedByAnotherModel (const DescribedFile& d, const LazyModel& model, const LazyModel& other,
                         const ShapeLoadOptions& load_options);

/** Shapes described side by side: each description runs about two threads (its input stages)
 * and waits on its single-threaded network part of the time, so two at a time keep two cores
 * busy; one per two cores on larger machines. */
int
describingWorkers ();

/** describeFile() of every path of \a paths, describingWorkers() at a time, each worker taking
 * the next path when it is done; the results in the order given. The model is loaded once
 * (beside the first shapes), and only when a path is a shape file. */
std::vector<DescribedFile>
describeFiles (const std::vector<std::string>& paths, const LazyModel& model, const ShapeLoadOptions& load_options,
               bool accept_descriptor_files = true);

/** The descriptor-file record of a described shape file (with its basis when \a with_basis). */
pcl::sgsoft::DescriptorFile
toDescriptorFile (const DescribedFile& d, const LazyModel& model, bool with_basis = true);

/** The same, taking \a d's descriptors, numbering and basis instead of copying them (megabytes
 * of first-touched memory for a 5k shape). */
pcl::sgsoft::DescriptorFile
toDescriptorFile (DescribedFile&& d, const LazyModel& model, bool with_basis = true);

/** Refuses to match descriptors of different models: \a a and \a b against each other and, when
 * a model was named or a shape file was described, against that model. */
void
checkSameModel (const DescribedFile& a, const DescribedFile& b, const LazyModel& model);

/** The mirror image's descriptors, for the left-right decision (shape files only). */
pcl::sgsoft::MirroredDescriptors
mirroredDescriptors (const DescribedFile& d, const LazyModel& model);

} // namespace sgsoft_apps
