/**
 * \file train_config.h
 * \brief Every setting of a training run, read from one JSON file.
 */
#pragma once

#include <pcl_sgsoft/model/model_config.h>
#include <pcl_sgsoft/train/synthetic_set.h>
#include <pcl_sgsoft/train/training_data.h>

#include <string>

namespace pcl {
namespace sgsoft {

/** \brief Which correspondence loss (the paper's Table 2 ablations). */
enum class CorrespondenceLoss
{
  Soft, ///< InfoNCE weighted by the field S~ (the method)
  Hard, ///< InfoNCE on the hard anchor only ("w/o S~")
  Mse   ///< squared error between softmax(A / tau) and S~ ("MSE instead of contrastive")
};

/** \brief Synthetic MakeHuman shapes added to a registered-set run, their anchors carried onto the
 * registered template through a fixed template-to-template map (data.makehuman_onto_template). */
struct MappedSetOptions
{
  SyntheticSetOptions set;
  std::string cache_dir;    ///< inputs of the synthetic shapes (may be the zero-shot run's cache)
  std::string template_map; ///< one registered-template vertex (0-based) per line, per synthetic-template vertex; empty = none
  /** \brief Optional map the other way (registered template -> synthetic template). When given, a
   * synthetic-template vertex keeps its anchor only if going there and back lands within
   * cycle_radius (units of sqrt(area) of the synthetic template) of where it started. */
  std::string inverse_map;
  double cycle_radius = 0.05;
  double fraction = 0.5;    ///< share of training steps that draw a synthetic shape
};

/** \brief A training run. Paths are relative to the working directory. */
struct TrainConfig
{
  std::uint64_t seed = 1;
  int threads = 2;
  std::string output;          ///< final model file
  std::string checkpoint_dir;  ///< checkpoint.pt, latest.sgsoft, log
  RegisteredSetOptions data;   ///< training shapes, template, field settings (and the cache for both sources)
  bool synthetic = false;      ///< data.source "makehuman": train on the synthetic set instead of a registered set
  SyntheticSetOptions synthetic_set;
  MappedSetOptions mapped_set; ///< registered runs only
  std::vector<std::string> validation_shapes; ///< held-back training shapes, scored against the template
  ModelConfig model;
  int steps = 20000;
  int stop_after = -1;         ///< stop this invocation after so many steps (time-boxing); resume later
  double lr = 2e-3, weight_decay = 1e-4, final_lr_fraction = 0.05;
  bool constant_lr = false;    ///< lr_schedule "constant": lr after the warm-up (weight averaging); else cosine decay
  std::string init_model;      ///< start from this model file's parameters and standardisation instead of at random
  int snapshot_every = 0;      ///< also keep the model every so many steps (checkpoint_dir/snapshots), for averaging
  /** Probability that a training step holds the shape's other left-right channels at their
   * mean (the odd local-frame moments and the orientation channels; the template keeps them), so
   * that only the centre directions tell its left from its right: a model learns to read those
   * too, not only the local channels, which real scans and the synthetic bodies share poorly.
   * 0: never. Needs ShapeInputOptions::centre_directions. */
  double handedness_dropout = 0.0;
  /** Probability that a training step instead zeroes the shape's centre directions (as where
   * their reference direction is unreliable), so that only the local channels tell its left from
   * its right: a model that meets both kinds of step learns to weigh both cues, not to follow the
   * one that is strongest on the synthetic bodies. Never on the same step as handedness_dropout
   * (their sum is at most 1). 0: never. Needs ShapeInputOptions::centre_directions. */
  double direction_dropout = 0.0;
  int warmup_steps = 500;      ///< linear learning-rate warm-up
  int part_only_steps = 1000;  ///< curriculum phase 1: part loss only
  int blend_steps = 4000;      ///< curriculum phase 2: cosine blend-in of the correspondence and symmetry losses
  int sample_vertices = 1024;
  double temperature = 0.07, label_smoothing = 0.1;
  double weight_soft = 0.3, weight_part = 0.6, weight_sym = 0.3;
  CorrespondenceLoss loss = CorrespondenceLoss::Soft;
  bool symmetry_loss = true;   ///< ablation "w/o symmetry loss" when false
  int validate_every = 1000, checkpoint_every = 250, log_every = 10;
};

/** \brief Reads a configuration file. Shape lists accept ranges "tr_reg_001..tr_reg_069".
 * \throws std::runtime_error naming the file and the bad field (or when it has stages). */
TrainConfig
loadTrainConfig (const std::string& path);

/** \brief One stage of a curriculum: the configuration with the stage's keys merged in. */
struct TrainStage
{
  std::string name;
  TrainConfig config;
  bool init_model_given = false; ///< the stage names its own init_model (else it continues the stage before)
};

/** \brief A configuration's curriculum. A "stages" list holds JSON merge patches of the rest of
 * the file (any key but output and checkpoint_dir, plus an optional "name"), run in turn; a
 * file without one is a single stage. Call chainStages() before training.
 * \throws std::runtime_error naming the file, the stage and the bad field. */
std::vector<TrainStage>
loadTrainStages (const std::string& path);

/** \brief Wires stages into one run: stage k trains into checkpoint_dir/stageK (its model
 * checkpoint_dir/stageK.sgsoft, the last one's the configuration's output) and starts from the
 * model of the stage before unless it names an init_model. One stage: unchanged. */
void
chainStages (std::vector<TrainStage>& stages);

/** \brief Expands "prefix001..prefix069" into the names in between (zero padding kept); other names pass through. */
std::vector<std::string>
expandShapeNames (const std::vector<std::string>& names);

} // namespace sgsoft
} // namespace pcl
