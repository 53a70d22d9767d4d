#pragma once

#include <Eigen/Core>
#include <QDateTime>
#include <QMetaType>
#include <QPointF>
#include <QString>
#include <QVector>
#include <array>
#include <optional>
#include <vector>

// Plain data the views render. The views compute nothing: app/ fills these from the core objects
// (device profile, trilateration, fits, records) and hands them over. All points are in the
// device base frame, mm (wire exits in the plane z = 0, the platform below it, sagittal plane
// y = 0); angles in degrees.
namespace turmell::ui {

// One draw-wire: its exit on the base and the platform vertex it pulls.
struct WireState {
  QString id;                                              // "l1M1"
  Eigen::Vector3d exit_base_mm = Eigen::Vector3d::Zero();  // wire exit (anchor)
  Eigen::Vector3d end_base_mm = Eigen::Vector3d::Zero();   // where it meets the platform
  bool outOfRange = false;    // the measured length is outside the sensor's range
  bool highResidual = false;  // the pose does not explain this wire's length
  // The pose's length minus the measured one (the least-squares pose's residual), mm, and the
  // magnitude at which highResidual is set; the wire reddens as |residual| nears the limit.
  double residual_mm = 0.0;
  double residualLimit_mm = 2.0;
};

// A line to draw (an estimated axis): a point on it and a unit direction.
struct AxisLine {
  Eigen::Vector3d point_base_mm = Eigen::Vector3d::Zero();
  Eigen::Vector3d direction = Eigen::Vector3d::UnitX();
};

// Everything the live 3D platform view shows.
struct PlatformViewState {
  // The three modules on the base (A, B, C): their centres, for drawing the module blocks.
  std::array<Eigen::Vector3d, 3> moduleCentres_base_mm{
      Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero()};
  double baseRadius_mm = 230.0;  // radius of the drawn base plate
  std::vector<WireState> wires;  // seven
  // The platform triangle A, B, C and its centre PM; empty while no pose is known.
  std::optional<std::array<Eigen::Vector3d, 4>> platform_base_mm;
  // Recent positions of A, B, C and PM, oldest first.
  std::array<std::vector<Eigen::Vector3d>, 4> trails_base_mm;
  std::optional<Eigen::Vector3d> mmp_base_mm;  // most medial malleolus point
  std::optional<Eigen::Vector3d> mlp_base_mm;  // most lateral malleolus point
  bool showSagittalPlane = true;               // the plane y = 0
  std::optional<AxisLine> tcAxis;              // talocrural, once estimated
  std::optional<AxisLine> stAxis;              // subtalar, once estimated
};

enum class LinkKind { Disconnected, Device, Simulated, Replay };

// The device link as the status banner shows it.
struct LinkStatus {
  LinkKind kind = LinkKind::Disconnected;
  QString description;        // port name, replay file, "simulated device"
  double frameRate_hz = 0.0;  // frames per second actually received
  qint64 droppedFrames = 0;   // sequence gaps since connecting
  bool reconnecting = false;  // lost, trying to recover
};

enum class Side { Unknown, Left, Right };

// Who and what is being measured: always visible, because mistakes here harm patients.
struct SessionContext {
  QString patientName;  // empty: no patient selected
  QString patientIdentifier;
  Side side = Side::Unknown;
  QString examiner;
  // The calibration in use; empty when the device has none.
  std::optional<QDateTime> calibrationDate;
  QString calibrationDevice;  // serial of the device the calibration belongs to
  bool calibrationFromOtherDevice = false;
  // The session was measured on the simulated device: every view and export says SIMULATED.
  bool simulated = false;
};

// The kinds of trial of a guided capture.
enum class TrialKind { Neutral, Flexion, Inversion };

// One fault the IMUs found in a trial's wires or base (device/ImuCrossCheck.h).
enum class ImuFaultKind { WireSlack, WireSnag, BaseSlip, Disagreement };
struct ImuFaultView {
  ImuFaultKind kind = ImuFaultKind::Disagreement;
  QString sensor;       // the wire's id on the device (e.g. "l2M1"); empty when none is named
  double from_s = 0.0;  // the fault's longest run, seconds from the trial's start
  double to_s = 0.0;
  double size = 0.0;  // wire faults: the largest length error (mm); base slip: rotation (°)
};

// The IMU cross-check of a trial (the wires against the two IMUs, the base against the shank):
// while recording, on the samples so far; at the end, on the whole trial. The samples it leaves
// out are those device::excludedSamples names; the analysis of the stored trial applies the
// same rule.
struct ImuCheck {
  bool available = false;
  QString reason;  // why not checked (the core's one line), when not available
  int checkedSamples = 0;
  int excludedSamples = 0;  // left out of the analysis
  // Used with their pose solved again without the faulty wire (device/WireRepair.h): a named
  // slack or snag on a wire the six others can replace.
  int repairedSamples = 0;
  QString repairedWithout;  // that wire's id; empty when nothing is re-solved
  // Used turned back into the base's frame before it slipped, by the base gyro's rotation
  // (device/SlipReframe.h), the base's largest rotation.
  int reframedSamples = 0;
  double slipRotation_deg = 0.0;
  std::vector<ImuFaultView> faults;
  bool clean() const { return available && faults.empty(); }
};

// Per-trial quality shown before the physiotherapist accepts or redoes a trial. Limits come from
// the settings; a value beyond its limit is highlighted.
struct TrialQuality {
  TrialKind kind = TrialKind::Neutral;
  int samples = 0;
  int minSamples = 20;
  double rangeCovered_deg = 0.0;  // of the joint the trial moves (0 for neutral)
  double minRange_deg = 10.0;
  double residual_mm = 0.0;  // RMS pose residual over the trial
  double maxResidual_mm = 2.0;
  double otherJointMoved_deg = 0.0;  // rotation off the trial's main axis (the other joint)
  double maxOtherJoint_deg = 8.0;
  QString note;                 // anything the core wants to say (e.g. "3 frames dropped")
  std::optional<ImuCheck> imu;  // no value: the trial was not cross-checked
};

// One estimated axis as the results table shows it (base frame, mm).
struct AxisResult {
  Eigen::Vector3d direction = Eigen::Vector3d::UnitX();                       // unit
  Eigen::Vector3d sagittalPoint_mm = Eigen::Vector3d::Zero();                 // on y = 0
  Eigen::Matrix<double, 6, 1> plucker = Eigen::Matrix<double, 6, 1>::Zero();  // (ω : m), m in mm
  double directionCi95_deg = 0.0;
  double pointCi95_mm = 0.0;
  bool identifiable = true;
  QString reason;  // the fit's "word: sentence" when not identifiable
};

// Range of motion, degrees, with the 95 % half-width where known.
struct RomResult {
  double dorsiflexion_deg = 0.0;
  double plantarflexion_deg = 0.0;
  double inversion_deg = 0.0;
  double eversion_deg = 0.0;
  // ± half-widths in the order dorsiflexion, plantarflexion, inversion, eversion.
  std::array<std::optional<double>, 4> ci95_deg;
};

// One line of the clinical summary: a range-of-motion value (in the clinical sense of the
// ankle's side) or one of the four axis angles (right-ankle convention, left ankles mirrored),
// with its 95 % interval and the published value it is read against. Degrees.
struct ClinicalLine {
  QString key;                // "dorsiflexion_deg", …, "tc_about_x_deg", … (the CLI's keys)
  QString name;               // in the user's language
  bool rangeOfMotion = true;  // else an axis angle
  std::optional<double> value_deg;
  std::optional<double> ci95_deg;
  std::optional<double> reference_deg;
  QString referenceSource;  // short, e.g. "AAOS", "Isman & Inman 1969, mean only"
};

// The limb symmetry index of one ROM value (involved / uninvolved × 100).
struct SymmetryLine {
  QString name;
  double lsi_percent = 0.0;
  std::optional<double> ci95_percent;
  bool belowThreshold = false;
};

struct ClinicalView {
  std::vector<ClinicalLine> lines;  // the four ROM values, then the four angles
  Side side = Side::Unknown;        // the ankle measured
  QString frame;                    // "device" or "registration"
  // With both ankles measured and the involved side on the patient's record.
  std::vector<SymmetryLine> symmetry;
  Side involved = Side::Unknown;
  double lsiThreshold_percent = 90.0;
};

struct AnalysisResult {
  QString method;  // "poe" or "circles"
  AxisResult tc;
  AxisResult st;
  RomResult rom;
  double rms_mm = 0.0;
  // The stored result this is (0: not stored, e.g. a comparison), when and by which software
  // version it was computed.
  qint64 resultId = 0;
  QDateTime computedAt;  // UTC; invalid when not known
  QString softwareVersion;
  // The result as a clinician reads it (the controller fills it from the core's clinical
  // summary); none for a comparison.
  std::optional<ClinicalView> clinical;
};

// One stored result of the session, for the history list.
struct ResultHistoryEntry {
  qint64 resultId = 0;
  QDateTime computedAt;  // UTC
  QString softwareVersion;
  QString method;
};

// The (θ1, θ2) chart: ROM outline, trial trajectories, degrees.
struct ChartTrajectory {
  TrialKind kind = TrialKind::Flexion;
  QVector<QPointF> theta_deg;  // x = θ1 (TC), y = θ2 (ST)
};

struct ManifoldChartData {
  QVector<QPointF> romOutline_deg;  // closed polygon
  std::vector<ChartTrajectory> trajectories;
};

// The PM surface over a (θ1, θ2) grid: rows × cols points (row-major), base frame, mm, and the
// trials' PM trajectories on it.
struct ManifoldSurfaceData {
  int rows = 0;
  int cols = 0;
  std::vector<Eigen::Vector3d> points_base_mm;
  std::vector<std::vector<Eigen::Vector3d>> trajectories_base_mm;
  // The trial kind of each trajectory, coloured as in the chart (missing ones: flexion).
  std::vector<TrialKind> trajectoryKinds;
};

// One patient's stored results over visits, as the Progress view shows them (docs/gui.md): for
// each ROM value and axis angle the visits of each side against their date, the changes between
// visits with their 95 % interval and whether they are beyond measurement error, and left against
// right on the days both were measured. Degrees; dates UTC.
struct ProgressPoint {
  qint64 sessionId = 0;
  QDateTime date;
  std::optional<double> value_deg;  // none: withheld or not stored
  std::optional<double> ci95_deg;
  // The change since the previous visit of the side is beyond measurement error; none at the
  // first visit or when that is not known.
  std::optional<bool> beyondPrevious;
};

struct ProgressSeries {
  QString key;  // as ClinicalLine::key
  bool rangeOfMotion = true;
  std::optional<double> reference_deg;
  std::vector<ProgressPoint> right;  // in date order
  std::vector<ProgressPoint> left;
};

struct ProgressChange {
  Side side = Side::Unknown;
  QString key;
  QDateTime from;
  QDateTime to;
  bool sinceFirst = false;  // else since the previous visit
  double delta_deg = 0.0;
  std::optional<double> ci95_deg;
  bool repeatabilityIncluded = false;
  std::optional<bool> beyondError;
};

struct ProgressSymmetry {
  QDate date;
  QString key;
  std::optional<double> left_deg;
  std::optional<double> right_deg;
  std::optional<double> difference_deg;  // left − right
  std::optional<double> differenceCi95_deg;
  std::optional<double> lsi_percent;  // ROM only, with an involved side
  std::optional<double> lsiCi95_percent;
  bool belowThreshold = false;
};

struct ProgressViewState {
  qint64 patientId = 0;  // 0: no patient
  QString patient;       // "Name (identifier)"
  Side involved = Side::Unknown;
  int rightVisits = 0;
  int leftVisits = 0;
  std::vector<ProgressSeries> series;   // the four ROM values, then the four angles
  std::vector<ProgressChange> changes;  // right side first, then left, in date order
  std::vector<ProgressSymmetry> symmetry;
  double romRepeatability_deg = 0.0;  // the σ added per visit; 0: none
  bool angleRepeatabilityKnown = false;
  double lsiThreshold_percent = 90.0;
  QString error;  // why nothing can be shown (e.g. the records cannot be read); empty: none
};

// One live sample for the plots: the seven lengths, relative IMU acceleration and its jerk.
struct LiveSample {
  double time_s = 0.0;
  std::array<double, 7> lengths_mm{};
  double relativeAcceleration = 0.0;  // |IMU2 − IMU1|, g
  double jerk = 0.0;                  // the trigger's (smoothed) jerk, g/s
};

}  // namespace turmell::ui

Q_DECLARE_METATYPE(turmell::ui::TrialKind)
Q_DECLARE_METATYPE(turmell::ui::TrialQuality)
Q_DECLARE_METATYPE(turmell::ui::LinkStatus)
