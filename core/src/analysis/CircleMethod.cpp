#include <algorithm>
#include <cmath>
#include <random>

#include "analysis/AxisFitParts.h"
#include "analysis/Identifiability.h"
#include "analysis/ParallelFor.h"
#include "analysis/PoeBootstrap.h"
#include "analysis/PoeSolver.h"
#include "turmell/geometry/TangentBasis.h"
#include "turmell/geometry/Units.h"
#include "turmell/kinematics/AnkleModel.h"

// The circle method: one circle fit per movement trial, its confidences by a seeded bootstrap.
namespace turmell::analysis::detail {

using geometry::degToRad;
using geometry::radToDeg;

constexpr int kMinBootstrap = 10;

// The circle method's confidences by a seeded bootstrap: each movement trial's samples are
// resampled with replacement (the neutral pose kept), both axes refitted, and the spread of the
// replicates' directions (in a tangent basis of the estimate, rad²) and sagittal points (x, z;
// mm²) taken as their covariances; the 95 % radii follow as for the PoE fit (radius95). The ROM
// half-widths are 1.96 σ of the extreme samples' angles under the replicate models. Conditional
// on the single-axis-per-trial model: the method's bias under coupled motion is not in them.
// False (nothing set) when too few replicates produced both axes.
bool bootstrapCircles(FitResult& r, const std::vector<LabelledPose>& poses, const FitOptions& o,
                      const kinematics::PlatformPoints& neutral) {
  std::vector<int> flexion, inversion;
  for (std::size_t i = 0; i < poses.size(); ++i) {
    if (poses[i].trial == Trial::Flexion) flexion.push_back(static_cast<int>(i));
    if (poses[i].trial == Trial::Inversion) inversion.push_back(static_cast<int>(i));
  }
  const std::array<int, 4> extremes = extremeSamples(r.angles_deg);
  std::mt19937_64 rng(o.seed);
  auto pick = [&](const std::vector<int>& from) {
    // Unbiased index below from.size() (rejection), identical on every platform.
    const std::uint64_t n = from.size();
    const std::uint64_t limit =
        std::numeric_limits<std::uint64_t>::max() - std::numeric_limits<std::uint64_t>::max() % n;
    std::uint64_t x = rng();
    while (x >= limit) x = rng();
    return from[static_cast<std::size_t>(x % n)];
  };
  struct Spread {
    std::vector<Eigen::Vector2d> direction, point;
  };
  std::array<Spread, 2> spread;  // tc, st
  std::array<std::vector<double>, 4> extremeAngles;
  const std::array<const AxisEstimate*, 2> estimate{&r.tc, &r.st};
  const std::array<Eigen::Vector3d, 2> reference{o.tcReference, o.stReference};
  // The resamples are drawn in replicate order from the one seeded generator; the replicates
  // are refitted on the cores (parallelFor) and collected in replicate order again, so the
  // numbers do not depend on the thread count.
  struct Replicate {
    bool usable = false;
    std::array<Eigen::Vector2d, 2> direction, point;
    std::array<std::optional<double>, 4> extremeAngle_deg;
  };
  const std::size_t perReplicate = flexion.size() + inversion.size();
  const auto replicateCount = static_cast<std::size_t>(o.circleBootstrap);
  std::vector<int> drawn;
  drawn.reserve(perReplicate * replicateCount);
  for (std::size_t b = 0; b < replicateCount; ++b) {
    for (std::size_t k = 0; k < flexion.size(); ++k) drawn.push_back(pick(flexion));
    for (std::size_t k = 0; k < inversion.size(); ++k) drawn.push_back(pick(inversion));
  }
  std::vector<Replicate> replicates(replicateCount);
  detail::parallelFor(o.circleBootstrap, [&](int b) {
    std::vector<LabelledPose> sample;
    sample.reserve(perReplicate);
    const std::size_t first = static_cast<std::size_t>(b) * perReplicate;
    for (std::size_t k = 0; k < perReplicate; ++k)
      sample.push_back(poses[static_cast<std::size_t>(drawn[first + k])]);
    const std::optional<TwoAxisModel> m = circleModel(sample, o, neutral);
    if (!m) return;
    const std::array<AxisEstimate, 2> axes{describeAxis(m->tc, o.tcReference),
                                           describeAxis(m->st, o.stReference)};
    if (!axes[0].sagittalPointValid || !axes[1].sagittalPointValid) return;
    Replicate& rep = replicates[static_cast<std::size_t>(b)];
    rep.usable = true;
    for (int k = 0; k < 2; ++k) {
      const Eigen::Vector3d w = estimate[std::size_t(k)]->line.direction;
      const auto [t1, t2] = geometry::tangentBasis(w);
      const Eigen::Vector3d v =
          oriented(axes[std::size_t(k)].line.direction, reference[std::size_t(k)]);
      rep.direction[std::size_t(k)] =
          Eigen::Vector2d(std::atan2(v.dot(t1), v.dot(w)), std::atan2(v.dot(t2), v.dot(w)));
      const Eigen::Vector3d p = axes[std::size_t(k)].line.point_mm;
      rep.point[std::size_t(k)] = Eigen::Vector2d(p.x(), p.z());
    }
    for (int k = 0; k < 4; ++k) {
      const int e = extremes[std::size_t(k)];
      if (e < 0) continue;
      const Eigen::Vector2d start = r.angles_deg[static_cast<std::size_t>(e)];
      if (auto ik = inverseKinematics(*m, poses[static_cast<std::size_t>(e)].points, start))
        rep.extremeAngle_deg[std::size_t(k)] = k < 2 ? ik->theta1_deg : ik->theta2_deg;
    }
  });
  for (const Replicate& rep : replicates) {
    if (!rep.usable) continue;
    for (std::size_t k = 0; k < 2; ++k) {
      spread[k].direction.push_back(rep.direction[k]);
      spread[k].point.push_back(rep.point[k]);
    }
    for (std::size_t k = 0; k < 4; ++k)
      if (rep.extremeAngle_deg[k]) extremeAngles[k].push_back(*rep.extremeAngle_deg[k]);
  }
  if (static_cast<int>(spread[0].direction.size()) < kMinBootstrap) return false;
  auto covariance = [](const std::vector<Eigen::Vector2d>& v) {
    Eigen::Vector2d mean = Eigen::Vector2d::Zero();
    for (const auto& x : v) mean += x;
    mean /= static_cast<double>(v.size());
    Eigen::Matrix2d c = Eigen::Matrix2d::Zero();
    for (const auto& x : v) c += (x - mean) * (x - mean).transpose();
    return Eigen::Matrix2d(c / static_cast<double>(v.size() - 1));
  };
  std::array<AxisEstimate*, 2> axes{&r.tc, &r.st};
  for (int k = 0; k < 2; ++k) {
    AxisEstimate& a = *axes[std::size_t(k)];
    a.directionCovariance_rad2 = covariance(spread[std::size_t(k)].direction);
    const auto [t1, t2] = geometry::tangentBasis(a.line.direction);
    a.directionTangentBasis << t1, t2;
    a.pointCovariance_mm2 = covariance(spread[std::size_t(k)].point);
    a.directionCi95_deg = radToDeg(radius95(a.directionCovariance_rad2));
    a.pointCi95_mm = radius95(a.pointCovariance_mm2);
  }
  std::array<RomValue*, 4> rom{&r.rom.dorsiflexion, &r.rom.plantarflexion, &r.rom.inversion,
                               &r.rom.eversion};
  for (int k = 0; k < 4; ++k) {
    const auto& v = extremeAngles[std::size_t(k)];
    if (extremes[std::size_t(k)] < 0) {
      rom[std::size_t(k)]->ci95_deg = 0.0;  // neutral: θ = 0 by definition
      continue;
    }
    if (static_cast<int>(v.size()) < kMinBootstrap) continue;
    double mean = 0.0, sq = 0.0;
    for (double x : v) mean += x;
    mean /= static_cast<double>(v.size());
    for (double x : v) sq += (x - mean) * (x - mean);
    rom[std::size_t(k)]->ci95_deg = 1.96 * std::sqrt(sq / static_cast<double>(v.size() - 1));
  }
  return true;
}

FitResult fitCircles(const std::vector<LabelledPose>& poses, const FitOptions& o) {
  FitResult r;
  r.method = FitMethod::Circles;
  const kinematics::PlatformPoints neutral = meanNeutral(poses);
  const std::optional<TwoAxisModel> model = circleModel(poses, o, neutral);
  if (!model) {
    r.status = FitStatus::Failed;
    r.message = QStringLiteral("no circle could be fitted to the trajectories (points collinear?)");
    return r;
  }
  r.model = *model;
  double sum = 0.0;
  r.angles_deg.resize(poses.size());
  std::vector<double> norms(poses.size(), 0.0);  // 9-vector residual norms
  for (std::size_t i = 0; i < poses.size(); ++i) {
    if (poses[i].trial == Trial::Neutral) {
      r.angles_deg[i].setZero();
      const kinematics::PlatformPoints& p = poses[i].points;
      const double s = (p.A - neutral.A).squaredNorm() + (p.B - neutral.B).squaredNorm() +
                       (p.C - neutral.C).squaredNorm();
      sum += s;
      norms[i] = std::sqrt(s);
      continue;
    }
    const auto ik = inverseKinematics(r.model, poses[i].points);
    if (!ik) {
      r.status = FitStatus::Failed;
      r.message = QStringLiteral("inverse kinematics failed for sample %1").arg(i + 1);
      return r;
    }
    r.angles_deg[i] = Eigen::Vector2d(ik->theta1_deg, ik->theta2_deg);
    sum += 3.0 * ik->rms_mm * ik->rms_mm;
    norms[i] = std::sqrt(3.0) * ik->rms_mm;
  }
  r.rms_mm = std::sqrt(sum / (3.0 * static_cast<double>(poses.size())));
  r.sigma_mm = o.noise_mm.value_or(r.rms_mm / std::sqrt(3.0));
  r.tc = describeAxis(r.model.tc, o.tcReference);
  r.st = describeAxis(r.model.st, o.stReference);
  fillRanges(r, poses);
  const bool haveCi = o.circleBootstrap >= kMinBootstrap && bootstrapCircles(r, poses, o, neutral);
  detail::checkResiduals(r, poses, norms, 0.0, o);
  detail::decideIdentifiability(r, poses, neutral, o, haveCi);
  detail::withholdRom(r);
  for (AxisEstimate* a : {&r.tc, &r.st}) {
    if (a->failure == AxisFailure::NoConfidence)
      a->reason = axisFailureWord(a->failure) +
                  QStringLiteral(": the circle method gives no confidence interval");
  }
  r.solver.converged = true;
  r.solver.covarianceOk = haveCi;
  r.solver.termination = haveCi ? QStringLiteral("closed-form circle fits, %1 bootstrap replicates")
                                      .arg(o.circleBootstrap)
                                : QStringLiteral("closed-form circle fits");
  r.status = FitStatus::Ok;
  return r;
}

}  // namespace turmell::analysis::detail
