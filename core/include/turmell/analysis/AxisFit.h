#pragma once

#include <Eigen/Core>
#include <QString>
#include <cstdint>
#include <functional>
#include <limits>
#include <memory>
#include <optional>
#include <utility>
#include <vector>

#include "turmell/analysis/AnatomicalPrior.h"
#include "turmell/analysis/CircleFit.h"
#include "turmell/analysis/Poses.h"
#include "turmell/analysis/TwoAxisModel.h"
#include "turmell/geometry/Line.h"

// Estimation of the talocrural (TC) and subtalar (ST) axes and the range of motion from labelled
// platform poses (paper §2.5.2, §3.4). Base frame of the input, mm and degrees.
//
// Sign conventions: ω1 (TC) is oriented into the hemisphere of FitOptions::tcReference, ω2 (ST)
// into that of stReference; θ follows by the right-hand rule. ROM: dorsiflexion = max θ1,
// plantarflexion = −min θ1, inversion = max θ2, eversion = −min θ2 (each at least 0).
namespace turmell::analysis {

enum class FitMethod {
  Poe,      // two-axis product-of-exponentials fit of all samples at once (default)
  Circles,  // TLS plane + circle per trajectory, TC from flexion and ST from inversion
};

QString fitMethodName(FitMethod method);  // "poe", "circles"
std::optional<FitMethod> parseFitMethod(const QString& name);

// Initial axis estimates from the malleoli (eqs. 42–45): M1 = MLP − [L, 0, K],
// M2 = MMP − [−P, 0, O], TC through them cut with y = 0 (r1, eq. 44), and the ST point
// r2 = r1 + Q[−cos β, 0, −sin β] with β = st_about_y_deg, as Listing 1 builds it (eq. 45 prints
// r1 + (√2/2)[Q, 0, Q]: β rounded to 45° and the sign of eq. 9's erratum, which would put the ST
// axis above the TC axis). The ST direction is the anthropometric one (Listing 1's x̂ rotated by
// st_about_y_deg, st_about_z_deg) turned by the rotation that takes the anthropometric TC
// direction onto the registered one, so a foot rotated in the device turns both axes. Offsets
// from the anthropometry, mm. No value if M1 = M2 or the line misses y = 0.
struct MalleolarEstimate {
  Eigen::Vector3d M1 = Eigen::Vector3d::Zero();
  Eigen::Vector3d M2 = Eigen::Vector3d::Zero();
  Eigen::Vector3d r1 = Eigen::Vector3d::Zero();
  Eigen::Vector3d r2 = Eigen::Vector3d::Zero();
  Eigen::Vector3d omega1 = Eigen::Vector3d::UnitY();  // (M2 − M1)/‖·‖ as eq. 44
  Eigen::Vector3d omega2 = Eigen::Vector3d::UnitX();  // unit ST direction, see above
};

// Called with the fraction done in [0, 1] and a short stage description; return false to
// cancel the fit.
using FitProgress = std::function<bool(double fraction, const QString& stage)>;

struct FitOptions {
  FitMethod method = FitMethod::Poe;
  CircleMethod circleMethod = CircleMethod::Geometric;  // for Circles and the initial estimate
  // Cauchy loss on each sample's 9-vector residual (the default: a few displaced samples must
  // not move the axes). Its scale is max(robustScale_mm, 6 σ̂), σ̂ the noise per coordinate
  // estimated robustly (median) from the best start's residuals: twice the typical residual
  // norm of a moving sample, so that at any noise level a sample is down-weighted (weight below
  // ½) only when its residual norm exceeds the scale. At 0.5 mm noise the scale is 3 mm.
  bool robustLoss = true;
  double robustScale_mm = 3.0;
  int starts = 4;               // multi-start: initial estimate, circles, seeded perturbations
  std::uint64_t seed = 20251;   // fixes the perturbed starts: fits are reproducible
  int multiStartSamples = 150;  // starts are compared on an even subsample of this size
  int maxIterations = 100;
  bool computeCovariance = true;
  // Circles: replicates of the seeded bootstrap behind its confidences (each trial's samples
  // resampled with replacement, every circle refitted); 0 leaves them NaN.
  int circleBootstrap = 100;
  // σ of each coordinate, when known. Empty: estimated from the residuals of the fit.
  std::optional<double> noise_mm;
  // The residuals' integrated autocorrelation time τ the axes' covariance is widened by
  // (FitDiagnostics::serialCorrelation), when known. Empty: measured from the residuals when σ
  // is, and 1 when noise_mm is given (a known σ is taken to be that of independent samples).
  std::optional<double> serialCorrelation;
  Eigen::Vector3d tcReference = Eigen::Vector3d::UnitY();
  Eigen::Vector3d stReference = Eigen::Vector3d::UnitX();
  // Identifiability rule: an axis is reported identifiable only if the motion about it spans at
  // least minRange_deg and its 95 % confidence is within both limits.
  double minRange_deg = 5.0;
  double maxDirectionCi95_deg = 10.0;
  double maxPointCi95_mm = 10.0;
  // ... and only if an error above maxDirectionError_deg is unlikely: the direction's cone
  // holding 1 − errorTailProbability of its Gaussian (the covariance, widened like the interval
  // where the bootstrap widened it) is within maxDirectionError_deg. A 95 % interval of 10° still
  // leaves a 1-in-20 chance of an error beyond 10°.
  double maxDirectionError_deg = 10.0;
  double errorTailProbability = 1e-4;
  // ... and only if the checks that the fit's own numbers cannot fool pass (see
  // docs/axis-estimation.md, "Identifiability rule"): the fitted axes at least
  // minAxisSeparation_deg apart (an axis within collapseSeparation_deg of the other, or whose
  // θ trades off against the other's, |corr(θ1, θ2)| above maxAngleCorrelation, has collapsed
  // onto it); its direction interval at most maxCiToSeparation of the separation; its ROM
  // within the physiological bounds; at most maxOutlierFraction of its trial down-weighted;
  // and no other optimum of the multi-start within the likelihood-ratio threshold
  // ambiguityChi2 that moves it by more than ambiguityAngle_deg.
  double minAxisSeparation_deg = 20.0;
  double collapseSeparation_deg = 5.0;
  double maxAngleCorrelation = 0.9;
  double maxCiToSeparation = 0.25;
  double maxOutlierFraction = 0.1;
  double ambiguityChi2 = 15.507;  // χ²(8) 95 %: the 8 axis parameters
  double ambiguityAngle_deg = 10.0;
  // Physiological bounds of the ROM: twice the AAOS normal values (20°, 50°, 35°, 15°; docs).
  double maxDorsiflexion_deg = 40.0;
  double maxPlantarflexion_deg = 100.0;
  double maxInversion_deg = 70.0;
  double maxEversion_deg = 30.0;
  // Intervals where the linearisation fails: when an axis passes the rule with the covariance's
  // intervals but its trial's model-free excitation is below bootstrapBelowExcitation_deg or
  // the axes are closer than bootstrapBelowSeparation_deg, a seeded parametric bootstrap of
  // bootstrapReplicates refits gives 95 % radii; each interval becomes the larger of the two
  // and the rule is applied again. 0: never.
  int bootstrapReplicates = 40;
  double bootstrapBelowExcitation_deg = 15.0;
  double bootstrapBelowSeparation_deg = 30.0;
  // Residual check: the fit is flagged when its RMS exceeds maxRms_mm (the device's noise,
  // docs/device.md) or heavyTailRatio times what the robust noise estimate predicts.
  double maxRms_mm = 4.1;
  double heavyTailRatio = 1.5;
  // An initial estimate from the anatomical registration (eqs. 42–45): TC through r1 along ω1,
  // ST through r2 along ω2. When given it is tried as a start in addition to the `starts`
  // above (which are unchanged by it), so a session with a registration is fitted from the
  // anatomy too and the fit stays deterministic.
  std::optional<MalleolarEstimate> registration;
  // Anatomical prior (PoE only; explicit and labelled, see AnatomicalPrior.h): Anatomical makes
  // the result a MAP fit with the population prior on the four axis angles, read in the base
  // frame in the right-ankle convention (mirrored y → −y when priorLeftAnkle), each published SD
  // multiplied by priorSpreadScale (the prior's weight is 1/priorSpreadScale²). The data-only
  // fit is done first and kept in FitResult::dataOnly; the prior never replaces it silently.
  FitPrior prior = FitPrior::None;
  bool priorLeftAnkle = false;
  double priorSpreadScale = 1.0;
  FitProgress progress;
};

// Why an axis is not identifiable; the word (axisFailureWord) leads its `reason`.
enum class AxisFailure {
  None,
  WeakExcitation,          // "weak_excitation": too little motion about it
  CollapsedOntoOtherAxis,  // "collapsed_onto_other_axis": fitted onto the other axis
  NearParallel,            // "near_parallel": the axes too close to be told apart
  ImplausibleRom,          // "implausible_rom": a ROM no ankle reaches
  Outliers,                // "outliers": too many samples off the model
  Ambiguous,               // "ambiguous": another optimum fits the data as well
  NoSagittalPoint,         // "no_sagittal_point": nearly parallel to y = 0
  NoConfidence,            // "no_confidence": the covariance could not be computed
  WideConfidence,          // "wide_confidence": the 95 % intervals exceed the limits
};
QString axisFailureWord(AxisFailure failure);  // "" for None

struct AxisEstimate {
  geometry::Line line;  // point: intersection with the sagittal plane y = 0; unit direction
  geometry::PluckerLine plucker;
  bool sagittalPointValid = true;  // false when the axis is (nearly) parallel to y = 0
  // 95 % confidence: half-angle of the cone around `direction` and radius of the disc in the
  // plane y = 0 around `point` that hold the true values with 95 % probability under the fitted
  // Gaussian. NaN when not computed.
  double directionCi95_deg = std::numeric_limits<double>::quiet_NaN();
  double pointCi95_mm = std::numeric_limits<double>::quiet_NaN();
  // Covariance of the direction (rad²) in the coordinates u of directionTangentBasis: the
  // direction is normalize(direction + B·u), B the two orthonormal columns ⟂ direction (base
  // frame), so B·Σ·Bᵀ is its 3 × 3 covariance in the base frame. NaN when not computed; the
  // bootstrap widening of directionCi95_deg is not in it.
  Eigen::Matrix2d directionCovariance_rad2 =
      Eigen::Matrix2d::Constant(std::numeric_limits<double>::quiet_NaN());
  Eigen::Matrix<double, 3, 2> directionTangentBasis =
      Eigen::Matrix<double, 3, 2>::Constant(std::numeric_limits<double>::quiet_NaN());
  Eigen::Matrix2d pointCovariance_mm2 =
      Eigen::Matrix2d::Constant(std::numeric_limits<double>::quiet_NaN());  // (x, z) of point
  double range_deg = 0.0;  // span of the angle about this axis over the samples
  // Model-free excitation: the range of its trial's rotations (Kabsch, from the mean neutral
  // pose, down-weighted samples left out) along the trial's principal rotation direction,
  // degrees; and that direction (unit, base frame; zero when the trial does not rotate).
  double excitation_deg = 0.0;
  Eigen::Vector3d trialDirection = Eigen::Vector3d::Zero();
  bool ciFromBootstrap = false;  // the intervals were widened by the parametric bootstrap
  bool identifiable = false;
  AxisFailure failure = AxisFailure::None;
  QString reason;  // "word: sentence" why not identifiable; empty when identifiable
};

// A ROM value is NaN (withheld, with its interval) when the axis it turns about is not
// identifiable: it is then not a result.
struct RomValue {
  double value_deg = 0.0;
  double ci95_deg = std::numeric_limits<double>::quiet_NaN();  // ± half-width
};

struct RomEstimate {
  RomValue dorsiflexion;
  RomValue plantarflexion;
  RomValue inversion;
  RomValue eversion;
};

enum class FitStatus { Ok, NotEnoughData, Failed, Cancelled };

struct SolverReport {
  bool converged = false;
  int iterations = 0;
  int startsTried = 0;
  int bestStart = -1;
  double initialCost = 0.0;  // ½ Σ r², mm², of the final solve
  double finalCost = 0.0;
  QString termination;  // the solver's own one-line report
  bool covarianceOk = false;
  int bootstrapReplicates = 0;  // parametric bootstrap refits behind the intervals; 0: none
};

// What the fit's residuals and the multi-start say about the whole fit.
struct FitDiagnostics {
  double axisSeparation_deg = 0.0;   // angle between the fitted axes (0–90°)
  double trialSeparation_deg = 0.0;  // between the trials' principal rotations (model-free)
  double angleCorrelation = 0.0;     // corr(θ1, θ2) over the moving samples
  double robustSigma_mm = 0.0;       // σ per coordinate from the median residual
  double robustScale_mm = 0.0;       // the Cauchy scale used; 0 without the robust loss
  // The residuals' integrated autocorrelation time τ ≥ 1 (PoE): the axes' covariance is σ² τ
  // (JᵀJ)⁻¹ because neighbouring samples are not independent; about 7 for the device's EWMA.
  double serialCorrelation = 1.0;
  std::vector<int> downweighted;        // input indices (0-based) of samples weighted below ½
  bool residualFlagged = false;         // RMS above the device's noise or heavy-tailed
  QString residualWarning;              // one line when flagged
  bool ambiguous = false;               // another optimum within the likelihood-ratio limit
  double alternativeChi2 = 0.0;         // 2 Δcost / σ̂² of the closest such optimum
  double alternativeTcAngle_deg = 0.0;  // how far its TC and ST axes are from the result's
  double alternativeStAngle_deg = 0.0;
};

// The prior a prior-informed fit used, per angle in the order of anatomicalPriorAngles().
struct PriorReport {
  FitPrior prior = FitPrior::None;
  bool leftAnkle = false;    // the right-ankle prior was mirrored y → −y
  double spreadScale = 1.0;  // each published SD multiplied by this
  double weight = 1.0;       // 1 / spreadScale²: the prior's weight relative to as published
  double sigma_mm = 0.0;     // the data-only fit's noise σ the prior's residuals are scaled by
  struct Angle {
    QString key;
    double mean_deg = 0.0;
    double sd_deg = std::numeric_limits<double>::quiet_NaN();  // after spreadScale; NaN: no term
  };
  std::vector<Angle> angles;
};

struct FitResult {
  FitStatus status = FitStatus::Failed;
  QString message;  // why the fit failed; empty on success
  FitMethod method = FitMethod::Poe;
  AxisEstimate tc;
  AxisEstimate st;  // at the neutral pose (θ1 = 0)
  TwoAxisModel model;
  RomEstimate rom;
  double rms_mm = 0.0;    // RMS 3D distance between observed and modelled vertices
  double sigma_mm = 0.0;  // noise σ per coordinate used for the confidences
  std::vector<Eigen::Vector2d> angles_deg;  // (θ1, θ2) of each input pose, in input order
  // The offset fitted for each LabelledPose::offsetGroup of the input (a slipped base's
  // translation, base frame, mm), by group, ascending; empty without such samples.
  std::vector<std::pair<int, Eigen::Vector3d>> offsets_mm;
  SolverReport solver;
  FitDiagnostics diagnostics;
  // Set when FitOptions::prior asked for a MAP fit: every number above is then prior-informed
  // (axes, intervals from the posterior, ROM, verdicts), `prior` says which prior with which
  // spreads, and `dataOnly` is the maximum-likelihood fit of the same data with its own verdicts.
  bool priorInformed = false;
  PriorReport prior;
  std::shared_ptr<const FitResult> dataOnly;

