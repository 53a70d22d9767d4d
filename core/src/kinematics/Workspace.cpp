#include "turmell/kinematics/Workspace.h"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <limits>
#include <vector>

#include "turmell/geometry/Units.h"

namespace turmell::kinematics {
namespace {

std::vector<double> gridOf(const AngleRange& range, double step_deg) {
  std::vector<double> values;
  const auto n = static_cast<long>(std::floor((range.max_deg - range.min_deg) / step_deg + 1e-9));
  for (long i = 0; i <= n; ++i) values.push_back(range.min_deg + static_cast<double>(i) * step_deg);
  if (values.back() < range.max_deg - 1e-9) values.push_back(range.max_deg);
  return values;
}

}  // namespace

std::array<WireModule, 3> defaultModules(const AnkleModel& model) {
  const PlatformPoints& p = model.neutralPlatform();
  auto above = [](const Eigen::Vector3d& v) { return Eigen::Vector3d(v.x(), v.y(), 0.0); };
  return {WireModule{'A', above(p.A)}, WireModule{'B', above(p.B)}, WireModule{'C', above(p.C)}};
}

WorkspaceReport computeWorkspace(const AnkleModel& model, const WorkspaceOptions& options) {
  assert(options.step_deg > 0.0);
  assert(options.theta1.min_deg <= options.theta1.max_deg);
  assert(options.theta2.min_deg <= options.theta2.max_deg);

  const std::array<WireModule, 3> modules = options.modules.value_or(defaultModules(model));
  WorkspaceReport report;
  report.capacity_mm = options.springTurns * geometry::kPi * options.winchDiameter_mm;
  std::array<double, 3> maxDist;
  std::array<double, 3> minDist;
  maxDist.fill(-1.0);
  minDist.fill(std::numeric_limits<double>::infinity());

  const std::vector<double> t1 = gridOf(options.theta1, options.step_deg);
  const std::vector<double> t2 = gridOf(options.theta2, options.step_deg);
  for (double a : t1) {
    for (double b : t2) {
      const PlatformPoints p = model.platformAt(a, b);
      for (std::size_t k = 0; k < 3; ++k) {
        const Eigen::Vector3d& vertex = modules[k].vertex == 'A'   ? p.A
                                        : modules[k].vertex == 'B' ? p.B
                                                                   : p.C;
        const double d = (vertex - modules[k].centre_mm).norm();
        if (d > maxDist[k]) {
          maxDist[k] = d;
          report.modules[k].theta1AtMax_deg = a;
          report.modules[k].theta2AtMax_deg = b;
        }
        minDist[k] = std::min(minDist[k], d);
      }
      ++report.samples;
    }
  }
  for (std::size_t k = 0; k < 3; ++k) {
    ModuleReach& m = report.modules[k];
    m.vertex = modules[k].vertex;
    m.maxLength_mm = maxDist[k] + modules[k].radius_mm;
    m.minLength_mm = std::max(0.0, minDist[k] - modules[k].radius_mm);
    m.withinCapacity = m.maxLength_mm <= report.capacity_mm;
  }
  return report;
}

}  // namespace turmell::kinematics
