#include "turmell/analysis/AxisFit.h"

#include <Eigen/Dense>
#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <random>

#include "analysis/AnalysisLog.h"
#include "analysis/Identifiability.h"
#include "analysis/ParallelFor.h"
#include "analysis/PoeBootstrap.h"
#include "analysis/PoeSolver.h"
#include "analysis/SerialCorrelation.h"
#include "turmell/analysis/AnatomicalAngles.h"
#include "turmell/geometry/TangentBasis.h"
#include "turmell/geometry/Units.h"
#include "turmell/kinematics/AnkleModel.h"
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

double radius95(const Eigen::Matrix2d& cov) { return radiusHolding(cov, 0.95); }

double radiusHolding(const Eigen::Matrix2d& cov, double probability_) {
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
  while (probability(hi) < probability_) hi *= 1.5;
  for (int i = 0; i < 60; ++i) {
    const double mid = 0.5 * (lo + hi);
    (probability(mid) < probability_ ? lo : hi) = mid;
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
  // eq. 45 with Listing 1's sign and angle (see the header).
  const double beta = degToRad(a.st_about_y_deg);
  e.r2 = e.r1 + a.Q_mm * Eigen::Vector3d(-std::cos(beta), 0.0, -std::sin(beta));
  // The anthropometric axes of Listing 1, and the rotation taking its TC line onto the
  // registered one (both directed as eq. 44, M2 − M1).
  const kinematics::AnkleModel model(a);
  const Eigen::Vector3d tcModel = (model.M2() - model.M1()).normalized();
  const Eigen::Vector3d stModel = (model.N1() - model.N2()).normalized();
  const Eigen::Quaterniond turn = Eigen::Quaterniond::FromTwoVectors(tcModel, e.omega1);
  e.omega2 = (turn * stModel).normalized();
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

// The samples asked for each extreme's covariance (see the final solve).
constexpr int kExtremeCandidates = 4;

// Indices of the `count` samples with the largest value of extreme k (0: θ1, 1: −θ1, 2: θ2,
// 3: −θ2), largest first, only those beyond neutral (value > 0).
std::vector<int> samplesNearExtreme(const std::vector<Eigen::Vector2d>& angles_deg, int k,
                                    int count) {
  auto value = [&](std::size_t i) {
    const Eigen::Vector2d& a = angles_deg[i];
    return k == 0 ? a.x() : k == 1 ? -a.x() : k == 2 ? a.y() : -a.y();
  };
  std::vector<int> idx;
  for (std::size_t i = 0; i < angles_deg.size(); ++i)
    if (value(i) > 0.0) idx.push_back(static_cast<int>(i));
  const auto n = static_cast<std::ptrdiff_t>(std::min<std::size_t>(idx.size(), count));
  std::partial_sort(idx.begin(), idx.begin() + n, idx.end(), [&](int a, int b) {
    return value(static_cast<std::size_t>(a)) > value(static_cast<std::size_t>(b));
  });
  idx.resize(static_cast<std::size_t>(n));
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

// The PoE fit after the checks of fitAnkleAxes: the multi-start, the final solve with its
// covariance, the rule and, where the linearisation is doubtful, the bootstrap. With `prior`
// every solve is a MAP solve (the bootstrap, which refits without it, is then not used), and
// `extraStarts` are tried besides the usual ones.
FitResult fitPoe(const std::vector<LabelledPose>& poses, const FitOptions& o,
                 const detail::AnglePriorTerms* prior,
                 const std::vector<TwoAxisModel>& extraStarts) {
  FitResult result;
  result.method = o.method;
  auto report = [&](double fraction, const QString& stage) {
    return !o.progress || o.progress(fraction, stage);
  };
  auto cancelled = [&] {
    result.status = FitStatus::Cancelled;
    result.message = QStringLiteral("cancelled");
    return result;
  };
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
  if (o.registration) {
    geometry::Line tc{o.registration->r1, o.registration->omega1.normalized()};
    geometry::Line st{o.registration->r2, o.registration->omega2.normalized()};
    starts.push_back(TwoAxisModel{tc, st, neutral});
  }
  for (const TwoAxisModel& m : extraStarts) starts.push_back(m);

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
  if (prior) input.prior = *prior;

  int bestStart = -1;
  std::vector<detail::PoeSolveOutput> solved(starts.size());
  for (std::size_t s = 0; s < starts.size(); ++s) {
    input.indices = subsample;
    input.start = starts[s];
    input.startAngles_rad = initialAngles(starts[s], subsample);
    input.computeCovariance = false;
    solved[s] = detail::solvePoe(input);
    const detail::PoeSolveOutput& out = solved[s];
    done += 1.0;
    if (wasCancelled) return cancelled();
    qCDebug(lcAnalysis) << "start" << s << "cost" << out.finalCost << "usable" << out.usable;
    if (out.usable &&
        (bestStart < 0 ||
         out.finalCost < solved[static_cast<std::size_t>(bestStart)].finalCost * (1.0 - 1e-9)))
      bestStart = static_cast<int>(s);
  }
  if (bestStart < 0) {
    result.status = FitStatus::Failed;
    result.message = QStringLiteral("the PoE fit did not produce a usable solution");
    return result;
  }
  const detail::PoeSolveOutput best = solved[static_cast<std::size_t>(bestStart)];

  // Two explanations: another start's optimum that moves an axis by more than
  // ambiguityAngle_deg while its likelihood ratio to the best, 2 Δcost / σ̂², stays below
  // ambiguityChi2 (σ̂² from the best start's cost on the same subsample).
  {
    const double subVariance =
        2.0 * best.finalCost /
        static_cast<double>(std::max(best.residualCount - best.tangentParameterCount, 1));
    auto angle = [](const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
      return radToDeg(std::acos(std::min(std::abs(a.normalized().dot(b.normalized())), 1.0)));
    };
    for (std::size_t s = 0; s < solved.size(); ++s) {
      const detail::PoeSolveOutput& out = solved[s];
      if (!out.usable || static_cast<int>(s) == bestStart || !(subVariance > 0.0)) continue;
      const double tcMoved = angle(out.model.tc.direction, best.model.tc.direction);
      const double stMoved = angle(out.model.st.direction, best.model.st.direction);
      if (std::max(tcMoved, stMoved) <= o.ambiguityAngle_deg) continue;
      const double chi2 = 2.0 * (out.finalCost - best.finalCost) / subVariance;
      FitDiagnostics& d = result.diagnostics;
      if (chi2 < o.ambiguityChi2 && (!d.ambiguous || chi2 < d.alternativeChi2)) {
        d.ambiguous = true;
        d.alternativeChi2 = chi2;
        d.alternativeTcAngle_deg = tcMoved;
        d.alternativeStAngle_deg = stMoved;
      }
    }
  }

  // The robust loss's scale from the noise the best start's residuals show (AxisFit.h).
  double robustScale = 0.0;
  if (o.robustLoss) {
    std::vector<double> norms(poses.size(), std::numeric_limits<double>::quiet_NaN());
    for (std::size_t k = 0; k < subsample.size(); ++k)
      norms[static_cast<std::size_t>(subsample[k])] = best.residualNorms[k];
    const double sigma = detail::robustSigma(poses, norms);
    robustScale = std::isfinite(sigma) ? std::max(o.robustScale_mm, 6.0 * sigma) : o.robustScale_mm;
  }
  input.robustScale_mm = robustScale > 0.0 ? robustScale : o.robustScale_mm;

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
  // Near a peak several samples are within the noise of the extreme, and the final solve may
  // pick another of them than the start did: the covariance is asked for the few samples nearest
  // each extreme, not the one alone (one fit of the multi-visit demo stored its plantarflexion
  // without an interval that way).
  input.covarianceAngles.clear();
  for (int k = 0; k < 4; ++k) {
    for (int e : samplesNearExtreme(startDeg, k, kExtremeCandidates)) {
      const bool seen = std::find(input.covarianceAngles.begin(), input.covarianceAngles.end(),
                                  e) != input.covarianceAngles.end();
      if (!seen && poses[static_cast<std::size_t>(e)].trial != Trial::Neutral)
        input.covarianceAngles.push_back(e);
    }
  }
  const std::array<int, 4> extremes = extremeSamples(startDeg);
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

  result.offsets_mm = fin.offsets_mm;
  result.rms_mm = std::sqrt(fin.sumSquares / (3.0 * static_cast<double>(poses.size())));
  detail::checkResiduals(result, poses, fin.residualNorms, robustScale, o);
  // σ² from the residuals of the samples the loss keeps (all of them without it), over their
  // degrees of freedom.
  std::vector<bool> down(poses.size(), false);
  for (int i : result.diagnostics.downweighted) down[static_cast<std::size_t>(i)] = true;
  double variance = 0.0;
  if (o.noise_mm) {
    variance = (*o.noise_mm) * (*o.noise_mm);
  } else {
    double sum = 0.0, m = 0.0, n = 17.0 + 3.0 * static_cast<double>(fin.offsets_mm.size());
    for (std::size_t i = 0; i < poses.size(); ++i) {
      if (down[i]) continue;
      sum += fin.residualNorms[i] * fin.residualNorms[i];
      m += 9.0;
      n += poses[i].trial == Trial::Neutral ? 0.0 : 2.0;
    }
    variance = sum / std::max(m - n, 1.0);
  }
  result.sigma_mm = std::sqrt(variance);
  // Neighbouring samples' residuals are alike (the device's EWMA, slow misfit): the axes'
  // covariance is widened by the residuals' integrated autocorrelation time τ, measured per
  // trial in capture order (SerialCorrelation.h). A sample's own θ, and so the ROM's interval,
  // keeps σ²: its noise is that one sample's, smoothed or not.
  std::vector<detail::ResidualRun> runs;
  for (std::size_t i = 0; i < poses.size(); ++i) {
    if (i == 0 || poses[i].trial != poses[i - 1].trial) runs.emplace_back();
    runs.back().push_back(down[i] ? Eigen::Matrix<double, 9, 1>::Zero() : fin.residuals[i]);
  }
  const double tau =
      o.serialCorrelation.value_or(o.noise_mm ? 1.0 : detail::integratedAutocorrelationTime(runs));
  result.diagnostics.serialCorrelation = tau;
  const double axisVariance = variance * tau;

  result.tc = describeAxis(result.model.tc, o.tcReference);
  result.st = describeAxis(result.model.st, o.stReference);
  fillRanges(result, poses);
  const bool haveCi = fin.covarianceOk;
  if (haveCi) {
    result.tc.directionCovariance_rad2 = axisVariance * fin.tcDirectionCov;
    result.st.directionCovariance_rad2 = axisVariance * fin.stDirectionCov;
    result.tc.directionTangentBasis = s1 * fin.tcDirectionBasis;  // follows the orientation
    result.st.directionTangentBasis = s2 * fin.stDirectionBasis;
    result.tc.pointCovariance_mm2 = axisVariance * fin.tcPointCov;
    result.st.pointCovariance_mm2 = axisVariance * fin.stPointCov;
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
      // The final extreme beyond the candidates: the start's extreme of the same value stands in
      // for it (the same peak, its θ's variance the same to within the noise).
      const auto start = std::find(input.covarianceAngles.begin(), input.covarianceAngles.end(),
                                   extremes[static_cast<std::size_t>(k)]);
      const auto at = it != input.covarianceAngles.end() ? it : start;
      if (e < 0) {
        rom[static_cast<std::size_t>(k)]->ci95_deg = 0.0;  // neutral: θ = 0 by definition
      } else if (at != input.covarianceAngles.end()) {
        const auto j = static_cast<std::size_t>(at - input.covarianceAngles.begin());
        const double var = variance * fin.angleCov_rad2[j](k / 2, k / 2);
        rom[static_cast<std::size_t>(k)]->ci95_deg = 1.96 * radToDeg(std::sqrt(var));
      }
    }
  }
  detail::decideIdentifiability(result, poses, neutral, o, haveCi);

  // Where the linearisation is doubtful and an axis passed with the covariance's intervals, the
  // parametric bootstrap's radii (the larger of both), and the rule again.
  auto doubtful = [&](const AxisEstimate& a) {
    return a.identifiable &&
           (a.excitation_deg < o.bootstrapBelowExcitation_deg ||
            result.diagnostics.axisSeparation_deg < o.bootstrapBelowSeparation_deg);
  };
  if (haveCi && (doubtful(result.tc) || doubtful(result.st)) && o.bootstrapReplicates > 0 &&
      prior == nullptr) {
    if (!report(done / total, QStringLiteral("bootstrap"))) return cancelled();
    const auto spread =
        detail::bootstrapPoe(poses, fin, std::sqrt(variance), o.robustLoss, input.robustScale_mm,
                             o.bootstrapReplicates, o.seed, keepGoing);
    if (wasCancelled) return cancelled();
    if (spread) {
      // The replicates draw independent noise: their spread is widened by √τ as the
      // covariance is.
      auto widen = [tau](AxisEstimate& a, double direction_deg, double point_mm) {
        direction_deg *= std::sqrt(tau);
        point_mm *= std::sqrt(tau);
        if (direction_deg > a.directionCi95_deg || point_mm > a.pointCi95_mm)
          a.ciFromBootstrap = true;
        a.directionCi95_deg = std::max(a.directionCi95_deg, direction_deg);
        a.pointCi95_mm = std::max(a.pointCi95_mm, point_mm);
      };
      widen(result.tc, spread->tcDirection_deg, spread->tcPoint_mm);
      widen(result.st, spread->stDirection_deg, spread->stPoint_mm);
      result.solver.bootstrapReplicates = spread->replicates;
      detail::decideIdentifiability(result, poses, neutral, o, haveCi);
    }
  }
  detail::withholdRom(result);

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

// The prior's terms for the solver and what the result reports of them: means and SDs from the
// table, each SD times the spread scale, weighted by the data-only fit's σ so that the terms
// are in the units of the sample residuals.
std::pair<detail::AnglePriorTerms, PriorReport> priorTerms(const FitOptions& o, double sigma) {
  detail::AnglePriorTerms terms;
  PriorReport report;
  report.prior = o.prior;
  report.leftAnkle = o.priorLeftAnkle;
  report.spreadScale = o.priorSpreadScale;
  report.weight = 1.0 / (o.priorSpreadScale * o.priorSpreadScale);
  report.sigma_mm = sigma;
  terms.mirrorY = o.priorLeftAnkle;
  const auto table = anatomicalPriorAngles();
  for (std::size_t k = 0; k < table.size() && k < 4; ++k) {
    const PriorAngle& a = table[k];
    PriorReport::Angle out;
    out.key = QString::fromLatin1(a.key);
    out.mean_deg = a.mean_deg;
    terms.mean_rad[k] = degToRad(a.mean_deg);
    if (a.basis != SpreadBasis::None && std::isfinite(a.sd_deg) && a.sd_deg > 0.0) {
      out.sd_deg = a.sd_deg * o.priorSpreadScale;
      terms.weight[k] = sigma / degToRad(out.sd_deg);
    }
    report.angles.push_back(out);
  }
  return {terms, report};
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
  if (o.progress && !o.progress(0.0, QStringLiteral("initial estimates"))) {
    result.status = FitStatus::Cancelled;
    result.message = QStringLiteral("cancelled");
    return result;
  }
  if (o.method == FitMethod::Circles) {
    if (o.prior != FitPrior::None) {
      result.message = QStringLiteral("the anatomical prior needs the PoE method");
      return result;
    }
    FitResult r = fitCircles(poses, o);
    if (o.progress) o.progress(1.0, QStringLiteral("done"));
    return r;
  }
  if (o.prior == FitPrior::None) return fitPoe(poses, o, nullptr, {});
  if (!(o.priorSpreadScale > 0.0) || !std::isfinite(o.priorSpreadScale)) {
    result.message = QStringLiteral("the prior's spread scale must be a positive number");
    return result;
  }

  // MAP with the anatomical prior. The data-only fit first (half the progress): it is kept
  // beside the result, and its σ scales the prior's terms and fixes σ for the posterior's
  // intervals (the prior's weight is meant relative to that noise).
  auto half = [&](double from) {
    FitProgress p;
    if (o.progress)
      p = [&o, from](double f, const QString& stage) { return o.progress(from + 0.5 * f, stage); };
    return p;
  };
  FitOptions dataOptions = o;
  dataOptions.prior = FitPrior::None;
  dataOptions.progress = half(0.0);
  auto dataOnly = std::make_shared<FitResult>(fitPoe(poses, dataOptions, nullptr, {}));
  if (!dataOnly->ok()) return *dataOnly;
  const double sigma = o.noise_mm.value_or(dataOnly->sigma_mm);
  if (!(sigma > 0.0)) {
    result.status = FitStatus::Failed;
    result.message = QStringLiteral("the data-only fit gives no noise level to weigh the prior by");
    return result;
  }
  const auto [terms, priorReport] = priorTerms(o, sigma);

  // Starts besides the usual ones: the data-only optimum, and its axes with the ST direction at
  // the prior's mean (through the data-only ST point), which is where a collapsed data-only fit
  // cannot lead the solver.
  std::vector<TwoAxisModel> extra{dataOnly->model};
  {
    const auto table = anatomicalPriorAngles();
    Eigen::Vector3d w = stDirectionFromAngles(table[2].mean_deg, table[3].mean_deg);
    if (o.priorLeftAnkle) w.y() = -w.y();
    TwoAxisModel m = dataOnly->model;
    m.st.direction = oriented(w, o.stReference);
    extra.push_back(m);
  }
  FitOptions mapOptions = o;
  mapOptions.noise_mm = sigma;
  mapOptions.serialCorrelation =
      o.serialCorrelation.value_or(dataOnly->diagnostics.serialCorrelation);
  mapOptions.progress = half(0.5);
  FitResult map = fitPoe(poses, mapOptions, &terms, extra);
  if (!map.ok()) return map;
  // The prior may resolve what the data cannot tell apart (an axis refused because the other
  // collapsed onto it or lies too close), never what the data lack about the axis itself: an
  // axis the data-only fit refused for its own excitation, interval, sagittal point, ROM,
  // outliers or a second optimum stays refused with that reason. Measured: a prior one SD off
  // the truth made small-ROM subtalar axes "identifiable" more than 10° off (docs).
  for (auto [mapAxis, dataAxis] :
       {std::pair{&map.tc, &dataOnly->tc}, std::pair{&map.st, &dataOnly->st}}) {
    const AxisFailure f = dataAxis->failure;
    if (dataAxis->identifiable || f == AxisFailure::CollapsedOntoOtherAxis ||
        f == AxisFailure::NearParallel || !mapAxis->identifiable)
      continue;
    mapAxis->identifiable = false;
    mapAxis->failure = f;
    mapAxis->reason =
        dataAxis->reason + QStringLiteral(
                               " (the data alone; the anatomical prior does not make up for "
                               "what the data lack about an axis)");
  }
  detail::withholdRom(map);
  map.priorInformed = true;
  map.prior = priorReport;
  map.dataOnly = std::move(dataOnly);
  return map;
}

}  // namespace turmell::analysis
