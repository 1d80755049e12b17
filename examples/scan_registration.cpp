// Example (d): two overlapping depth scans of one person registered rigidly, the way PCL users
// register scans every day: SGSoft correspondences, with PCL's FPFH pipeline as a second opinion.
//
//   example_scan_registration SOURCE.pcd TARGET.pcd [MODEL]   (any cloud or mesh format)
//     prints the 4x4 motion that takes SOURCE onto TARGET;
//   example_scan_registration                                  (no arguments)
//     scans the shipped example body from two views 50 degrees apart with the virtual scanner,
//     moves the first scan by a known motion, registers it back and prints the error; exits 1
//     when the rotation is off by more than 5 degrees.
//
// The pipeline (examples/scan_registration_pipeline.h): both scans thinned by a voxel grid; SGSoft
// descriptors, reciprocal matches, RANSAC's 10 best motions each polished by ICP and checked on the
// whole scans; PCL's own FPFH pipeline beside it; and whichever of the two motions lays more of one
// scan onto the other. Of the header's pipelines, that registered the most training pairs
// (bench/scan_registration; its success rates against PCL's FPFH pipeline are in docs/BENCHMARKS.md).
// FPFH turns its normals towards each scan's sensor: a PCD file's VIEWPOINT, else the origin, where
// a depth camera's own frame has it.
#include "scan_registration_pipeline.h"

#include <pcl_sgsoft/mesh/pcl_conversions.h>
#include <pcl_sgsoft/mesh/surface_io.h>
#include <pcl_sgsoft/mesh/surface_properties.h>
#include <pcl_sgsoft/model/sgsoft_model.h>
#include <pcl_sgsoft/synth/virtual_scanner.h>

#include <pcl/common/transforms.h>
#include <pcl/io/pcd_io.h>

#include <Eigen/Geometry>

#include <cmath>
#include <filesystem>
#include <iostream>

using scan_registration::Cloud;
using scan_registration::thinned;

namespace {

constexpr double kPi = 3.14159265358979323846;

/** A cloud's size: the square root of the area of the surface it samples is not known for a
 * scan, so the pipeline is sized from the bounding-box diagonal (1.44 times the square root of
 * the area for the example body, 1.39 for a FAUST body; 1.5 is used). */
scan_registration::Scale
scaleFor (const Cloud& cloud, float& leaf)
{
  Eigen::Vector3f lo = Eigen::Vector3f::Constant (1e30f), hi = -lo;
  for (const auto& p : cloud)
  {
    lo = lo.cwiseMin (p.getVector3fMap ());
    hi = hi.cwiseMax (p.getVector3fMap ());
  }
  const float unit = (hi - lo).norm () / 1.5f;
  leaf = 0.015f * unit;
  scan_registration::Scale s;
  s.inlier_distance = s.icp_distance = 0.02f * unit;
  s.check_distance = 0.005f * unit;
  return s;
}

/** Where a scan was taken from: a PCD file's VIEWPOINT, else the origin. */
Eigen::Vector3f
sensorOf (const std::string& path)
{
  if (std::filesystem::path (path).extension () != ".pcd")
    return Eigen::Vector3f::Zero ();
  pcl::PCDReader reader;
  pcl::PCLPointCloud2 header;
  Eigen::Vector4f origin = Eigen::Vector4f::Zero ();
  Eigen::Quaternionf orientation;
  int version = 0, type = 0;
  unsigned int offset = 0;
  if (reader.readHeader (path, header, origin, orientation, version, type, offset) < 0)
    throw std::runtime_error (path + ": cannot read its PCD header");
  return origin.head<3> ();
}

/** Verified SGSoft and PCL's FPFH pipeline on the thinned scans, and the better of the two. */
scan_registration::Result
registerScans (const Cloud::Ptr& source, const Cloud::Ptr& target, const pcl::sgsoft::SGSoftModel::ConstPtr& model,
               const scan_registration::Scale& scale, const scan_registration::Sensors& sensors, float leaf)
{
  const auto source_points = thinned (source, leaf), target_points = thinned (target, leaf);
  const auto sgsoft = scan_registration::registerWithSGSoftVerified (source_points, target_points, model, scale);
  const auto fpfh = scan_registration::registerWithFpfh (source_points, sensors.source, target_points, sensors.target, scale);
  bool sgsoft_kept = false;
  auto r = scan_registration::betterOfTwo (source_points, target_points, sgsoft, fpfh, scale, nullptr, &sgsoft_kept);
  const auto seconds = [] (const scan_registration::Result& x) { return x.seconds_features + x.seconds_coarse + x.seconds_icp; };
  std::cout << "SGSoft " << seconds (sgsoft) << " s, PCL FPFH " << seconds (fpfh) << " s; kept "
            << (sgsoft_kept ? "SGSoft's" : "FPFH's") << " motion\n";
  return r;
}

Eigen::Vector3d
horizontal (double degrees)
{
  const double a = degrees * kPi / 180.0;
  return {std::sin (a), 0.0, -std::cos (a)};
}

} // namespace

