#pragma once

#include <Eigen/Core>
#include <array>
#include <optional>

#include "turmell/kinematics/AnkleModel.h"

// Workspace of the ankle model for sizing the draw-wire sensors (paper §2.1.6, eqs. 33 and 38).
namespace turmell::kinematics {

struct AngleRange {
  double min_deg = -15.0;
  double max_deg = 15.0;
};

// One draw-wire module on the shank base pulling one platform vertex (model frame, mm).
struct WireModule {
  char vertex = 'A';  // 'A', 'B' or 'C'
  Eigen::Vector3d centre_mm = Eigen::Vector3d::Zero();
  double radius_mm = 32.76;  // r_m, radius of the wire exits around the centre (Listing 3's rtb)
};

struct WorkspaceOptions {
  AngleRange theta1{-15.0, 15.0};
  AngleRange theta2{-15.0, 15.0};
  double step_deg = 1.0;
  // The three modules. Default: centres in the plane of P0 (z = 0), straight above the neutral
  // vertices A0, B0, C0, each with Listing 3's radius.
  std::optional<std::array<WireModule, 3>> modules;
  double winchDiameter_mm = 38.0;  // D (§2.4.1)
  double springTurns = 4.0;        // the flat spring winds four turns
};

struct ModuleReach {
  char vertex = 'A';
  double maxLength_mm = 0.0;  // l_max = max ‖p(θ) − S‖ + r_m (eq. 33)
  double minLength_mm = 0.0;  // min ‖p(θ) − S‖ − r_m, the shortest a wire of the module gets
  double theta1AtMax_deg = 0.0;
  double theta2AtMax_deg = 0.0;
  bool withinCapacity = true;  // maxLength_mm ≤ capacity_mm
};

struct WorkspaceReport {
  std::array<ModuleReach, 3> modules;
  double capacity_mm = 0.0;  // 4·π·D (eq. 38)
  int samples = 0;           // grid points evaluated
};

// Modules at their default positions for `model` (see WorkspaceOptions::modules).
std::array<WireModule, 3> defaultModules(const AnkleModel& model);

// Samples the (θ1, θ2) grid from min to max inclusive in steps of step_deg (the last step may be
// shorter so that max is always included). Preconditions: min ≤ max, step_deg > 0.
WorkspaceReport computeWorkspace(const AnkleModel& model, const WorkspaceOptions& options);

}  // namespace turmell::kinematics
