// scan_registration [--data DIR] [--split test|train] [--pairs N] [--seed S]: rigid registration
// of overlapping single-view scans of one body, SGSoft against PCL's own pipeline.
//
// Each pair: one FAUST_r shape (the test shapes 080-099, or the training shapes 000-079 with
// --split train, where the options were chosen) scanned by the virtual scanner from two
// horizontal-ish viewpoints (160 x 160 rays, noise 0.002 sqrt(area)) whose scans overlap by
// 30-90% (shared mesh vertices over the smaller scan's), the second scan moved by a random
// rotation and a translation of about a third of the body's diagonal. Registered by
// examples/scan_registration_pipeline.h: SGSoft (both shipped models) + RANSAC + ICP, and FPFH +
// SampleConsensusPrerejective + ICP; with --sgsoft-verified also the better of verified SGSoft's
// and FPFH's results by the scans' overlap (betterOfTwo). Success: rotation error under 5 degrees and translation
// error under 2% of the body's bounding-box diagonal. --from-truth runs only the final ICP, from
// the true motion (or --start-off degrees off it), on the same pairs: the ceiling of every
// pipeline. A benchmark program: run by hand.
#include "../examples/scan_registration_pipeline.h"

#include <pcl_sgsoft/mesh/pcl_conversions.h>
#include <pcl_sgsoft/mesh/surface_io.h>
#include <pcl_sgsoft/mesh/surface_properties.h>
#include <pcl_sgsoft/model/sgsoft_model.h>
#include <pcl_sgsoft/synth/virtual_scanner.h>

#include <pcl/common/transforms.h>

#include <CLI/CLI.hpp>

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <map>
#include <random>
#include <set>

using namespace pcl::sgsoft;
using scan_registration::Cloud;