int
main (int argc, char** argv)
{
  try
  {
    const std::string model_path = argc > 3 ? argv[3] : SGSOFT_EXAMPLE_MODELS "/human.sgsoft";
    const auto model = pcl::sgsoft::SGSoftModel::load (model_path);
    if (argc >= 3)
    {
      auto source = pcl::sgsoft::toPointCloud (pcl::sgsoft::loadSurface (argv[1]));
      auto target = pcl::sgsoft::toPointCloud (pcl::sgsoft::loadSurface (argv[2]));
      float leaf = 0;
      const auto scale = scaleFor (*target, leaf);
      const auto r = registerScans (source, target, model, scale, {sensorOf (argv[1]), sensorOf (argv[2])}, leaf);
      if (!r.found)
        throw std::runtime_error ("no rigid motion found (" + std::to_string (r.inliers) + " of " +
                                  std::to_string (r.candidates) + " points agree)");
      std::cout << r.inliers << " of " << r.candidates << " points agree; motion SOURCE -> TARGET:\n"
                << r.motion << "\n";
      return 0;
    }

    // The demonstration: two views of the example body, the first moved by a known motion.
    const pcl::sgsoft::Surface body = pcl::sgsoft::loadSurface (SGSOFT_EXAMPLE_DATA "/human_b.off");
    pcl::sgsoft::VirtualScanOptions view;
    view.direction = horizontal (0.0);
    const auto front = pcl::sgsoft::toPointCloud (pcl::sgsoft::virtualScan (body, view).surface);
    view.direction = horizontal (50.0);
    view.seed = 2;
    const auto side = pcl::sgsoft::toPointCloud (pcl::sgsoft::virtualScan (body, view).surface);
    Eigen::Affine3f motion = Eigen::Affine3f::Identity ();
    motion.linear () = Eigen::AngleAxisf (1.1f, Eigen::Vector3f (0.3f, 1.0f, 0.2f).normalized ()).toRotationMatrix ();
    motion.translation () = Eigen::Vector3f (4.0f, -2.0f, 3.0f);
    auto moved = pcl::make_shared<Cloud> ();
    pcl::transformPointCloud (*front, *moved, motion);

    float leaf = 0;
    const auto scale = scaleFor (*side, leaf);
    // The scanner is orthographic: its sensor stands far back along each view.
    const Eigen::Vector3f centre = body.vertices.colwise ().mean ().cast<float> ().transpose ();
    const float far = 10.0f * static_cast<float> ((body.vertices.colwise ().maxCoeff () - body.vertices.colwise ().minCoeff ()).norm ());
    const scan_registration::Sensors sensors{motion * (centre - far * horizontal (0.0).cast<float> ()),
                                             centre - far * horizontal (50.0).cast<float> ()};
    const auto r = registerScans (moved, side, model, scale, sensors, leaf);
    const Eigen::Matrix3f residual = r.motion.topLeftCorner<3, 3> () * motion.linear ();
    const double degrees = Eigen::AngleAxisf (residual).angle () * 180.0 / kPi;
    std::cout << "scans of " << front->size () << " and " << side->size () << " points, views 50 degrees apart; "
              << r.inliers << " of " << r.candidates << " points agree; rotation error "
              << (r.found ? degrees : 180.0) << " degrees (" << r.seconds_features + r.seconds_coarse + r.seconds_icp
              << " s)\n";
    return r.found && degrees <= 5.0 ? 0 : 1;
  }
  catch (const std::exception& e)
  {
    std::cerr << "example_scan_registration: " << e.what () << "\n";
    return 1;
  }
}
