#include "analysis/PoeBootstrap.h"

#include <Eigen/Dense>
#include <algorithm>
#include <atomic>
#include <cmath>
#include <limits>
#include <mutex>

#include "analysis/ParallelFor.h"
#include "analysis/PortableNormal.h"
#include "turmell/geometry/Units.h"

namespace turmell::analysis::detail {
namespace {

using Normal = PortableNormal;

double lineAngle_deg(const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
  return geometry::radToDeg(std::acos(std::min(std::abs(a.normalized().dot(b.normalized())), 1.0)));
}

// Distance of the two lines' points in y = 0; NaN when either is parallel to that plane.
double sagittalDistance(const geometry::Line& a, const geometry::Line& b) {
  const auto pa = a.intersectPlane(Eigen::Vector3d::UnitY(), 0.0, 1e-6);
  const auto pb = b.intersectPlane(Eigen::Vector3d::UnitY(), 0.0, 1e-6);
  if (!pa || !pb) return std::numeric_limits<double>::quiet_NaN();
  return (*pa - *pb).norm();
}

// The 95th percentile (the ⌈0.95 n⌉-th smallest value) of the finite values.
double percentile95(std::vector<double> v) {
  v.erase(std::remove_if(v.begin(), v.end(), [](double x) { return !std::isfinite(x); }), v.end());
  if (v.empty()) return std::numeric_limits<double>::quiet_NaN();
  std::sort(v.begin(), v.end());
  const auto k = static_cast<std::size_t>(std::ceil(0.95 * static_cast<double>(v.size()))) - 1;
  return v[std::min(k, v.size() - 1)];
}

}  // namespace

std::optional<BootstrapSpread> bootstrapPoe(const std::vector<LabelledPose>& poses,
                                            const PoeSolveOutput& fit, double sigma,
                                            bool robustLoss, double robustScale_mm, int replicates,
                                            std::uint64_t seed,
                                            const std::function<bool()>& keepGoing) {
  const TwoAxisModel& m = fit.model;
  // Noise-free data at the fitted angles.
  std::vector<LabelledPose> exact = poses;
  for (std::size_t i = 0; i < poses.size(); ++i) {
    const Eigen::Vector2d t = fit.angles_rad[i] * (180.0 / geometry::kPi);
    exact[i].points = poses[i].trial == Trial::Neutral ? m.neutral : m.platformAt(t.x(), t.y());
  }
  PoeSolveInput in;
  in.indices.resize(poses.size());
  for (std::size_t i = 0; i < poses.size(); ++i) in.indices[i] = static_cast<int>(i);
  in.start = m;
  in.startAngles_rad = fit.angles_rad;
  in.robustLoss = robustLoss;
  in.robustScale_mm = robustScale_mm;
  in.maxIterations = 50;
  in.computeCovariance = false;

  // The noise is drawn in replicate order from the one seeded generator (each replicate starts
  // from a copy of its state, nine deviates per pose); the refits run on the cores
  // (parallelFor) and are collected in replicate order, so the numbers do not depend on the
  // thread count. The caller's keepGoing is called under a lock, as from one thread.
  Normal normal(seed ^ 0x5bd1e9955bd1e995ULL);
  const auto count = static_cast<std::size_t>(std::max(replicates, 0));
  std::vector<Normal> noiseAt;
  noiseAt.reserve(count);
  for (std::size_t b = 0; b < count; ++b) {
    noiseAt.push_back(normal);
    for (std::size_t k = 0; k < 9 * poses.size(); ++k) normal();
  }
  std::mutex callerLock;
  std::atomic<bool> cancelled{false};
  in.keepGoing = [&] {
    const std::lock_guard<std::mutex> lock(callerLock);
    if (!cancelled && keepGoing && !keepGoing()) cancelled = true;
    return !cancelled;
  };
  struct Refit {
    bool usable = false;
    double tcDir = 0.0, stDir = 0.0, tcPt = 0.0, stPt = 0.0;
  };
  std::vector<Refit> refits(count);
  parallelFor(static_cast<int>(count), [&](int b) {
    if (cancelled) return;
    Normal noise = noiseAt[static_cast<std::size_t>(b)];
    std::vector<LabelledPose> data(poses.size());
    for (std::size_t i = 0; i < poses.size(); ++i) {
      Eigen::Matrix<double, 9, 1> z;
      for (int k = 0; k < 9; ++k) z[k] = sigma * noise();
      if (poses[i].sqrtInformation) z = poses[i].sqrtInformation->partialPivLu().solve(z);
      const kinematics::PlatformPoints& x = exact[i].points;
      data[i] = makePose(poses[i].trial, x.A + z.segment<3>(0), x.B + z.segment<3>(3),
                         x.C + z.segment<3>(6));
      data[i].sqrtInformation = poses[i].sqrtInformation;
      data[i].offsetGroup = poses[i].offsetGroup;
      data[i].offsetScale = poses[i].offsetScale;
    }
    PoeSolveInput mine = in;
    mine.poses = &data;
    const PoeSolveOutput r = solvePoe(mine);
    if (r.cancelled || !r.usable) return;
    Refit& f = refits[static_cast<std::size_t>(b)];
    f.usable = true;
    f.tcDir = lineAngle_deg(r.model.tc.direction, m.tc.direction);
    f.stDir = lineAngle_deg(r.model.st.direction, m.st.direction);
    f.tcPt = sagittalDistance(r.model.tc, m.tc);
    f.stPt = sagittalDistance(r.model.st, m.st);
  });
  if (cancelled) return std::nullopt;
  std::vector<double> tcDir, tcPt, stDir, stPt;
  for (const Refit& f : refits) {
    if (!f.usable) continue;
    tcDir.push_back(f.tcDir);
    stDir.push_back(f.stDir);
    tcPt.push_back(f.tcPt);
    stPt.push_back(f.stPt);
  }
  if (2 * static_cast<int>(tcDir.size()) < replicates || tcDir.empty()) return std::nullopt;
  BootstrapSpread s;
  s.replicates = static_cast<int>(tcDir.size());
  s.tcDirection_deg = percentile95(tcDir);
  s.stDirection_deg = percentile95(stDir);
  s.tcPoint_mm = percentile95(tcPt);
  s.stPoint_mm = percentile95(stPt);
  return s;
}

}  // namespace turmell::analysis::detail
