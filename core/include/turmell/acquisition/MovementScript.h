#pragma once

#include <QString>
#include <QStringView>
#include <optional>
#include <vector>

// Scripted ankle movements for the simulated device: the two joint angles of the ankle model
// (θ1 about the talocrural axis, θ2 about the subtalar axis, degrees) as smooth functions of time
// (seconds from the start of the script), and the windows in which the foot moves.
namespace turmell::acquisition {

enum class TrialKind {
  Neutral,    // the foot rests at θ = (0, 0)
  Flexion,    // plantar/dorsiflexion: θ1 only
  Inversion,  // inversion/eversion: θ2 only
  Coupled,    // θ1 and θ2 together
  Session,    // flexion, inversion and coupled movements separated by pauses
};

// neutral, flexion, inversion, coupled, session.
const char* trialKindName(TrialKind kind);
std::optional<TrialKind> trialKindFromName(QStringView name);

struct JointAngles {
  double theta1_deg = 0.0;
  double theta2_deg = 0.0;
};

// One movement of the script: the foot is at rest before start_s and after end_s.
struct MovementWindow {
  QString label;  // flexion, inversion, coupled
  double start_s = 0.0;
  double end_s = 0.0;
  JointAngles peak;  // the extreme angles reached (the movement goes +peak, −peak, back to 0)
};

struct ScriptOptions {
  double flexionAmplitude_deg = 20.0;
  double inversionAmplitude_deg = 15.0;
  double movement_s = 4.0;  // one movement: 0 → +peak → −peak → 0, quintic segments
  double pause_s = 1.5;     // rest before the first, between and after movements
};

// A piecewise-quintic (minimum-jerk) path through rest points: position, velocity and
// acceleration are continuous, and velocity and acceleration are zero at every rest point, so the
// simulated IMUs see a physically plausible motion.
class MovementScript {
 public:
  // A script of `duration_s` seconds. Movements that do not fit are left out; when not even one
  // fits at its nominal length it is shortened to fit (if at least 0.5 s remain for it).
  static MovementScript make(TrialKind kind, double duration_s, const ScriptOptions& options = {});

  TrialKind kind() const { return m_kind; }
  double duration_s() const { return m_duration_s; }
  // The angles at time t (s). Before 0 and after the end: the rest pose θ = (0, 0).
  JointAngles at(double t_s) const;
  const std::vector<MovementWindow>& movements() const { return m_movements; }
  // True when t lies inside a movement window.
  bool moving(double t_s) const;

 private:
  struct Segment {
    double start_s, end_s;
    JointAngles from, to;
  };
  void addMovement(const QString& label, double start_s, double length_s, JointAngles peak);

  TrialKind m_kind = TrialKind::Neutral;
  double m_duration_s = 0.0;
  std::vector<Segment> m_segments;
  std::vector<MovementWindow> m_movements;
};

}  // namespace turmell::acquisition
