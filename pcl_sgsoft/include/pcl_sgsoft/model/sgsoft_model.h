/**
 * \file sgsoft_model.h
 * \brief A trained SGSoft network: load, save, and describe shapes with unit descriptors.
 */
#pragma once

#include <pcl_sgsoft/model/model_config.h>
#include <pcl_sgsoft/descriptors/descriptor_matching.h>

#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

namespace pcl {
namespace sgsoft {

/** \brief A model file is missing, corrupt, of another version, or does not fit the input. */
class ModelError : public std::runtime_error
{
public:
  using std::runtime_error::runtime_error;
};

/** \brief The SGSoft network with its configuration and input standardisation.
 *
 * One forward pass per shape gives one unit descriptor per vertex; correspondences
 * are cosine nearest neighbours between two shapes' descriptors. The network runs in Eigen
 * (no LibTorch); training (pcl_sgsoft_train) copies its tensors into LibTorch modules and back.
 */
class SGSoftModel
{
public:
  using Ptr = std::shared_ptr<SGSoftModel>;
  using ConstPtr = std::shared_ptr<const SGSoftModel>;

  /** \brief Format version written into model files; older or newer files are refused. */
  static constexpr int kFormatVersion = 1;

  /** \brief A freshly initialised network (parameters drawn from \a seed). */
  explicit SGSoftModel (const ModelConfig& config, std::uint64_t seed = 0);
  ~SGSoftModel ();

  /** \brief Loads a model file. \throws ModelError naming the file and what is wrong with it. */
  static Ptr
  load (const std::string& path);

  /** \brief The configuration of a model file, read from its header alone (no tensors, no
   * checksum): what a shape's inputs need, available before the whole model has loaded.
   * load() checks the whole file. \throws ModelError naming the file and what is wrong. */
  static ModelConfig
  readConfig (const std::string& path);

  /** \brief Writes the model (configuration, metadata and parameters) to \a path. */
  void
  save (const std::string& path) const;

  /** \brief The parameter-wise mean of \a models (checkpoint averaging: models from one run, or
   * runs of one configuration, averaged into one). The configuration is the first model's; the
   * others may differ from it only in whether the odd local-frame moments are kept (as for
   * copyParametersFrom()).
   * \throws ModelError when the list is empty or the configurations differ otherwise. */
  static Ptr
  average (const std::vector<ConstPtr>& models);

  /** \brief Overwrites this model's parameters and input standardisation with \a other's
   * (to continue training from a model file). The configurations may differ in whether the
   * odd local-frame moments are kept (LocalFrameOptions::odd_moments), since that changes no
   * tensor: a continuation can learn to do without them. This model may also add the centre
   * directions (ShapeInputOptions::centre_directions) to \a other's configuration: their modules
   * keep their initial values, whose output is zero, so the copy first computes what \a other does.
   * \throws ModelError when the configurations differ otherwise. */
  void
  copyParametersFrom (const SGSoftModel& other);

  const ModelConfig&
  config () const;

  /** \brief Free-form JSON stored with the model (training data, steps, measured results). */
  std::string metadata = "{}";

  /** \brief Unit descriptors (one row per vertex) from precomputed inputs, in one forward pass. */
  DescriptorMatrix
  describe (const ShapeInputs& inputs) const;

  /** \brief Computes the shape's inputs, then describe(inputs). */
  DescriptorMatrix
  describe (const Surface& surface) const;

  /** \brief A fingerprint of the configuration, parameters and input standardisation (16 hex
   * digits): two models describe alike exactly when their identities agree. Descriptor files
   * record it, so that descriptors of different models are never matched. */
  std::string
  identity () const;

  /** \brief Number of trainable parameters. */
  long
  parameterCount () const;

  /** \brief The tensors and the inference network, for the trainer's bridge (a private header). */
  struct Impl;
  Impl&
  impl ()
  {
    return *impl_;
  }
  const Impl&
  impl () const
  {
    return *impl_;
  }

private:
  /** \brief A model of these parts: load() and average() make theirs without drawing initial tensors. */
  explicit SGSoftModel (std::unique_ptr<Impl> impl);

  std::unique_ptr<Impl> impl_;
};

} // namespace sgsoft
} // namespace pcl
