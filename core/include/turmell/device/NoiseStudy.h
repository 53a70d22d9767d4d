#pragma once

#include <array>
#include <cstdint>
#include <functional>
#include <vector>

#include "turmell/device/Conditioning.h"
#include "turmell/device/DeviceProfile.h"

// Monte-Carlo comparison of the analytic and the least-squares pose under wire-length noise:
// at each grid pose, exact lengths plus independent Gaussian noise of σ per wire, both methods
// solve every sample, and the vertex errors against the true vertices are collected.
namespace turmell::device {

struct NoiseStudyOptions {
  double sigma_mm = 0.5;
  int samplesPerPose = 200;
  std::uint32_t seed = 1;
  PoseGrid grid;
  // Called after each grid pose with (done, total); return false to stop early.
  std::function<bool(int, int)> progress;
};

struct NoiseCell {
  double theta1_deg = 0.0;
  double theta2_deg = 0.0;
  int samples = 0;
  // RMS vertex error (mm) over the samples the method solved, per vertex A, B, C.
  std::array<double, 3> analyticRms_mm{};
  std::array<double, 3> lsqRms_mm{};
  int analyticFailures = 0;  // samples with a status other than ok
  int lsqFailures = 0;
};

struct NoiseStudy {
  std::vector<NoiseCell> cells;
  // Over all solved samples of all cells.
  std::array<double, 3> analyticRms_mm{};
  std::array<double, 3> lsqRms_mm{};
  int samples = 0;
  int analyticFailures = 0;
  int lsqFailures = 0;
  bool cancelled = false;
};

NoiseStudy runNoiseStudy(const DeviceProfile& profile, const NoiseStudyOptions& options);

}  // namespace turmell::device
