/**
 * \file trainer.h
 * \brief Trains an SGSoft model from a TrainConfig, with checkpoints and resume.
 */
#pragma once
// Implemented in pcl_sgsoft_train (the library that links LibTorch).

#include <pcl_sgsoft/train/train_config.h>

#include <string>
#include <utility>
#include <vector>

namespace pcl {
namespace sgsoft {

/** \brief What a run measured. */
struct TrainResult
{
  int steps = 0;                  ///< steps done in total (including before a resume)
  double seconds = 0;             ///< wall time of this invocation
  double first_loss = 0, last_loss = 0; ///< mean total loss over the first and last logged windows
  double validation_error = -1;   ///< mean geodesic error x1 of validation shapes onto the template (-1: none)
  std::string model_path;
};

/** \brief Runs (or resumes) training. Prints a progress line with the loss terms and an ETA to stderr,
 * validates every validate_every steps, checkpoints every checkpoint_every steps into
 * checkpoint_dir (a killed run resumes from there unless \a restart), and writes the final model. */
TrainResult
trainModel (const TrainConfig& config, bool restart = false);

class SGSoftModel;
/** \brief The validation error (mean geodesic error x1 onto the template) of \a model on the
 * held-back training material of \a config, as trainModel() reports it; for comparing model
 * files (checkpoint averages, say) without touching test shapes. With \a per_shape, also each
 * validation shape's name and mean error, to see which kinds of shape a model gets wrong. */
double
validateModel (const TrainConfig& config, SGSoftModel& model,
               std::vector<std::pair<std::string, double>>* per_shape = nullptr);

/** \brief Rewrites a model file of the LibTorch format (format version 1, before the library
 * ran the network without LibTorch) at \a in in the current format at \a out, and returns the
 * model's identity (SGSoftModel::identity(), the same in both formats).
 * \throws ModelError naming the file. */
std::string
upgradeModelFile (const std::string& in, const std::string& out);

} // namespace sgsoft
} // namespace pcl
