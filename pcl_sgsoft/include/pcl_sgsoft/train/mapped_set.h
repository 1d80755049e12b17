/**
 * \file mapped_set.h
 * \brief Synthetic MakeHuman shapes carried onto a registered template through a fixed
 * template-to-template map, so they can join a supervised (registered-set) run.
 */
#pragma once

#include <pcl_sgsoft/train/train_config.h>
#include <pcl_sgsoft/train/training_data.h>

#include <string>
#include <vector>

namespace pcl {
namespace sgsoft {

/** \brief Reads a template-to-template map: line i is the 0-based target vertex of source vertex i
 * (the format sgsoft_match --map writes), or -1 for none.
 * \throws std::runtime_error naming the file when it cannot be read, has another length than
 * \a source_vertices or names a vertex outside [0, \a target_vertices). */
std::vector<int>
readTemplateMap (const std::string& path, int source_vertices, int target_vertices);

/** \brief Drops (sets to -1) the entries of \a map whose round trip through \a inverse ends farther
 * than \a radius from where it started, distances from \a source_geodesics. Returns how many were kept. */
int
keepCycleConsistent (std::vector<int>& map, const std::vector<int>& inverse, const DistanceMatrix& source_geodesics,
                     double radius);

/** \brief How far a template map is from commuting with the two templates' mirror maps: the mean,
 * over source vertices x with a mapped mirror, of the target geodesic distance between
 * map(mirror_s(x)) and mirror_t(map(x)), in units of sqrt(target area). Near 0 for a map that
 * keeps left and right consistent; a map that swaps sides on some parts scores high there. */
double
mirrorInconsistency (const std::vector<int>& map, const std::vector<int>& source_symmetry,
                     const std::vector<int>& target_symmetry, const DistanceMatrix& target_geodesics, double target_sqrt_area);

/** \brief The synthetic set's training shapes anchored to \a tmpl through the map of \a options
 * (built first if needed). Prints the map's coverage and mirror inconsistency to stderr. */
std::vector<AnchoredShape>
loadMappedSet (const MappedSetOptions& options, const ShapeInputOptions& input_options, const TrainingTemplate& tmpl);

} // namespace sgsoft
} // namespace pcl
