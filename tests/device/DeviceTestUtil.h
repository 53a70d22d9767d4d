#pragma once

#include <Eigen/Geometry>
#include <random>

#include "turmell/device/DeviceProfile.h"
#include "turmell/geometry/Units.h"

// Random platform poses around a profile's home pose, for property tests.
namespace turmell::test {

// The home pose rotated by up to max_deg about a random axis through the platform centroid and
// shifted by up to max_mm along each base axis.
inline Eigen::Isometry3d randomPoseNearHome(const device::DeviceProfile& profile, std::mt19937& rng,
                                            double max_deg = 20.0, double max_mm = 20.0) {
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  Eigen::Vector3d axis(unit(rng), unit(rng), unit(rng));
  if (axis.norm() < 1e-3) axis = Eigen::Vector3d::UnitX();
  const double angle_rad = geometry::degToRad(max_deg * unit(rng));
  const Eigen::Vector3d shift(max_mm * unit(rng), max_mm * unit(rng), max_mm * unit(rng));
  const Eigen::Isometry3d& home = profile.T_base_platform_home;
  const Eigen::Vector3d centroid = home * profile.platform_platform.PM;
  Eigen::Isometry3d motion = Eigen::Isometry3d::Identity();
  motion.translate(centroid + shift);
  motion.rotate(Eigen::AngleAxisd(angle_rad, axis.normalized()));
  motion.translate(-centroid);
  return motion * home;
}

}  // namespace turmell::test
