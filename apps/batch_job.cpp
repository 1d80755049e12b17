#include "batch_job.h"
#include "app_support.h"

#include <pcl_sgsoft/atomic_file.h>
#include <pcl_sgsoft/eval/benchmark_dataset.h>
#include <pcl_sgsoft/eval/evaluation.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>

namespace fs = std::filesystem;
using namespace pcl::sgsoft;

namespace sgsoft_apps {
namespace {

std::string
firstLine (const std::string& path)
{
  std::ifstream in (path);
  std::string line;
  std::getline (in, line);
  return line;
}

/** The outputs of a finished shape: a descriptor file of this shape file (same bytes) and model,
 * and a map with one line per file vertex. */
bool
outputsVerify (const ManifestEntry& entry, const BatchLayout& layout, const LazyModel& model, bool with_map)
{
  if (!fs::exists (layout.descriptors (entry.id)) || !fs::exists (layout.report (entry.id)) ||
      (with_map && !fs::exists (layout.map (entry.id))))
    return false;
  try
  {
    const DescriptorFile d = loadDescriptorFile (layout.descriptors (entry.id));
    if (d.model != model.identity () || d.shape_hash != fileHash (entry.path))
      return false;
    return !with_map || static_cast<int> (readMap (layout.map (entry.id)).size ()) == d.file_vertices;
  }
  catch (const std::exception&)
  {
    return false; // unreadable: made again
  }
}

std::string
reportLine (const ManifestEntry& entry, const DescribedFile& d, double seconds)
{
  std::ostringstream line;
  std::string warnings;
  for (const auto& note : d.notes)
    warnings += (warnings.empty () ? "" : "; ") + note;
  line << entry.id << '\t' << d.file_vertices << '\t' << seconds << '\t' << (warnings.empty () ? "-" : warnings);
  return line.str ();
}

} // namespace

std::vector<ManifestEntry>
readManifest (const std::string& path)
{
  std::ifstream in (path);
  if (!in)
    throw std::runtime_error (path + ": cannot open the manifest");
  std::vector<ManifestEntry> entries;
  std::map<std::string, std::string> seen;
  std::string line;
  for (int number = 1; std::getline (in, line); ++number)
  {
    const auto first = line.find_first_not_of (" \t\r");
    if (first == std::string::npos || line[first] == '#')
      continue;
    const auto last = line.find_last_not_of (" \t\r");
    fs::path shape = line.substr (first, last - first + 1);
    if (shape.is_relative ())
      shape = fs::path (path).parent_path () / shape;
    const std::string id = shape.stem ().string ();
    if (!seen.emplace (id, shape.string ()).second)
      throw std::runtime_error (path + ":" + std::to_string (number) + ": " + shape.string () + " has the same name as " +
                                seen[id] + " (outputs are named by the file's stem)");
    entries.push_back ({id, shape.lexically_normal ().string ()});
  }
  if (entries.empty ())
    throw std::runtime_error (path + ": the manifest lists no shapes");
  return entries;
}

std::string
BatchLayout::descriptors (const std::string& id) const
{
  return (fs::path (out) / "descriptors" / (id + kDescriptorFileExtension)).string ();
}

std::string
BatchLayout::map (const std::string& id) const
{
  return (fs::path (out) / "maps" / (id + ".map")).string ();
}

std::string
BatchLayout::report (const std::string& id) const
{
  return (fs::path (out) / "reports" / (id + ".tsv")).string ();
}

std::string
BatchLayout::failure (const std::string& id) const
{
  return (fs::path (out) / "failed" / (id + ".txt")).string ();
}

ShapeOutcome
processShape (const ManifestEntry& entry, const BatchLayout& layout, const LazyModel& model,
              const DescribedFile* template_shape, const DenseMapOptions& options, const ShapeLoadOptions& load_options)
{
  ShapeOutcome outcome;
  const auto start = std::chrono::steady_clock::now ();
  if (outputsVerify (entry, layout, model, template_shape != nullptr))
  {
    outcome.skipped = true;
    outcome.line = firstLine (layout.report (entry.id));
    return outcome;
  }
  try
  {
    const DescribedFile d = describeFile (entry.path, model, load_options, false);
    saveDescriptorFile (layout.descriptors (entry.id), toDescriptorFile (d, model));
    if (template_shape)
      writeMap (layout.map (entry.id), mapInFileNumbering (matchDescribed (d, *template_shape, model, options, Directions::Forward)));
    outcome.seconds = std::chrono::duration<double> (std::chrono::steady_clock::now () - start).count ();
    outcome.line = reportLine (entry, d, outcome.seconds);
    writeFileAtomically (layout.report (entry.id), [&] (std::ostream& out) { out << outcome.line << '\n'; });
    fs::remove (layout.failure (entry.id));
  }
  catch (const std::exception& e)
  {
    outcome.failed = true;
    outcome.line = e.what ();
    writeFileAtomically (layout.failure (entry.id), [&] (std::ostream& out) { out << outcome.line << '\n'; });
  }
  return outcome;
}

int
assembleReports (const std::vector<ManifestEntry>& manifest, const BatchLayout& layout)
{
  int failures = 0;
  std::ostringstream report, failed;
  report << "id\tvertices\tseconds\twarnings\n";
  failed << "id\tpath\treason\n";
  for (const auto& entry : manifest)
  {
    if (fs::exists (layout.failure (entry.id)))
    {
      ++failures;
      failed << entry.id << '\t' << entry.path << '\t' << firstLine (layout.failure (entry.id)) << '\n';
    }
    else if (fs::exists (layout.report (entry.id)))
      report << firstLine (layout.report (entry.id)) << '\n';
  }
  writeFileAtomically ((fs::path (layout.out) / "report.tsv").string (), [&] (std::ostream& out) { out << report.str (); });
  writeFileAtomically ((fs::path (layout.out) / "failed.tsv").string (), [&] (std::ostream& out) { out << failed.str (); });
  return failures;
}

} // namespace sgsoft_apps