namespace {

constexpr double kPi = 3.14159265358979323846;

struct ScanPair
{
  VirtualScan a, b;
  Eigen::Vector3d direction_a, direction_b;
  double overlap = 0;
};

Eigen::Vector3d
horizontalDirection (double azimuth, double elevation)
{
  return {std::sin (azimuth) * std::cos (elevation), std::sin (elevation), -std::cos (azimuth) * std::cos (elevation)};
}

double
vertexOverlap (const VirtualScan& a, const VirtualScan& b)
{
  const std::set<int> va (a.source_vertex.begin (), a.source_vertex.end ()), vb (b.source_vertex.begin (), b.source_vertex.end ());
  std::size_t common = 0;
  for (int v : va)
    common += vb.count (v);
  return static_cast<double> (common) / static_cast<double> (std::min (va.size (), vb.size ()));
}

/** Two scans of \a shape from random viewpoints around it whose overlap is in [0.3, 0.9]. */
ScanPair
overlappingScans (const Surface& shape, std::mt19937_64& rng)
{
  std::uniform_real_distribution<double> azimuth (0.0, 2.0 * kPi), turn (20.0, 150.0), elevation (-20.0, 20.0);
  for (int attempt = 0; attempt < 100; ++attempt)
  {
    ScanPair p;
    const double a = azimuth (rng), b = a + (rng () % 2 ? 1.0 : -1.0) * turn (rng) * kPi / 180.0;
    p.direction_a = horizontalDirection (a, elevation (rng) * kPi / 180.0);
    p.direction_b = horizontalDirection (b, elevation (rng) * kPi / 180.0);
    VirtualScanOptions o;
    o.direction = p.direction_a;
    o.seed = rng ();
    p.a = virtualScan (shape, o);
    o.direction = p.direction_b;
    o.seed = rng ();
    p.b = virtualScan (shape, o);
    p.overlap = vertexOverlap (p.a, p.b);
    if (p.overlap >= 0.3 && p.overlap <= 0.9)
      return p;
  }
  throw std::runtime_error (shape.origin + ": no pair of views overlapping by 30-90% in 100 tries");
}

double
rotationErrorDegrees (const Eigen::Matrix4f& estimate, const Eigen::Matrix4f& truth)
{
  const Eigen::Matrix3f residual = estimate.topLeftCorner<3, 3> () * truth.topLeftCorner<3, 3> ().transpose ();
  return Eigen::AngleAxisf (residual).angle () * 180.0 / kPi;
}

/** The upper of the two middle values for an even count (what the recorded tables used). */
double
median (std::vector<double> v)
{
  if (v.empty ())
    return std::nan ("");
  std::nth_element (v.begin (), v.begin () + static_cast<long> (v.size () / 2), v.end ());
  return v[v.size () / 2];
}

/** Measures of how well \a motion lays \a source onto \a target, for studying how a finished
 * motion should be chosen (--candidates): the fraction of source points within 1, 1/2 and 1/4 of
 * \a inlier of a target point, the same from the target's side, and the mean distance of those
 * within \a inlier. */
std::vector<double>
choiceMeasures (const Cloud::Ptr& source, const Cloud::Ptr& target, const pcl::KdTreeFLANN<pcl::PointXYZ>& target_tree,
                const pcl::KdTreeFLANN<pcl::PointXYZ>& source_tree, const Eigen::Matrix4f& motion, float inlier)
{
  auto nearest = [] (const Cloud& points, const pcl::KdTreeFLANN<pcl::PointXYZ>& tree, const Eigen::Matrix4f& m) {
    std::vector<double> d;
    std::vector<int> index (1);
    std::vector<float> squared (1);
    for (const auto& p : points)
    {
      pcl::PointXYZ q;
      q.getVector3fMap () = m.topLeftCorner<3, 3> () * p.getVector3fMap () + m.topRightCorner<3, 1> ();
      d.push_back (tree.nearestKSearch (q, 1, index, squared) == 1 ? std::sqrt (squared[0]) : 1e9);
    }
    return d;
  };
  const std::vector<double> forward = nearest (*source, target_tree, motion),
                            backward = nearest (*target, source_tree, motion.inverse ());
  auto within = [] (const std::vector<double>& d, double limit) {
    return static_cast<double> (std::count_if (d.begin (), d.end (), [&] (double x) { return x <= limit; })) /
           static_cast<double> (std::max<std::size_t> (d.size (), 1));
  };
  double sum = 0;
  std::size_t n = 0;
  for (double x : forward)
    if (x <= inlier)
      sum += x, ++n;
  return {within (forward, inlier),       within (forward, 0.5 * inlier),  within (forward, 0.25 * inlier),
          within (backward, inlier),      within (backward, 0.5 * inlier), within (backward, 0.25 * inlier),
          n ? sum / static_cast<double> (n) / inlier : 1.0};
}

struct Tally
{
  std::vector<double> rotation, translation, seconds, right_fraction;
  int successes = 0, not_found = 0;
};

} // namespace

