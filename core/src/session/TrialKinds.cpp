#include "turmell/session/TrialKinds.h"

namespace turmell::session {

analysis::Trial analysisTrial(storage::TrialKind kind) {
  switch (kind) {
    case storage::TrialKind::Neutral:
      return analysis::Trial::Neutral;
    case storage::TrialKind::Flexion:
      return analysis::Trial::Flexion;
    case storage::TrialKind::Inversion:
      return analysis::Trial::Inversion;
  }
  return analysis::Trial::Neutral;
}

acquisition::TrialKind scriptKind(storage::TrialKind kind) {
  switch (kind) {
    case storage::TrialKind::Neutral:
      return acquisition::TrialKind::Neutral;
    case storage::TrialKind::Flexion:
      return acquisition::TrialKind::Flexion;
    case storage::TrialKind::Inversion:
      return acquisition::TrialKind::Inversion;
  }
  return acquisition::TrialKind::Neutral;
}

}  // namespace turmell::session
