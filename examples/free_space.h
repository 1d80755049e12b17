// Where a scan's sensor saw empty space. Two scans registered right leave each other's free space
// empty: every point of one lies on or behind what the other's sensor saw. A motion that slides one
// scan along the other, or turns it onto the far side of the body, puts points where the sensor
// looked through: in front of the surface it saw, or where it saw nothing. Used by
// scan_registration_pipeline.h to judge motions on more than how many points they bring together.
#pragma once

#include <pcl/common/centroid.h>
#include <pcl/point_cloud.h>
#include <pcl/point_types.h>

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <unordered_map>

namespace scan_registration {

/** The nearest depth a scan's sensor saw in each direction: the scan's points binned on a grid of
 * the sensor's image plane (a pinhole at \a sensor looking at the scan's centroid), cells \a cell
 * wide at the centroid's distance. */
class SensorDepth
{
public:
  SensorDepth (const pcl::PointCloud<pcl::PointXYZ>& scan, const Eigen::Vector3f& sensor, float cell) : origin_ (sensor)
  {
    Eigen::Vector4f mean = Eigen::Vector4f::Zero ();
    pcl::compute3DCentroid (scan, mean);
    const Eigen::Vector3f centroid = mean.head<3> ();
    const Eigen::Vector3f axis = (centroid - origin_).normalized ();
    // Any two directions square to the viewing axis: only the grid's cells matter, not its turn.
    const Eigen::Vector3f side = axis.unitOrthogonal (), up = axis.cross (side);
    to_camera_.row (0) = side.transpose ();
    to_camera_.row (1) = up.transpose ();
    to_camera_.row (2) = axis.transpose ();
    cell_ = cell / std::max ((centroid - origin_).norm (), std::numeric_limits<float>::min ());
    for (const auto& p : scan)
    {
      int u, v;
      float depth;
      if (!project (p.getVector3fMap (), u, v, depth))
        continue;
      auto [at, fresh] = nearest_.try_emplace (key (u, v), depth);
      if (!fresh)
        at->second = std::min (at->second, depth);
      u_min_ = std::min (u_min_, u);
      u_max_ = std::max (u_max_, u);
      v_min_ = std::min (v_min_, v);
      v_max_ = std::max (v_max_, v);
    }
  }

  /** Fraction of \a points, moved by \a motion, that lie where this sensor saw empty space: more
   * than \a tolerance nearer than the nearest depth it saw in their cell and the 8 around it, or
   * in a cell where it saw nothing and none of the 8 around it, within the extent of what it saw.
   * Points behind what it saw were hidden from it, and points outside its extent it may never have
   * looked at: neither counts. */
  double
  violations (const pcl::PointCloud<pcl::PointXYZ>& points, const Eigen::Matrix4f& motion, float tolerance) const
  {
    std::size_t bad = 0;
    for (const auto& p : points)
    {
      int u, v;
      float depth;
      const Eigen::Vector3f moved = motion.topLeftCorner<3, 3> () * p.getVector3fMap () + motion.topRightCorner<3, 1> ();
      if (!project (moved, u, v, depth) || u < u_min_ || u > u_max_ || v < v_min_ || v > v_max_)
        continue;
      float seen = std::numeric_limits<float>::infinity ();
      for (int du = -1; du <= 1; ++du)
        for (int dv = -1; dv <= 1; ++dv)
        {
          const auto at = nearest_.find (key (u + du, v + dv));
          if (at != nearest_.end ())
            seen = std::min (seen, at->second);
        }
      bad += depth < seen - tolerance; // also every point of a cell it saw nothing around
    }
    return points.empty () ? 0.0 : static_cast<double> (bad) / static_cast<double> (points.size ());
  }

private:
  bool
  project (const Eigen::Vector3f& p, int& u, int& v, float& depth) const
  {
    const Eigen::Vector3f c = to_camera_ * (p - origin_);
    if (!(c.z () > 0))
      return false;
    depth = c.z ();
    u = static_cast<int> (std::floor (c.x () / c.z () / cell_));
    v = static_cast<int> (std::floor (c.y () / c.z () / cell_));
    return true;
  }

  static std::int64_t
  key (int u, int v)
  {
    return (static_cast<std::int64_t> (u) << 32) ^ static_cast<std::int64_t> (static_cast<std::uint32_t> (v));
  }

  Eigen::Vector3f origin_;
  Eigen::Matrix3f to_camera_;
  float cell_ = 1.0f; ///< cell width in units of the image plane (tangent of the angle)
  int u_min_ = std::numeric_limits<int>::max (), u_max_ = std::numeric_limits<int>::min ();
  int v_min_ = std::numeric_limits<int>::max (), v_max_ = std::numeric_limits<int>::min ();
  std::unordered_map<std::int64_t, float> nearest_;
};

} // namespace scan_registration