int
main (int argc, char** argv)
{
  CLI::App app{"Rigid registration of overlapping single-view scans: SGSoft + RANSAC + ICP against FPFH + "
               "SampleConsensusPrerejective + ICP.",
               "scan_registration"};
  std::string data = "../shared/data", split = "test";
  int pairs = 100;
  std::uint64_t seed = 1;
  // In units of the body's sqrt(area) (about 1.3 m for an adult): chosen on --split train.
  double inlier = 0.02, icp = 0.02, normal_radius = 0.02, feature_radius = 0.06, leaf = 0.015;
  std::string human_model = "models/human.sgsoft", zero_shot_model = "models/zero_shot.sgsoft";
  app.add_option ("--data", data, "Benchmark data folder")->capture_default_str ();
  app.add_option ("--human-model", human_model, "The default model")->capture_default_str ();
  app.add_option ("--zero-shot-model", zero_shot_model, "The zero-shot model (empty: leave it out)")->capture_default_str ();
  app.add_option ("--split", split, "FAUST_r shapes: test (080-099) or train (000-079)")
      ->check (CLI::IsMember ({"test", "train"}))
      ->capture_default_str ();
  app.add_option ("--pairs", pairs, "Scan pairs")->check (CLI::PositiveNumber)->capture_default_str ();
  app.add_option ("--seed", seed, "Views, noise and motions")->capture_default_str ();
  app.add_option ("--leaf", leaf, "Voxel grid both scans are thinned by (x sqrt(area))")->capture_default_str ();
  bool prerejective = false, verified = false, from_truth = false, free_space = false;
  double start_off = 0;
  int verify = 10;
  std::string candidates_csv;
  app.add_option ("--candidates", candidates_csv,
                  "With --sgsoft-verified: write every finished motion of verified SGSoft (default model) and FPFH with "
                  "its errors and measures of fit to this CSV, for studying how to choose among them");
  app.add_option ("--verify", verify, "With --sgsoft-verified: RANSAC hypotheses checked on the whole scans")
      ->check (CLI::PositiveNumber)
      ->capture_default_str ();
  app.add_option ("--start-off", start_off, "With --from-truth: start this many degrees (and a fifth as many % of the diagonal) off");
  app.add_flag ("--from-truth", from_truth,
                "Only the final ICP, started from the true motion: where it settles shows whether the ICP itself, "
                "not the coarse stage, misses");
  app.add_flag ("--sgsoft-verified", verified,
                "Also SGSoft with RANSAC's best hypotheses checked on the whole scans (registerWithSGSoftVerified)");
  app.add_flag ("--free-space", free_space,
                "With --sgsoft-verified: also the same with motions judged by the scans' free space too (MotionCheck with "
                "the sensors), alone and against FPFH");
  app.add_flag ("--sgsoft-prerejective", prerejective,
                "Also SGSoft descriptors in FPFH's pipeline (SampleConsensusPrerejective in place of reciprocal matches "
                "and RANSAC)");
  app.add_option ("--inlier", inlier, "Sample-consensus inlier distance (x sqrt(area))")->capture_default_str ();
  app.add_option ("--icp", icp, "ICP correspondence distance (x sqrt(area))")->capture_default_str ();
  app.add_option ("--normal-radius", normal_radius, "FPFH normal radius (x sqrt(area))")->capture_default_str ();
  app.add_option ("--feature-radius", feature_radius, "FPFH radius (x sqrt(area))")->capture_default_str ();
  CLI11_PARSE (app, argc, argv);
  try
  {
    std::map<std::string, SGSoftModel::ConstPtr> models{{"SGSoft human", SGSoftModel::load (human_model)}};
    if (!zero_shot_model.empty ())
      models.emplace ("SGSoft zero-shot", SGSoftModel::load (zero_shot_model));
    const int first = split == "test" ? 80 : 0, count = split == "test" ? 20 : 80;
    std::mt19937_64 rng (seed);
    std::normal_distribution<double> gauss (0.0, 1.0);
    std::map<std::string, Tally> tally;
    std::vector<double> overlaps;
    std::ofstream candidates_out;
    if (!candidates_csv.empty ())
    {
      candidates_out.open (candidates_csv);
      if (!candidates_out)
        throw std::runtime_error (candidates_csv + ": cannot be written");
      candidates_out << "pair,pipeline,rank,rotation_deg,translation_pct,success,free_space,"
                        "fwd_1,fwd_half,fwd_quarter,bwd_1,bwd_half,bwd_quarter,mean_inlier_distance\n";
    }
    for (int p = 0; p < pairs; ++p)
    {
      char name[32];
      std::snprintf (name, sizeof name, "tr_reg_%03d", first + p % count);
      const Surface shape = loadSurface (data + "/FAUST_r/vtx_5k/" + name + ".off");
      const double unit = std::sqrt (totalArea (shape));
      const double diagonal = (shape.vertices.colwise ().maxCoeff () - shape.vertices.colwise ().minCoeff ()).norm ();
      const ScanPair scans = overlappingScans (shape, rng);
      overlaps.push_back (scans.overlap);

      // The source scan (b) moved by a random rigid motion; the target scan (a) stays.
      Eigen::Affine3f motion = Eigen::Affine3f::Identity ();
      motion.linear () = Eigen::Quaternionf (gauss (rng), gauss (rng), gauss (rng), gauss (rng)).normalized ().toRotationMatrix ();
      motion.translation () = (Eigen::Vector3d (gauss (rng), gauss (rng), gauss (rng)) * diagonal / 3.0).cast<float> ();
      const float leaf_size = static_cast<float> (leaf * unit);
      const Cloud::Ptr target = scan_registration::thinned (toPointCloud (scans.a.surface), leaf_size),
                       source = pcl::make_shared<Cloud> ();
      pcl::transformPointCloud (*scan_registration::thinned (toPointCloud (scans.b.surface), leaf_size), *source, motion);
      const Eigen::Matrix4f truth = motion.inverse ().matrix ();

      // The sensors, far along each view (the scanner is orthographic), for FPFH's normals.
      const Eigen::Vector3f centre = shape.vertices.colwise ().mean ().cast<float> ().transpose ();
      const Eigen::Vector3f sensor_a = centre - 10.0f * static_cast<float> (diagonal) * scans.direction_a.cast<float> ();
      const Eigen::Vector3f sensor_b = motion * (centre - 10.0f * static_cast<float> (diagonal) * scans.direction_b.cast<float> ());

      scan_registration::Scale scale;
      scale.inlier_distance = static_cast<float> (inlier * unit);
      scale.icp_distance = static_cast<float> (icp * unit);
      scale.normal_radius = static_cast<float> (normal_radius * unit);
      scale.feature_radius = static_cast<float> (feature_radius * unit);
      scale.check_distance = static_cast<float> (inlier / 4.0 * unit);

      std::cout << "[" << p + 1 << "/" << pairs << "] " << name << " " << source->size () << " -> " << target->size ()
                << " points, overlap " << std::fixed << std::setprecision (2) << scans.overlap << ":";
      auto score = [&] (const std::string& method, const scan_registration::Result& r) {
        Tally& t = tally[method];
        const double seconds = r.seconds_features + r.seconds_coarse + r.seconds_icp;
        t.seconds.push_back (seconds);
        const double rot = r.found ? rotationErrorDegrees (r.motion, truth) : 180.0;
        const double trans = r.found ? (r.motion.topRightCorner<3, 1> () - truth.topRightCorner<3, 1> ()).norm () / diagonal : 1.0;
        t.rotation.push_back (rot);
        t.translation.push_back (trans);
        t.not_found += !r.found;
        const bool success = rot < 5.0 && trans < 0.02;
        t.successes += success;
        // Descriptor matches the true motion brings within 2% of the diagonal.
        std::size_t right = 0;
        for (const auto& c : r.matches)
          right += (truth.topLeftCorner<3, 3> () * (*source)[static_cast<std::size_t> (c.index_query)].getVector3fMap () +
                    truth.topRightCorner<3, 1> () - (*target)[static_cast<std::size_t> (c.index_match)].getVector3fMap ())
                       .norm () < 0.02 * diagonal;
        if (!r.matches.empty ())
          t.right_fraction.push_back (static_cast<double> (right) / static_cast<double> (r.matches.size ()));
        std::cout << "  " << method << " " << (success ? "ok" : "FAIL") << " " << std::setprecision (1) << rot << " deg "
                  << std::setprecision (2) << 100 * trans << "% (" << r.inliers << "/" << r.candidates << ", "
                  << std::setprecision (2) << seconds << " s)" << std::flush;
      };
      if (from_truth)
      {
        scan_registration::Result r;
        r.found = true;
        const auto start = std::chrono::steady_clock::now ();
        // Started from the truth moved by start_off degrees about a random axis and start_off / 5 %
        // of the diagonal in a random direction (a coarse stage's typical miss).
        // Its own generator, so that the pairs are those of a run without --from-truth.
        std::mt19937_64 off_rng (seed + 1000003u * static_cast<std::uint64_t> (p));
        Eigen::Vector3f axis (gauss (off_rng), gauss (off_rng), gauss (off_rng)),
            shift (gauss (off_rng), gauss (off_rng), gauss (off_rng));
        Eigen::Matrix4f off = Eigen::Matrix4f::Identity ();
        off.topLeftCorner<3, 3> () = Eigen::AngleAxisf (static_cast<float> (start_off * kPi / 180.0), axis.normalized ()).toRotationMatrix ();
        off.topRightCorner<3, 1> () = shift.normalized () * static_cast<float> (start_off / 500.0 * diagonal);
        r.motion = scan_registration::icpPolish (source, target, off * truth, scale.icp_distance);
        r.seconds_icp = scan_registration::secondsSince (start);
        score ("ICP from the true motion", r);
        std::cout << std::endl;
        continue;
      }
      for (const auto& [method, model] : models)
        score (method, scan_registration::registerWithSGSoft (source, target, model, scale));
      const scan_registration::Sensors sensors{sensor_b, sensor_a};
      std::map<std::string, scan_registration::Result> verified_results, free_space_results;
      std::vector<Eigen::Matrix4f> polished;
      if (verified)
        for (const auto& [method, model] : models)
        {
          score (method + " + verified",
                 verified_results[method] = scan_registration::registerWithSGSoftVerified (
                     source, target, model, scale, static_cast<std::size_t> (verify), nullptr,
                     method == "SGSoft human" && candidates_out.is_open () ? &polished : nullptr));
          if (free_space)
            score (method + " + verified with free space",
                   free_space_results[method] = scan_registration::registerWithSGSoftVerified (
                       source, target, model, scale, static_cast<std::size_t> (verify), &sensors));
        }
      if (prerejective)
        for (const auto& [method, model] : models)
          score (method + " + prerejective", scan_registration::registerWithSGSoftPrerejective (source, target, model, scale));
      const auto fpfh = scan_registration::registerWithFpfh (source, sensor_b, target, sensor_a, scale);
      score ("PCL FPFH", fpfh);
      if (candidates_out.is_open ())
      {
        pcl::KdTreeFLANN<pcl::PointXYZ> target_tree, source_tree;
        target_tree.setInputCloud (target);
        source_tree.setInputCloud (source);
        const scan_registration::MotionCheck with_sensors (source, target, scale, &sensors),
            without (source, target, scale);
        auto row = [&] (const std::string& pipeline, std::size_t rank, const Eigen::Matrix4f& m) {
          const double rot = rotationErrorDegrees (m, truth);
          const double trans = (m.topRightCorner<3, 1> () - truth.topRightCorner<3, 1> ()).norm () / diagonal;
          candidates_out << p << "," << pipeline << "," << rank << "," << rot << "," << 100 * trans << ","
                         << (rot < 5.0 && trans < 0.02) << "," << with_sensors.score (m) - without.score (m);
          for (double v : choiceMeasures (source, target, target_tree, source_tree, m, scale.inlier_distance))
            candidates_out << "," << v;
          candidates_out << "\n";
        };
        for (std::size_t k = 0; k < polished.size (); ++k)
          row ("sgsoft", k, polished[k]);
        if (fpfh.found)
          row ("fpfh", 0, fpfh.motion);
        candidates_out.flush ();
      }
      for (const auto& [method, result] : verified_results)
        score (method + " + verified, or FPFH", scan_registration::betterOfTwo (source, target, result, fpfh, scale));
      for (const auto& [method, result] : free_space_results)
        score (method + " + verified with free space, or FPFH",
               scan_registration::betterOfTwo (source, target, result, fpfh, scale, &sensors));
      std::cout << std::endl;
    }

    std::cout << "\n" << pairs << " pairs of " << split << " shapes, seed " << seed << ", overlap median "
              << std::setprecision (2) << median (overlaps) << " (range " << *std::min_element (overlaps.begin (), overlaps.end ())
              << "-" << *std::max_element (overlaps.begin (), overlaps.end ()) << ")\n\n"
              << "| method | success | median rotation error (deg) | median translation error (% diagonal) | "
                 "no motion found | right descriptor matches (median) | time per pair (s, mean) |\n"
                 "|---|---:|---:|---:|---:|---:|---:|\n";
    for (const auto& [method, t] : tally)
    {
      double total = 0;
      for (double s : t.seconds)
        total += s;
      std::cout << "| " << method << " | " << std::setprecision (1) << 100.0 * t.successes / pairs << "% | "
                << std::setprecision (2) << median (t.rotation) << " | " << 100 * median (t.translation) << " | "
                << t.not_found << " | "
                << (t.right_fraction.empty () ? std::string ("n/a") : std::to_string (100 * median (t.right_fraction)).substr (0, 4) + "%")
                << " | " << total / pairs << " |\n";
    }
  }
  catch (const std::exception& e)
  {
    std::cerr << "scan_registration: " << e.what () << "\n";
    return 1;
  }
  return 0;
}
