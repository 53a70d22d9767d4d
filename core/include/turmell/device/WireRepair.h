#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <cstdint>
#include <vector>

#include "turmell/device/DeviceProfile.h"
#include "turmell/device/ImuCrossCheck.h"

// A named wire fault repaired instead of left out (docs/device.md, "Repairing a named wire
// fault"). When the IMU cross-check names a wire (wire_slack or wire_snag), the poses of the
// trial's affected samples are solved again from the six other wires (PoseEstimator with
// PoseOptions::withoutSensor), so that the trial keeps its movement. Where the six wires do not
// fix the pose well (Conditioning.h's worstVertexGain above the limit) a sample falls back to
// what device::excludedSamples says. A base slip is not repaired here (all seven wires moved
// with the base) but turned back by the base gyro (device/SlipReframe.h); the samples of an
// unnamed disagreement stay out.
namespace turmell::device {

// Which samples of a trial with a named wire fault are re-solved.
enum class RepairSpan : std::uint8_t {
  Flagged,         // only the samples the wire test flagged (those excludedSamples leaves out)
  FromOnset,       // from the fault's onset (the flagged run extended back while the left-out
                   // wire still reads off, a slack growing from zero) to the last flagged sample
  FromOnsetToEnd,  // from the onset to the trial's end
};

struct WireRepairOptions {
  RepairSpan span = RepairSpan::FromOnset;  // measured: docs/device.md
  // The largest worst-vertex gain (mm per mm) a re-solved pose may have; ≤ 0: repairGainLimit.
  double maxVertexGain = 0.0;
};

// How the axis fit uses one sample of a checked trial.
enum class SampleUse : std::uint8_t {
  Used,      // its pose as solved from the seven wires
  Repaired,  // the pose solved again from the six other wires
  LeftOut,   // not used
  Fused,     // the pose the seven wires and the IMUs' rotation give together (AnalysisUse.h)
};

struct WireRepair {
  int wire = -1;               // the wire left out (profile order); −1: nothing was re-solved
  double gainLimit = 0.0;      // the conditioning limit applied
  std::vector<SampleUse> use;  // per sample, in the trial's order
  // Per sample: the re-solved pose where use is Repaired (base frame, mm); otherwise the given.
  std::vector<Eigen::Isometry3d> T_base_platform;
  int repaired = 0;
  int leftOut = 0;
  // Samples left out that would have been re-solved but were not: the six wires do not fix the
  // pose there (or their solve failed). An unflagged sample of the span that is not re-solved
  // keeps its seven-wire pose.
  int illConditioned = 0;
  double worstGain = 0.0;  // the largest worst-vertex gain among the re-solved samples
  int onset = -1;          // the first sample of the span (−1: no named wire fault)
};

// The noisiest pose the seven wires give over the default PoseGrid (±20° of flexion and
// inversion, 5° steps): the largest worstVertexGain there. A re-solved pose may be as noisy as
// that and no noisier (17.4 mm/mm for the prototype).
double repairGainLimit(const DeviceProfile& profile);

// The use of each sample of a checked trial (samples as given to crossCheckTrial, in the same
// order), with the re-solved poses. Without a named wire fault this is excludedSamples(check)
// and nothing is re-solved. Never throws.
WireRepair repairNamedWire(const DeviceProfile& profile,
                           const std::vector<CrossCheckSample>& samples, const ImuCrossCheck& check,
                           const WireRepairOptions& options = {});

}  // namespace turmell::device
