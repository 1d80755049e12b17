#include <pcl_sgsoft/eval/report.h>
#include <pcl_sgsoft/atomic_file.h>

#include <nlohmann/json.hpp>

#include <unistd.h>

#include <chrono>
#include <ctime>
#include <fstream>
#include <iomanip>
#include <sstream>
#include <thread>

namespace pcl {
namespace sgsoft {

std::string
machineDescription ()
{
  char host[256] = {0};
  gethostname (host, sizeof host - 1);
  const std::time_t now = std::chrono::system_clock::to_time_t (std::chrono::system_clock::now ());
  std::ostringstream s;
  s << std::put_time (std::gmtime (&now), "%Y-%m-%d %H:%M UTC") << ", " << host << ", "
    << std::thread::hardware_concurrency () << " cores";
  return s.str ();
}

void
writeJsonReport (const std::string& path, const std::vector<DatasetResult>& results)
{
  nlohmann::json doc;
  doc["machine"] = machineDescription ();
  doc["metric"] = "mean geodesic error on the target / sqrt(target area); summaries also x100";
  for (const auto& r : results)
  {
    nlohmann::json j;
    j["method"] = r.method;
    j["dataset"] = r.dataset;
    j["pairs"] = r.pairs.size ();
    j["mean_error"] = r.mean_error;
    j["mean_error_x100"] = 100.0 * r.mean_error;
    j["median_error_x100"] = 100.0 * r.median_error;
    j["raw_mean_error_x100"] = 100.0 * r.raw_mean_error;
    j["raw_median_error_x100"] = 100.0 * r.raw_median_error;
    j["mirrored_pairs"] = r.mirrored_pairs;
    j["combined_pairs"] = r.combined_pairs;
    j["repaired_pairs"] = r.repaired_pairs;
    j["second_kept_pairs"] = r.second_kept_pairs;
    j["flip_rate"] = r.flip_rate >= 0 ? nlohmann::json (r.flip_rate) : nlohmann::json (nullptr);
    j["median_seconds_per_pair"] = r.median_seconds;
    j["mean_seconds_per_pair"] = r.mean_seconds;
    j["curve"] = {{"thresholds", r.thresholds}, {"fraction", r.curve}};
    nlohmann::json per_pair = nlohmann::json::array ();
    for (const auto& p : r.pairs)
      per_pair.push_back ({{"source", p.source},
                           {"target", p.target},
                           {"mean_error", p.mean_error},
                           {"sym_mean_error", p.sym_mean_error >= 0 ? nlohmann::json (p.sym_mean_error) : nlohmann::json (nullptr)},
                           {"flipped", p.flipped},
                           {"raw_mean_error", p.raw_mean_error},
                           {"points", p.points},
                           {"orientation", p.orientation},
                           {"direct_orientation", p.direct_orientation},
                           {"tried_alternative", p.tried_alternative},
                           {"choice", p.choice == MapChoice::Direct ? "direct" : p.choice == MapChoice::Mirrored ? "mirrored" : "combined"},
                           {"candidate_mean_errors", p.candidate_mean_errors},
                           {"candidate_orientations", p.candidate_orientations},
                           {"facing_away", p.facing_away >= 0 ? nlohmann::json (p.facing_away) : nlohmann::json (nullptr)},
                           {"repaired", p.repaired},
                           {"unrepaired_mean_error", p.repaired ? nlohmann::json (p.unrepaired_mean_error) : nlohmann::json (nullptr)},
                           {"distortion_before", p.distortion_before >= 0 ? nlohmann::json (p.distortion_before) : nlohmann::json (nullptr)},
                           {"weighed", p.weighed},
                           {"distortion", p.distortion >= 0 ? nlohmann::json (p.distortion) : nlohmann::json (nullptr)},
                           {"second_kept", p.second_kept},
                           {"seconds", p.seconds}});
    j["per_pair"] = per_pair;
    doc["results"].push_back (j);
  }
  writeFileAtomically (path, [&] (std::ostream& out) { out << doc.dump (2) << '\n'; });
}

std::string
markdownTable (const std::vector<DatasetResult>& results)
{
  std::ostringstream s;
  s << "| dataset | method | pairs | mean error x100 | median x100 | raw mean | raw median | flip rate | time/pair (s, median) |\n"
    << "|---|---|---:|---:|---:|---:|---:|---:|---:|\n";
  s << std::fixed;
  for (const auto& r : results)
  {
    s << "| " << r.dataset << " | " << r.method << " | " << r.pairs.size () << " | " << std::setprecision (2)
      << 100.0 * r.mean_error << " | " << 100.0 * r.median_error << " | " << 100.0 * r.raw_mean_error << " | "
      << 100.0 * r.raw_median_error << " | ";
    if (r.flip_rate >= 0)
      s << std::setprecision (1) << 100.0 * r.flip_rate << "%";
    else
      s << "n/a";
    s << " | " << std::setprecision (3) << r.median_seconds << " |\n";
  }
  return s.str ();
}

} // namespace sgsoft
} // namespace pcl
