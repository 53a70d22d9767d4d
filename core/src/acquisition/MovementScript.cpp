#include "turmell/acquisition/MovementScript.h"

#include <algorithm>
#include <array>

namespace turmell::acquisition {

namespace {

// Minimum-jerk blend s(u) = 10u³ − 15u⁴ + 6u⁵ on [0, 1].
double blend(double u) {
  u = std::clamp(u, 0.0, 1.0);
  return u * u * u * (10.0 + u * (-15.0 + 6.0 * u));
}

constexpr double kMinMovement_s = 0.5;

}  // namespace

const char* trialKindName(TrialKind kind) {
  switch (kind) {
    case TrialKind::Neutral:
      return "neutral";
    case TrialKind::Flexion:
      return "flexion";
    case TrialKind::Inversion:
      return "inversion";
    case TrialKind::Coupled:
      return "coupled";
    case TrialKind::Session:
      return "session";
  }
  return "neutral";
}

std::optional<TrialKind> trialKindFromName(QStringView name) {
  for (TrialKind k : {TrialKind::Neutral, TrialKind::Flexion, TrialKind::Inversion,
                      TrialKind::Coupled, TrialKind::Session}) {
    if (name == QLatin1String(trialKindName(k))) return k;
  }
  return std::nullopt;
}

void MovementScript::addMovement(const QString& label, double start_s, double length_s,
                                 JointAngles peak) {
  // 0 → +peak (¼), +peak → −peak (½), −peak → 0 (¼).
  const JointAngles zero;
  const JointAngles minus{-peak.theta1_deg, -peak.theta2_deg};
  const double q = length_s / 4.0;
  m_segments.push_back({start_s, start_s + q, zero, peak});
  m_segments.push_back({start_s + q, start_s + 3 * q, peak, minus});
  m_segments.push_back({start_s + 3 * q, start_s + length_s, minus, zero});
  m_movements.push_back({label, start_s, start_s + length_s, peak});
}

MovementScript MovementScript::make(TrialKind kind, double duration_s,
                                    const ScriptOptions& options) {
  MovementScript s;
  s.m_kind = kind;
  s.m_duration_s = std::max(0.0, duration_s);
  if (kind == TrialKind::Neutral) return s;

  const JointAngles flexion{options.flexionAmplitude_deg, 0.0};
  const JointAngles inversion{0.0, options.inversionAmplitude_deg};
  const JointAngles coupled{options.flexionAmplitude_deg * 0.75,
                            options.inversionAmplitude_deg * 0.75};
  std::vector<std::pair<QString, JointAngles>> cycle;
  switch (kind) {
    case TrialKind::Flexion:
      cycle = {{QStringLiteral("flexion"), flexion}};
      break;
    case TrialKind::Inversion:
      cycle = {{QStringLiteral("inversion"), inversion}};
      break;
    case TrialKind::Coupled:
      cycle = {{QStringLiteral("coupled"), coupled}};
      break;
    default:
      cycle = {{QStringLiteral("flexion"), flexion},
               {QStringLiteral("inversion"), inversion},
               {QStringLiteral("coupled"), coupled}};
      break;
  }

  const double pause = std::min(options.pause_s, s.m_duration_s / 4.0);
  double length = options.movement_s;
  if (pause + length + pause > s.m_duration_s) length = s.m_duration_s - 2.0 * pause;
  if (length < kMinMovement_s) return s;

  double t = pause;
  for (std::size_t i = 0; t + length + pause <= s.m_duration_s + 1e-9; ++i) {
    const auto& [label, peak] = cycle[i % cycle.size()];
    s.addMovement(label, t, length, peak);
    t += length + pause;
  }
  return s;
}

JointAngles MovementScript::at(double t_s) const {
  for (const Segment& g : m_segments) {
    if (t_s < g.start_s) break;
    if (t_s <= g.end_s) {
      const double b = blend((t_s - g.start_s) / (g.end_s - g.start_s));
      return {g.from.theta1_deg + b * (g.to.theta1_deg - g.from.theta1_deg),
              g.from.theta2_deg + b * (g.to.theta2_deg - g.from.theta2_deg)};
    }
  }
  return {};
}

bool MovementScript::moving(double t_s) const {
  return std::any_of(m_movements.begin(), m_movements.end(),
                     [t_s](const MovementWindow& w) { return t_s > w.start_s && t_s < w.end_s; });
}

}  // namespace turmell::acquisition
