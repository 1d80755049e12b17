/**
 * \file shape_inputs.h
 * \brief Everything the network needs from one shape, computed once (no torch here).
 */
#pragma once

#include <pcl_sgsoft/descriptors/local_frame_descriptors.h>
#include <pcl_sgsoft/descriptors/orientation_descriptors.h>
#include <pcl_sgsoft/descriptors/spectral_descriptors.h>
#include <pcl_sgsoft/geodesics/centre_directions.h>
#include <pcl_sgsoft/geodesics/grouping.h>
#include <pcl_sgsoft/mesh/surface.h>

#include <string>
#include <vector>

namespace pcl {
namespace sgsoft {

/** \brief How a shape is turned into network inputs. Stored inside model files,
 * because a model only works with the inputs it was trained on. */
struct ShapeInputOptions
{
  int centres = 256;   ///< G: patch centres by geodesic farthest-point sampling
  int group_size = 48; ///< M: vertices per patch
  int ungroup_k = 3;   ///< k nearest centres per vertex
  double ungroup_power = 2.0;
  double ungroup_eps = 1e-4; ///< in (unit-area) distance^p units
  SpectralOptions spectral;
  LocalFrameOptions local;
  OrientationOptions orientation; ///< handedness channels; none unless the model asks for them
  /** Oriented directions between the centres (centreDirections()), for the network's attention;
   * false in models trained before they existed. */
  bool centre_directions = false;
  /** The network also reads the centre directions as the other centres see each one (the
   * transposed pairs and CentreDirections::seen_means); needs centre_directions. False in models
   * trained before this existed. */
  bool seen_directions = false;
};

/** \brief Number of per-vertex input channels for \a options. */
int
inputChannels (const ShapeInputOptions& options);

/** \brief One shape, ready for the network. Distances are in units of sqrt(area). */
struct ShapeInputs
{
  DescriptorMatrix features;       ///< N x C: log HKS, log WKS, local-frame moments, orientation channels
  std::vector<int> centres;        ///< G centre vertices
  IndexMatrix groups;              ///< G x M member vertices of each patch, nearest first
  WeightMatrix group_distances;    ///< G x M distance of each member to its centre
  UngroupingWeights ungroup;       ///< N x k centres and weights
  DistanceMatrix centre_distances; ///< G x G
  CentreDirections centre_directions; ///< G x G each when the options ask for them, else empty
  /** The Laplacian eigenpairs of the unit-area surface the spectral channels come from, kept for
   * map refinement (zoomOut()). Isolated vertices take their nearest mesh vertex's row and no mass.
   * Not stored by saveShapeInputs(). */
  Eigenpairs eigenpairs;
  int numVertices () const { return static_cast<int> (features.rows ()); }
};

/** \brief Timings of computeShapeInputs(), for reports. */
struct ShapeInputTimings
{
  double geodesics = 0, spectral = 0, local = 0;
};

/** \brief The per-vertex input columns a reflection negates: the odd local-frame moments (when
 * \a options keeps them) and the orientation channels. mirrorShapeInputs() negates them, and
 * the trainer's handedness_dropout holds them at their mean. */
std::vector<int>
handednessColumns (const ShapeInputOptions& options);

/** \brief Computes the inputs of a validated surface (mesh: heat method; cloud: graph geodesics).
 * Invariant to rotation, translation and uniform scale of the surface.
 * \param basis_size eigenpairs to keep in ShapeInputs::eigenpairs for map refinement: one
 *        eigensolve gives max(basis_size, options.spectral.eigenpairs), and the spectral
 *        channels read the first options.spectral.eigenpairs of them (0: the model's count; at
 *        most one fewer than the surface's vertices, which may hold fewer than asked). */
ShapeInputs
computeShapeInputs (const Surface& surface, const ShapeInputOptions& options = ShapeInputOptions (),
                    ShapeInputTimings* timings = nullptr, int basis_size = 0);

/** \brief The last, cheap step of computeShapeInputs(), for inputs computed without it: appends
 * the orientation channels of \a options, zeroes the odd local-frame moments when \a options
 * leaves them out, and adds the centre directions when it asks for them. The input cache stores inputs before this step (so caches stay
 * valid across these options) and applies it on load. */
void
completeShapeInputs (const Surface& surface, const ShapeInputOptions& options, ShapeInputs& inputs);

/** \brief Turns a shape's inputs into those of its mirror image: negates the channels a
 * reflection negates (the odd local-frame moments, when kept, the orientation channels and the
 * sines of the centre directions).
 * Everything else is intrinsic and the same for both. Vertex i stays vertex i, so a network
 * that reads these inputs labels vertex i as the other side of the body. */
void
mirrorShapeInputs (const ShapeInputOptions& options, ShapeInputs& inputs);

/** \brief Binary cache of ShapeInputs (per-shape preprocessing is the slow part of training).
 * It holds inputs before completeShapeInputs(): the centre directions are not stored. */
void
saveShapeInputs (const std::string& path, const ShapeInputs& inputs);
ShapeInputs
loadShapeInputs (const std::string& path);

} // namespace sgsoft
} // namespace pcl
