#include "turmell/analysis/AxisFit.h"

#include <Eigen/Dense>
#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <random>

#include "analysis/AnalysisLog.h"
#include "analysis/PoeSolver.h"
#include "turmell/geometry/Units.h"
#include "turmell/kinematics/Twist.h"

namespace turmell::analysis {

using geometry::degToRad;
using geometry::radToDeg;

QString fitMethodName(FitMethod method) {
  return method == FitMethod::Poe ? QStringLiteral("poe") : QStringLiteral("circles");
}

std::optional<FitMethod> parseFitMethod(const QString& name) {
  if (name == QLatin1String("poe")) return FitMethod::Poe;
  if (name == QLatin1String("circles")) return FitMethod::Circles;
  return std::nullopt;
}

double radius95(const Eigen::Matrix2d& cov) {
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> eig(0.5 * (cov + cov.transpose()));
  const double l1 = std::max(eig.eigenvalues()(0), 0.0);
  const double l2 = std::max(eig.eigenvalues()(1), 0.0);
  if (!std::isfinite(l1) || !std::isfinite(l2)) return std::numeric_limits<double>::quiet_NaN();
  if (l2 <= 0.0) return 0.0;
  // With z ~ N(0, I) in polar form (ρ, φ), ρ² ~ χ²₂ and φ uniform: P(|x| ≤ c) is the mean over φ
  // of 1 − exp(−c² / (2 q(φ))), q(φ) = λ1 cos²φ + λ2 sin²φ. Bisection on c.
  auto probability = [&](double c) {
    constexpr int kNodes = 256;
    double s = 0.0;
    for (int i = 0; i < kNodes; ++i) {
      const double phi = (i + 0.5) * geometry::kPi / kNodes;  // symmetric: half a turn
      const double q = l1 * std::pow(std::cos(phi), 2) + l2 * std::pow(std::sin(phi), 2);
      s += q > 0.0 ? 1.0 - std::exp(-c * c / (2.0 * q)) : 1.0;
    }
    return s / kNodes;
  };
  double lo = 0.0, hi = std::sqrt(5.991464547107979 * l2);  // the isotropic bound on the major
  while (probability(hi) < 0.95) hi *= 1.5;
  for (int i = 0; i < 60; ++i) {
    const double mid = 0.5 * (lo + hi);
    (probability(mid) < 0.95 ? lo : hi) = mid;
  }
  return hi;
}

std::optional<MalleolarEstimate> estimateFromMalleoli(const Eigen::Vector3d& MLP,
                                                      const Eigen::Vector3d& MMP,
                                                      const kinematics::Anthropometry& a) {
  MalleolarEstimate e;
  e.M1 = MLP - Eigen::Vector3d(a.L_mm, 0.0, a.K_mm);   // eq. 42
  e.M2 = MMP - Eigen::Vector3d(-a.P_mm, 0.0, a.O_mm);  // eq. 43
  if ((e.M2 - e.M1).norm() <= 0.0) return std::nullopt;
  e.omega1 = (e.M2 - e.M1).normalized();  // eq. 44
  const auto r1 =
      geometry::Line{e.M1, e.omega1}.intersectPlane(Eigen::Vector3d::UnitY(), 0.0, 1e-6);
  if (!r1) return std::nullopt;
  e.r1 = *r1;
  e.r2 = e.r1 + std::sqrt(2.0) / 2.0 * Eigen::Vector3d(a.Q_mm, 0.0, a.Q_mm);  // eq. 45
  return e;
}

std::optional<ScrewAxis> screwAxis(const Eigen::Isometry3d& T) {
  const Eigen::AngleAxisd aa(T.linear());
  if (!(aa.angle() > degToRad(0.5))) return std::nullopt;
  const Eigen::Vector3d w = aa.axis().normalized();
  const Eigen::Vector3d t = T.translation();
  // A point q of the axis solves (I − R) q = t − (w·t) w; restricted to q ⊥ w it is unique.
  const Eigen::Matrix3d A = Eigen::Matrix3d::Identity() - T.linear();
  Eigen::Matrix<double, 4, 3> M;
  M.topRows<3>() = A;
  M.row(3) = w.transpose();
  Eigen::Vector4d b;
  b << t - w * w.dot(t), 0.0;
  const Eigen::Vector3d q = M.colPivHouseholderQr().solve(b);
  return ScrewAxis{geometry::Line{q, w}, aa.angle()};
}

namespace {

constexpr int kCovarianceSamplesPerExtreme = 1;

Eigen::Vector3d oriented(const Eigen::Vector3d& w, const Eigen::Vector3d& reference) {
  return w.dot(reference) < 0.0 ? -w : w;
}

kinematics::PlatformPoints meanNeutral(const std::vector<LabelledPose>& poses) {
  kinematics::PlatformPoints m;
  int n = 0;
  for (const LabelledPose& p : poses) {
    if (p.trial != Trial::Neutral) continue;
    m.A += p.points.A;
    m.B += p.points.B;
    m.C += p.points.C;
    ++n;
  }
  m.A /= n;
  m.B /= n;
  m.C /= n;
  m.PM = (m.A + m.B + m.C) / 3.0;
  return m;
}

// The axis of one trial from the screw axes of every sample's motion relative to neutral:
// angle-weighted mean direction and median sagittal point. Good when one joint dominates.
std::optional<geometry::Line> screwEstimate(const std::vector<LabelledPose>& poses, Trial trial,
                                            const kinematics::PlatformPoints& neutral,
                                            const Eigen::Vector3d& reference) {
  std::vector<ScrewAxis> axes;
  double maxAngle = 0.0;
  for (const LabelledPose& p : poses) {
    if (p.trial != trial) continue;
    if (auto s = screwAxis(registerPoints(neutral, p.points))) {
      s->axis.direction = oriented(s->axis.direction, reference);
      maxAngle = std::max(maxAngle, s->angle_rad);
      axes.push_back(*s);
    }
  }
  if (axes.empty()) return std::nullopt;
  Eigen::Vector3d w = Eigen::Vector3d::Zero();
  std::vector<Eigen::Vector3d> points;
  for (const ScrewAxis& s : axes) {
    if (s.angle_rad < 0.3 * maxAngle) continue;  // short motions give noisy screw axes
    w += s.angle_rad * s.axis.direction;
    points.push_back(s.axis.point_mm);
  }
  w.normalize();
  // The median of the points closest to the origin, then the line through it along w.
  const geometry::Line line{componentwiseMedian(points), w};
  if (auto p = line.intersectPlane(Eigen::Vector3d::UnitY(), 0.0, 1e-3))
    return geometry::Line{*p, w};
  return line;
}

std::optional<TwoAxisModel> circleModel(const std::vector<LabelledPose>& poses, const FitOptions& o,
                                        const kinematics::PlatformPoints& neutral) {
  auto estimate = [&](Trial trial, const Eigen::Vector3d& reference) {
    std::array<std::vector<Eigen::Vector3d>, 4> paths;
    for (const LabelledPose& p : poses) {
      if (p.trial != trial) continue;
      paths[0].push_back(p.points.A);
      paths[1].push_back(p.points.B);
      paths[2].push_back(p.points.C);
      paths[3].push_back(p.points.PM);
    }
    return estimateAxisFromCircles(paths, o.circleMethod, reference);
  };
  const CircleAxisEstimate tc = estimate(Trial::Flexion, o.tcReference);
  const CircleAxisEstimate st = estimate(Trial::Inversion, o.stReference);
  if (!tc.axis || !st.axis) return std::nullopt;
  TwoAxisModel m;
  m.tc = tc.axis->axis;
  m.st = st.axis->axis;
  m.neutral = neutral;
  return m;
}

// A small rotation of `w` by a random angle of up to maxAngle_rad, and a point shift.
geometry::Line perturbed(const geometry::Line& line, std::mt19937_64& rng, double angle_rad,
                         double shift_mm) {
  auto uniform = [&] { return static_cast<double>(rng() >> 11) * (1.0 / 9007199254740992.0); };
  Eigen::Vector3d axis(uniform() - 0.5, uniform() - 0.5, uniform() - 0.5);
  axis = (axis - line.direction * line.direction.dot(axis)).normalized();
  const Eigen::Vector3d w =
      kinematics::rotationAboutAxis(axis, angle_rad * (0.5 + 0.5 * uniform())) * line.direction;
  const Eigen::Vector3d d(uniform() - 0.5, uniform() - 0.5, uniform() - 0.5);
  return geometry::Line{line.point_mm + 2.0 * shift_mm * d, w.normalized()};
}

AxisEstimate describeAxis(const geometry::Line& line, const Eigen::Vector3d& reference) {
  AxisEstimate a;
  a.line.direction = oriented(line.direction.normalized(), reference);
  a.line.point_mm = line.point_mm;
  if (auto p = geometry::Line{line.point_mm, a.line.direction}.intersectPlane(
          Eigen::Vector3d::UnitY(), 0.0, std::sin(degToRad(1.0)))) {
    a.line.point_mm = *p;
  } else {
    a.line.point_mm = a.line.closestPointTo(Eigen::Vector3d::Zero());
    a.sagittalPointValid = false;
  }
  a.plucker = a.line.plucker();
  return a;
}

void decideIdentifiable(AxisEstimate& a, const FitOptions& o, bool haveCi) {
  a.identifiable = false;
  if (a.range_deg < o.minRange_deg) {
    a.reason = QStringLiteral("the motion about the axis spans only %1° (at least %2° needed)")
                   .arg(a.range_deg, 0, 'f', 1)
                   .arg(o.minRange_deg);
    return;
  }
  if (!a.sagittalPointValid) {
    a.reason = QStringLiteral("the axis is nearly parallel to the sagittal plane y = 0");
    return;
  }
  if (!haveCi) {
    a.reason = QStringLiteral("no confidence available: the data do not determine the axis");
    return;
  }
  if (!(a.directionCi95_deg <= o.maxDirectionCi95_deg) || !(a.pointCi95_mm <= o.maxPointCi95_mm)) {
    a.reason = QStringLiteral("95 % confidence ±%1° / ±%2 mm exceeds the limits ±%3° / ±%4 mm")
                   .arg(a.directionCi95_deg, 0, 'f', 1)
                   .arg(a.pointCi95_mm, 0, 'f', 1)
                   .arg(o.maxDirectionCi95_deg)
                   .arg(o.maxPointCi95_mm);
    return;
  }
  a.identifiable = true;
  a.reason.clear();
}

void fillRanges(FitResult& r, const std::vector<LabelledPose>& poses) {
  double lo1 = 0.0, hi1 = 0.0, lo2 = 0.0, hi2 = 0.0;
  for (std::size_t i = 0; i < poses.size(); ++i) {
    lo1 = std::min(lo1, r.angles_deg[i].x());
    hi1 = std::max(hi1, r.angles_deg[i].x());
    lo2 = std::min(lo2, r.angles_deg[i].y());
    hi2 = std::max(hi2, r.angles_deg[i].y());
  }
  r.tc.range_deg = hi1 - lo1;
  r.st.range_deg = hi2 - lo2;
  r.rom.dorsiflexion.value_deg = hi1;
  r.rom.plantarflexion.value_deg = -lo1;
  r.rom.inversion.value_deg = hi2;
  r.rom.eversion.value_deg = -lo2;
}

// Indices of the samples holding max θ1, min θ1, max θ2, min θ2 (−1 when the extreme is 0, at
// neutral).
std::array<int, 4> extremeSamples(const std::vector<Eigen::Vector2d>& angles_deg) {
  std::array<int, 4> idx{-1, -1, -1, -1};
  std::array<double, 4> best{0.0, 0.0, 0.0, 0.0};
  for (std::size_t i = 0; i < angles_deg.size(); ++i) {
    const double v[4] = {angles_deg[i].x(), -angles_deg[i].x(), angles_deg[i].y(),
                         -angles_deg[i].y()};
    for (int k = 0; k < 4; ++k) {
      if (v[k] > best[k]) {
        best[k] = v[k];
        idx[k] = static_cast<int>(i);
      }
    }
  }
  return idx;
}

// Even subsample of at most `count` of the given indices, keeping the first and the last.
std::vector<int> evenSubsample(const std::vector<int>& all, int count) {
  if (static_cast<int>(all.size()) <= count) return all;
  std::vector<int> out;
  for (int k = 0; k < count; ++k) {
    const auto i = static_cast<std::size_t>(
        std::llround(static_cast<double>(k) * (all.size() - 1) / (count - 1)));
    out.push_back(all[i]);
  }
  return out;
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
  for (std::size_t i = 0; i < poses.size(); ++i) {
    if (poses[i].trial == Trial::Neutral) {
      r.angles_deg[i].setZero();
      const kinematics::PlatformPoints& p = poses[i].points;
      sum += (p.A - neutral.A).squaredNorm() + (p.B - neutral.B).squaredNorm() +
             (p.C - neutral.C).squaredNorm();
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
  }
  r.rms_mm = std::sqrt(sum / (3.0 * static_cast<double>(poses.size())));
  r.sigma_mm = o.noise_mm.value_or(r.rms_mm / std::sqrt(3.0));
  r.tc = describeAxis(r.model.tc, o.tcReference);
  r.st = describeAxis(r.model.st, o.stReference);
  fillRanges(r, poses);
  for (AxisEstimate* a : {&r.tc, &r.st}) decideIdentifiable(*a, o, false);
  for (AxisEstimate* a : {&r.tc, &r.st}) {
    if (a->identifiable) continue;
    if (a->range_deg >= o.minRange_deg && a->sagittalPointValid)
      a->reason = QStringLiteral("the circle method gives no confidence interval");
  }
  r.solver.converged = true;
  r.solver.termination = QStringLiteral("closed-form circle fits");
  r.status = FitStatus::Ok;
  return r;
}

}  // namespace

FitResult fitAnkleAxes(const std::vector<LabelledPose>& poses, const FitOptions& o) {
  FitResult result;
  result.method = o.method;
  const std::array<int, 3> counts = countByTrial(poses);
  for (Trial t : {Trial::Neutral, Trial::Flexion, Trial::Inversion}) {
    if (counts[static_cast<int>(t)] < minimumSamples(t)) {
      result.status = FitStatus::NotEnoughData;
      result.message = QStringLiteral("trial \"%1\" has %2 samples, at least %3 needed")
                           .arg(trialName(t))
                           .arg(counts[static_cast<int>(t)])
                           .arg(minimumSamples(t));
      return result;
    }
  }
  auto report = [&](double fraction, const QString& stage) {
    return !o.progress || o.progress(fraction, stage);
  };
  auto cancelled = [&] {
    result.status = FitStatus::Cancelled;
    result.message = QStringLiteral("cancelled");
    return result;
  };
  if (!report(0.0, QStringLiteral("initial estimates"))) return cancelled();
  if (o.method == FitMethod::Circles) {
    FitResult r = fitCircles(poses, o);
    report(1.0, QStringLiteral("done"));
    return r;
  }

  const kinematics::PlatformPoints neutral = meanNeutral(poses);
  std::vector<TwoAxisModel> starts;
  {
    const auto tc = screwEstimate(poses, Trial::Flexion, neutral, o.tcReference);
    const auto st = screwEstimate(poses, Trial::Inversion, neutral, o.stReference);
    if (tc && st) starts.push_back(TwoAxisModel{*tc, *st, neutral});
    if (auto c = circleModel(poses, o, neutral)) starts.push_back(*c);
  }
  if (starts.empty()) {
    result.status = FitStatus::Failed;
    result.message = QStringLiteral("no initial estimate: the trials show no rotation");
    return result;
  }
  std::mt19937_64 rng(o.seed);
  const TwoAxisModel base = starts.front();
  while (static_cast<int>(starts.size()) < std::max(o.starts, 1)) {
    TwoAxisModel m = base;
    m.tc = perturbed(base.tc, rng, degToRad(15.0), 10.0);
    m.st = perturbed(base.st, rng, degToRad(15.0), 10.0);
    starts.push_back(m);
  }
  starts.resize(static_cast<std::size_t>(std::max(o.starts, 1)));

  std::vector<int> neutralIdx, movingIdx;
  for (std::size_t i = 0; i < poses.size(); ++i)
    (poses[i].trial == Trial::Neutral ? neutralIdx : movingIdx).push_back(static_cast<int>(i));
  std::vector<int> subsample = evenSubsample(neutralIdx, std::max(o.multiStartSamples / 8, 1));
  for (int i : evenSubsample(movingIdx, o.multiStartSamples)) subsample.push_back(i);
  const bool subsampled = subsample.size() < poses.size();

  auto initialAngles = [&](const TwoAxisModel& m, const std::vector<int>& idx) {
    std::vector<Eigen::Vector2d> a(idx.size(), Eigen::Vector2d::Zero());
    for (std::size_t k = 0; k < idx.size(); ++k) {
      const LabelledPose& p = poses[static_cast<std::size_t>(idx[k])];
      if (p.trial == Trial::Neutral) continue;
      if (auto ik = inverseKinematics(m, p.points))
        a[k] = Eigen::Vector2d(degToRad(ik->theta1_deg), degToRad(ik->theta2_deg));
    }
    return a;
  };

  const double total = static_cast<double>(starts.size()) + (subsampled ? 2.0 : 1.0);
  double done = 0.0;
  bool wasCancelled = false;
  auto keepGoing = [&] {
    if (!report(done / total, QStringLiteral("fitting"))) wasCancelled = true;
    return !wasCancelled;
  };

  detail::PoeSolveInput input;
  input.poses = &poses;
  input.robustLoss = o.robustLoss;
  input.robustScale_mm = o.robustScale_mm;
  input.maxIterations = o.maxIterations;
  input.keepGoing = keepGoing;

  int bestStart = -1;
  detail::PoeSolveOutput best;
  for (std::size_t s = 0; s < starts.size(); ++s) {
    input.indices = subsample;
    input.start = starts[s];
    input.startAngles_rad = initialAngles(starts[s], subsample);
    input.computeCovariance = false;
    detail::PoeSolveOutput out = detail::solvePoe(input);
    done += 1.0;
    if (wasCancelled) return cancelled();
    qCDebug(lcAnalysis) << "start" << s << "cost" << out.finalCost << "usable" << out.usable;
    if (out.usable && (bestStart < 0 || out.finalCost < best.finalCost * (1.0 - 1e-9))) {
      best = std::move(out);
      bestStart = static_cast<int>(s);
    }
  }
  if (bestStart < 0) {
    result.status = FitStatus::Failed;
    result.message = QStringLiteral("the PoE fit did not produce a usable solution");
    return result;
  }

  // Final solve on every sample from the best start, with the covariance.
  std::vector<int> all(poses.size());
  for (std::size_t i = 0; i < poses.size(); ++i) all[i] = static_cast<int>(i);
  input.indices = all;
  input.start = best.model;
  if (subsampled) {
    input.startAngles_rad = initialAngles(best.model, all);
  } else {
    input.startAngles_rad.assign(poses.size(), Eigen::Vector2d::Zero());
    for (std::size_t k = 0; k < subsample.size(); ++k)
      input.startAngles_rad[static_cast<std::size_t>(subsample[k])] = best.angles_rad[k];
  }
  // The extremes of θ are known only after the solve; take them from the start, which is the
  // converged subsample solution (or close to it), and check below.
  std::vector<Eigen::Vector2d> startDeg(poses.size());
  for (std::size_t i = 0; i < poses.size(); ++i)
    startDeg[i] = input.startAngles_rad[i] * (180.0 / geometry::kPi);
  const std::array<int, 4> extremes = extremeSamples(startDeg);
  input.covarianceAngles.clear();
  for (int e : extremes) {
    const bool seen = std::find(input.covarianceAngles.begin(), input.covarianceAngles.end(), e) !=
                      input.covarianceAngles.end();
    if (e >= 0 && !seen && poses[static_cast<std::size_t>(e)].trial != Trial::Neutral)
      input.covarianceAngles.push_back(e);
  }
  input.computeCovariance = o.computeCovariance;
  detail::PoeSolveOutput fin = detail::solvePoe(input);
  done += subsampled ? 2.0 : 1.0;
  if (wasCancelled) return cancelled();
  if (!fin.usable) {
    result.status = FitStatus::Failed;
    result.message = QStringLiteral("the final PoE solve failed: %1").arg(fin.termination);
    return result;
  }

  // Orient the directions; θ changes sign with its axis.
  result.model = fin.model;
  const double s1 = fin.model.tc.direction.dot(o.tcReference) < 0.0 ? -1.0 : 1.0;
  const double s2 = fin.model.st.direction.dot(o.stReference) < 0.0 ? -1.0 : 1.0;
  result.model.tc.direction *= s1;
  result.model.st.direction *= s2;
  result.angles_deg.resize(poses.size());
  for (std::size_t i = 0; i < poses.size(); ++i) {
    result.angles_deg[i] = Eigen::Vector2d(
        std::remainder(s1 * fin.angles_rad[i].x(), 2.0 * geometry::kPi) * 180.0 / geometry::kPi,
        std::remainder(s2 * fin.angles_rad[i].y(), 2.0 * geometry::kPi) * 180.0 / geometry::kPi);
  }

  result.rms_mm = std::sqrt(fin.sumSquares / (3.0 * static_cast<double>(poses.size())));
  const int dof = std::max(fin.residualCount - fin.tangentParameterCount, 1);
  const double variance =
      o.noise_mm ? (*o.noise_mm) * (*o.noise_mm) : 2.0 * fin.finalCost / static_cast<double>(dof);
  result.sigma_mm = std::sqrt(variance);

  result.tc = describeAxis(result.model.tc, o.tcReference);
  result.st = describeAxis(result.model.st, o.stReference);
  fillRanges(result, poses);
  const bool haveCi = fin.covarianceOk;
  if (haveCi) {
    result.tc.directionCovariance_rad2 = variance * fin.tcDirectionCov;
    result.st.directionCovariance_rad2 = variance * fin.stDirectionCov;
    result.tc.pointCovariance_mm2 = variance * fin.tcPointCov;
    result.st.pointCovariance_mm2 = variance * fin.stPointCov;
    for (AxisEstimate* a : {&result.tc, &result.st}) {
      a->directionCi95_deg = radToDeg(radius95(a->directionCovariance_rad2));
      a->pointCi95_mm = radius95(a->pointCovariance_mm2);
    }
    // ROM: 95 % half-width of the angle at each extreme (1.96 σ of that sample's θ).
    const std::array<int, 4> finalExtremes = extremeSamples(result.angles_deg);
    std::array<RomValue*, 4> rom{&result.rom.dorsiflexion, &result.rom.plantarflexion,
                                 &result.rom.inversion, &result.rom.eversion};
    for (int k = 0; k < 4; ++k) {
      const int e = finalExtremes[static_cast<std::size_t>(k)];
      const auto it = std::find(input.covarianceAngles.begin(), input.covarianceAngles.end(), e);
      if (e < 0) {
        rom[static_cast<std::size_t>(k)]->ci95_deg = 0.0;  // neutral: θ = 0 by definition
      } else if (it != input.covarianceAngles.end()) {
        const auto j = static_cast<std::size_t>(it - input.covarianceAngles.begin());
        const double var = variance * fin.angleCov_rad2[j](k / 2, k / 2);
        rom[static_cast<std::size_t>(k)]->ci95_deg = 1.96 * radToDeg(std::sqrt(var));
      }
    }
  }
  decideIdentifiable(result.tc, o, haveCi);
  decideIdentifiable(result.st, o, haveCi);

  result.solver.converged = fin.converged;
  result.solver.iterations = fin.iterations;
  result.solver.startsTried = static_cast<int>(starts.size());
  result.solver.bestStart = bestStart;
  result.solver.initialCost = fin.initialCost;
  result.solver.finalCost = fin.finalCost;
  result.solver.termination = fin.termination;
  result.solver.covarianceOk = fin.covarianceOk;
  result.status = FitStatus::Ok;
  report(1.0, QStringLiteral("done"));
  return result;
}

}  // namespace turmell::analysis
