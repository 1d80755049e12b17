// The work of sgsoft_batch: a manifest of shapes, each described into a descriptor file and
// mapped to a template, resumable (outputs that exist and verify are kept) and tolerant (a shape
// that fails is recorded and the batch goes on).
#pragma once

#include "described_files.h"

#include <string>
#include <vector>

namespace sgsoft_apps {

/** One shape of a manifest: its id (the file's stem, unique in the manifest) and path. */
struct ManifestEntry
{
  std::string id, path;
};

/** Reads a manifest: one shape path per line (relative to the manifest's folder), blank lines
 * and # comments skipped. \throws std::runtime_error naming the file for a missing or empty
 * manifest or two shapes with the same stem. */
std::vector<ManifestEntry>
readManifest (const std::string& path);

/** Where a batch writes: OUT/descriptors/ID.sgdesc, OUT/maps/ID.map, OUT/reports/ID.tsv,
 * OUT/failed/ID.txt; at the end OUT/report.tsv and OUT/failed.tsv. */
struct BatchLayout
{
  std::string out;
  std::string descriptors (const std::string& id) const;
  std::string map (const std::string& id) const;
  std::string report (const std::string& id) const;
  std::string failure (const std::string& id) const;
};

/** What one shape's processing gave. */
struct ShapeOutcome
{
  bool skipped = false; ///< its outputs existed and verified
  bool failed = false;
  std::string line;     ///< its report line, or the failure's reason
  double seconds = 0;
};

/** Describes \a entry, writes its descriptor file and (with \a template_shape) its map, unless
 * outputs that exist verify against the shape file and the model. Never throws for the shape's
 * own errors: they come back as a failed outcome (and OUT/failed/ID.txt). */
ShapeOutcome
processShape (const ManifestEntry& entry, const BatchLayout& layout, const LazyModel& model,
              const DescribedFile* template_shape, const pcl::sgsoft::DenseMapOptions& options,
              const ShapeLoadOptions& load_options);

/** Gathers the per-shape report lines and failures into OUT/report.tsv and OUT/failed.tsv (in
 * manifest order); returns the number of failures. */
int
assembleReports (const std::vector<ManifestEntry>& manifest, const BatchLayout& layout);

} // namespace sgsoft_apps
