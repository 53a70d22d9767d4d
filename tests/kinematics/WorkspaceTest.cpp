#include <gtest/gtest.h>

#include <cmath>

#include "turmell/geometry/Units.h"
#include "turmell/kinematics/Workspace.h"

namespace turmell::kinematics {
namespace {

TEST(Workspace, CapacityIsFourTurnsOfTheWinch) {
  const WorkspaceReport r = computeWorkspace(AnkleModel(), WorkspaceOptions{});
  EXPECT_NEAR(r.capacity_mm, 4.0 * geometry::kPi * 38.0, 1e-9);  // eq. 38: 477.5 mm
  EXPECT_NEAR(r.capacity_mm, 477.5, 0.05);
}

TEST(Workspace, NeutralOnlyGridGivesTheNeutralDistancePlusRadius) {
  WorkspaceOptions o;
  o.theta1 = {0.0, 0.0};
  o.theta2 = {0.0, 0.0};
  const AnkleModel model;
  const WorkspaceReport r = computeWorkspace(model, o);
  EXPECT_EQ(r.samples, 1);
  // Modules sit straight above the neutral vertices: the distance is |z_p| = 283.5 mm.
  for (const ModuleReach& m : r.modules) {
    EXPECT_NEAR(m.maxLength_mm, 283.5 + 32.76, 1e-9);
    EXPECT_NEAR(m.minLength_mm, 283.5 - 32.76, 1e-9);
    EXPECT_TRUE(m.withinCapacity);
  }
}

TEST(Workspace, GridIncludesBothEndsAndCountsPoses) {
  WorkspaceOptions o;
  o.theta1 = {-10.0, 10.0};
  o.theta2 = {-5.0, 4.0};
  o.step_deg = 3.0;  // θ2: -5, -2, 1, 4; θ1: -10 … 8, then 10
  const WorkspaceReport r = computeWorkspace(AnkleModel(), o);
  EXPECT_EQ(r.samples, 8 * 4);
}

TEST(Workspace, MaximumMatchesABruteForceSearch) {
  WorkspaceOptions o;
  o.theta1 = {-20.0, 15.0};
  o.theta2 = {-10.0, 25.0};
  o.step_deg = 5.0;
  const AnkleModel model;
  const WorkspaceReport r = computeWorkspace(model, o);
  const auto modules = defaultModules(model);
  double best = 0.0;
  for (double a = -20.0; a <= 15.0 + 1e-9; a += 5.0)
    for (double b = -10.0; b <= 25.0 + 1e-9; b += 5.0)
      best = std::max(best, (model.platformAt(a, b).C - modules[2].centre_mm).norm());
  EXPECT_NEAR(r.modules[2].maxLength_mm, best + modules[2].radius_mm, 1e-9);
  const PlatformPoints atMax =
      model.platformAt(r.modules[2].theta1AtMax_deg, r.modules[2].theta2AtMax_deg);
  EXPECT_NEAR((atMax.C - modules[2].centre_mm).norm(), best, 1e-9);
}

TEST(Workspace, ReportsWhenAModuleExceedsTheWinch) {
  WorkspaceOptions o;
  o.theta1 = {-180.0, 180.0};
  o.theta2 = {-180.0, 180.0};
  o.step_deg = 10.0;
  o.winchDiameter_mm = 20.0;  // 251 mm capacity: too short for a full turn of the foot
  const WorkspaceReport r = computeWorkspace(AnkleModel(), o);
  bool anyExceeds = false;
  for (const auto& m : r.modules) anyExceeds |= !m.withinCapacity;
  EXPECT_TRUE(anyExceeds);
}

}  // namespace
}  // namespace turmell::kinematics