  bool ok() const { return status == FitStatus::Ok; }
};

// Estimates both axes. Needs the neutral trial and both movement trials (minimumSamples each);
// bad data give a result with status NotEnoughData or Failed and a message, never an exception.
FitResult fitAnkleAxes(const std::vector<LabelledPose>& poses, const FitOptions& options = {});

// The registration estimate described at MalleolarEstimate, from the marked malleoli (base
// frame, mm).
std::optional<MalleolarEstimate> estimateFromMalleoli(const Eigen::Vector3d& MLP,
                                                      const Eigen::Vector3d& MMP,
                                                      const kinematics::Anthropometry& a);

// The screw axis of the rigid motion T (rotation angle above ~0.5°): unit direction, the point
// of the axis closest to the origin, and the rotation angle (radians, ≥ 0). No value for a near
// pure translation.
struct ScrewAxis {
  geometry::Line axis;
  double angle_rad = 0.0;
};
std::optional<ScrewAxis> screwAxis(const Eigen::Isometry3d& T);

// Radius of the disc around the mean that holds 95 % of a 2D Gaussian with covariance `cov`
// (exact for anisotropic covariances, by quadrature of the radial distribution).
double radius95(const Eigen::Matrix2d& cov);
// The same for any probability in (0, 1).
double radiusHolding(const Eigen::Matrix2d& cov, double probability);

}  // namespace turmell::analysis
