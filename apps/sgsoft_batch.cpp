// sgsoft_batch --manifest FILE --out DIR [--template SHAPE] [--model FILE] [--shard i/n]
//              [--threads N] [--raw] ...   (--help lists them)
// mpirun -np N sgsoft_batch --manifest FILE --out DIR ...
// Describes every shape of a manifest once (OUT/descriptors/ID.sgdesc, for sgsoft_match and
// sgsoft_index) and maps it to the template (OUT/maps/ID.map: one line per shape vertex, its
// template vertex). Resumable: shapes whose outputs exist and verify are skipped. A shape that
// fails is recorded in OUT/failed.tsv with its reason and the batch goes on; OUT/report.tsv has
// one line per shape (vertices, seconds, warnings). Under mpirun every rank takes the next shape
// as it finishes one; --shard i/n takes every n-th shape from the i-th (job arrays).
#include "batch_job.h"
#include "cli.h"
#include "work_queue.h"

#include <pcl_sgsoft/threads.h>

#include <pcl/console/print.h>

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <iostream>

namespace fs = std::filesystem;
using namespace pcl::sgsoft;

namespace {

struct Tally
{
  int done = 0, skipped = 0, failed = 0;
  double seconds = 0;
};

void
printProgress (const sgsoft_apps::WorkQueue& queue, long item, long total, const sgsoft_apps::ManifestEntry& entry,
               const sgsoft_apps::ShapeOutcome& outcome, const Tally& tally, double elapsed)
{
  // This process's pace, times the shapes still unclaimed, shared over the processes.
  const int handled = tally.done + tally.skipped + tally.failed;
  const double eta = elapsed / handled * static_cast<double> (std::max (0l, total - item - 1)) / queue.size ();
  std::cerr << (queue.name ().empty () ? "" : "[" + queue.name () + "] ") << item + 1 << "/" << total << " "
            << entry.id << ": "
            << (outcome.skipped ? "kept (outputs verify)" : outcome.failed ? "FAILED: " + outcome.line
                                                                            : std::to_string (outcome.seconds) + " s")
            << ", ETA " << static_cast<int> (eta) << " s\n";
}

Tally
runQueue (sgsoft_apps::WorkQueue& queue, const std::vector<sgsoft_apps::ManifestEntry>& manifest,
          const sgsoft_apps::BatchLayout& layout, const sgsoft_apps::LazyModel& model,
          const sgsoft_apps::DescribedFile* template_shape, const sgsoft_apps::MapFlags& flags)
{
  Tally tally;
  const auto start = std::chrono::steady_clock::now ();
  for (long item = queue.next (); item >= 0; item = queue.next ())
  {
    const auto& entry = manifest[static_cast<std::size_t> (item)];
    const auto outcome = sgsoft_apps::processShape (entry, layout, model, template_shape, sgsoft_apps::mapOptions (flags),
                                                    sgsoft_apps::loadOptions (flags));
    (outcome.skipped ? tally.skipped : outcome.failed ? tally.failed : tally.done) += 1;
    tally.seconds += outcome.seconds;
    const double elapsed = std::chrono::duration<double> (std::chrono::steady_clock::now () - start).count ();
    printProgress (queue, item, static_cast<long> (manifest.size ()), entry, outcome, tally, elapsed);
  }
  return tally;
}

} // namespace

int
main (int argc, char** argv)
{
  pcl::console::setVerbosityLevel (pcl::console::L_ERROR);
  CLI::App app{"Describes every shape of a manifest once and maps it to a template; resumable, distributed under "
               "mpirun or by --shard.",
               "sgsoft_batch"};
  std::string manifest_path, out, template_path, model_path, shard;
  int threads = 0;
  sgsoft_apps::MapFlags flags;
  app.add_option ("--manifest", manifest_path, "One shape file per line (relative to the manifest's folder)")->required ();
  app.add_option ("--out", out, "Output folder")->required ();
  app.add_option ("--template", template_path, "Map every shape to this shape (or descriptor file)");
  app.add_option ("--model", model_path, "Model file (default: the shipped default model)");
  app.add_option ("--shard", shard, "Take every n-th shape from the i-th (i/n, for job arrays; not with mpirun)");
  app.add_option ("--threads", threads, "Threads per process (default: the cores, shared by the ranks on a node)");
  sgsoft_apps::addMapOptions (app, flags);
  return sgsoft_apps::runApp (app, argc, argv, [&] {
    setThreadLimit (threads > 0 ? threads : std::max (1, threadLimit () / sgsoft_apps::processesOnThisNode ()));
    const auto manifest = sgsoft_apps::readManifest (manifest_path);
    const sgsoft_apps::BatchLayout layout{out};
    for (const char* dir : {"descriptors", "maps", "reports", "failed"})
      fs::create_directories (fs::path (out) / dir);
    const sgsoft_apps::LazyModel model (model_path);
    std::unique_ptr<sgsoft_apps::DescribedFile> template_shape;
    if (!template_path.empty ())
      template_shape = std::make_unique<sgsoft_apps::DescribedFile> (
          sgsoft_apps::describeFile (template_path, model, sgsoft_apps::loadOptions (flags)));
    const auto start = std::chrono::steady_clock::now ();
    auto queue = sgsoft_apps::makeWorkQueue (static_cast<long> (manifest.size ()), shard);
    const Tally tally = runQueue (*queue, manifest, layout, model, template_shape.get (), flags);
    const double seconds = std::chrono::duration<double> (std::chrono::steady_clock::now () - start).count ();
    std::cout << (queue->name ().empty () ? "" : "[" + queue->name () + "] ") << tally.done << " described, "
              << tally.skipped << " kept, " << tally.failed << " failed in " << seconds << " s ("
              << 60.0 * tally.done / std::max (seconds, 1e-9) << " shapes per minute, " << threadLimit ()
              << " threads)\n";
    queue->barrier ();
    if (queue->rank () == 0 && queue->name ().rfind ("shard", 0) != 0)
    {
      const int failures = sgsoft_apps::assembleReports (manifest, layout);
      std::cout << "report: " << (fs::path (out) / "report.tsv").string () << ", failed: " << failures << " ("
                << (fs::path (out) / "failed.tsv").string () << ")\n";
    }
  });
}
