#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <optional>
#include <vector>

#include "turmell/device/DeviceProfile.h"
#include "turmell/device/ImuCrossCheck.h"
#include "turmell/device/SlipReframe.h"
#include "turmell/device/WireRepair.h"

// How the axis fit uses each sample of a checked trial, decided in one place for the stored
// trial's analysis (session/TrialImuCheck.h) and the capture screen, so that what the screen
// says the analysis will do is what it does (docs/device.md, "Faults the IMUs find" and after):
// - a named wire fault's samples re-solved from the six other wires where they fix the pose
//   (WireRepair.h), the rest of what the check flagged left out (excludedSamples);
// - a base slip (and nothing else): every sample turned back into the trial's starting base
//   frame by the base gyro (SlipReframe.h), known up to the slip's translation f·s, which the
//   axis fit estimates; the samples the wire test flagged left out;
// - every other sample the check passed (checked, not flagged): its pose as the wires gave it,
//   or with the IMUs' rotation fused into it (SampleCheck::T_fused) when
//   CrossCheckOptions::fuseImuRotation is set (not the default: docs/device.md, "Fusing the IMU
//   rotation into the pose"). A slip's samples are fused before they are turned
//   back (the IMUs' relative rotation and the wires both see the base where it is).
namespace turmell::device {

struct AnalysisUse {
  // Per sample, in the trial's order: how it is used (Used: the wires' pose as given), and the
  // pose the fit sees (base frame of the trial's start, mm; before a slip's translation). A
  // sample left out keeps the given pose.
  std::vector<SampleUse> use;
  std::vector<Eigen::Isometry3d> T_base_platform;
  // The slip's progress f of each sample turned back (none where the trial was not turned back
  // or the sample is left out).
  std::vector<std::optional<double>> slipProgress;
  WireRepair repair;    // what the wire repair decided (its wire, the samples it refused)
  SlipReframe reframe;  // and the slip's re-expression (applied, or why not)
  int used = 0;         // of the trial's samples: used as the wires gave them
  int fused = 0;        // fused with the IMUs' rotation (turned back or not)
  int repaired = 0;
  int reframed = 0;  // turned back (fused or not)
  int leftOut = 0;
};

// `samples` and `check` as given to and returned by crossCheckTrial (same order). Never throws.
AnalysisUse analysisUse(const DeviceProfile& profile, const std::vector<CrossCheckSample>& samples,
                        const ImuCrossCheck& check, const CrossCheckOptions& options,
                        const WireRepairOptions& repairOptions = {},
                        const SlipReframeOptions& reframeOptions = {});

}  // namespace turmell::device
