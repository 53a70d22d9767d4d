#include "turmell/device/AnalysisUse.h"

#include <algorithm>

namespace turmell::device {

AnalysisUse analysisUse(const DeviceProfile& profile, const std::vector<CrossCheckSample>& samples,
                        const ImuCrossCheck& check, const CrossCheckOptions& options,
                        const WireRepairOptions& repairOptions,
                        const SlipReframeOptions& reframeOptions) {
  AnalysisUse out;
  out.repair = repairNamedWire(profile, samples, check, repairOptions);
  out.reframe = reframeBaseSlip(check, reframeOptions);
  const std::size_t n = samples.size();
  out.use = out.repair.use;
  out.T_base_platform = out.repair.T_base_platform;
  out.use.resize(n, SampleUse::Used);
  out.T_base_platform.resize(n, Eigen::Isometry3d::Identity());
  out.slipProgress.assign(n, std::nullopt);
  const bool reframed = out.reframe.applied && out.reframe.leftOut.size() == n &&
                        out.reframe.R_start_base.size() == n && out.reframe.progress.size() == n;
  for (std::size_t i = 0; i < n; ++i) {
    if (reframed) {
      // The slip replaces what excludedSamples left out after it: only the wire test's flags
      // stay out.
      out.use[i] = out.reframe.leftOut[i] ? SampleUse::LeftOut : SampleUse::Used;
      out.T_base_platform[i] = samples[i].T_base_platform;
    }
    const SampleCheck* c = i < check.perSample.size() ? &check.perSample[i] : nullptr;
    if (options.fuseImuRotation && check.available && out.use[i] == SampleUse::Used && c &&
        c->checked && !c->flagged && c->T_fused.matrix().allFinite()) {
      out.use[i] = SampleUse::Fused;
      out.T_base_platform[i] = c->T_fused;
    }
    if (reframed && out.use[i] != SampleUse::LeftOut) {
      const Eigen::Matrix3d& R = out.reframe.R_start_base[i];
      Eigen::Isometry3d T = out.T_base_platform[i];
      T.linear() = R * T.linear();
      T.translation() = R * T.translation();
      out.T_base_platform[i] = T;
      out.slipProgress[i] = out.reframe.progress[i];
      ++out.reframed;
    }
    switch (out.use[i]) {
      case SampleUse::Used:
        ++out.used;
        break;
      case SampleUse::Fused:
        ++out.fused;
        break;
      case SampleUse::Repaired:
        ++out.repaired;
        break;
      case SampleUse::LeftOut:
        ++out.leftOut;
        break;
    }
  }
  return out;
}

}  // namespace turmell::device
