// The controller's exports for other software (docs/interoperability.md): the open session's
// accepted trials as a C3D file, a user's OpenSim model with the session's axes, and the
// session's result as an HL7 FHIR bundle (identified or pseudonymised). The core
// writes the file and its audit entry in one transaction; here the user chooses where, and hears
// what was written or why nothing was.
#include <QDir>
#include <algorithm>

#include "SaveDialog.h"
#include "SessionController.h"
#include "turmell/report/C3dExport.h"
#include "turmell/report/FhirExport.h"
#include "turmell/report/OsimExport.h"
#include "turmell/session/SessionAnalysis.h"
#include "turmell/storage/ClinicalRecords.h"
#include "turmell/ui/NoticeBar.h"

namespace turmell::app {

void SessionController::exportC3d(bool pseudonymise) {
  if (!m_records || !m_workspace) return;
  const storage::Session& session = m_workspace->session;
  // Before asking where: a session with nothing to export says so at once. The trials are read
  // again because capture may have completed one since the workspace was loaded.
  const std::vector<storage::Trial> trials = m_records->trialsOfSession(session.id);
  if (std::none_of(trials.begin(), trials.end(), session::isAcceptedTrial)) {
    m_window.notice()->showNotice(
        tr("Nothing to export as C3D: session %1 has no accepted trial yet.").arg(session.id),
        ui::NoticeBar::Level::Error);
    return;
  }
  const QString path = askSavePath(
      &m_window,
      pseudonymise ? tr("Export the accepted trials as a pseudonymised C3D")
                   : tr("Export the accepted trials as C3D"),
      tr("C3D motion files (*.c3d)"), QStringLiteral("c3d"),
      sessionFileStem(m_workspace->patient.identifier, storage::toString(session.side), session.id,
                      pseudonymise ? QStringLiteral("c3d") : QString(), pseudonymise));
  if (path.isEmpty()) return;
  const report::C3dExportOutcome out =
      report::exportSessionC3d(m_records->database(), session.id, std::nullopt, path, pseudonymise);
  if (out.ok)
    m_window.notice()->showNotice(
        (pseudonymise ? tr("Exported %n frame(s) of the accepted trials, pseudonymised, to %1.", "",
                           out.frames)
                      : tr("Exported %n frame(s) of the accepted trials to %1.", "", out.frames))
            .arg(QDir::toNativeSeparators(path)),
        ui::NoticeBar::Level::Info);
  else
    m_window.notice()->showNotice(out.message, ui::NoticeBar::Level::Error);
}

void SessionController::exportOsim() {
  if (!m_records || !m_workspace) return;
  const storage::Session& session = m_workspace->session;
  // What the export needs from the session, said before any dialog: a result and a registration
  // (the core refuses the rest, e.g. an axis that is not identifiable, with its own message).
  const std::vector<storage::Result> results = m_records->resultsOfSession(session.id);
  if (results.empty()) {
    m_window.notice()->showNotice(
        tr("Nothing to put into an OpenSim model: analyse session %1 first.").arg(session.id),
        ui::NoticeBar::Level::Error);
    return;
  }
  if (m_records->registrationsOfSession(session.id).empty()) {
    m_window.notice()->showNotice(
        tr("The OpenSim model needs the malleoli registered in session %1: register them, "
           "then analyse again.")
            .arg(session.id),
        ui::NoticeBar::Level::Error);
    return;
  }
  const QString model =
      askOpenPath(&m_window, tr("Choose the OpenSim model to adapt"), tr("OpenSim models (*.osim)"),
                  QStringLiteral("osimModelDialog"));
  if (model.isEmpty()) return;
  const QString stem =
      sessionFileStem(m_workspace->patient.identifier, storage::toString(session.side), session.id);
  const QString path = askSavePath(&m_window, tr("Save the adapted OpenSim model"),
                                   tr("OpenSim models (*.osim)"), QStringLiteral("osim"), stem);
  if (path.isEmpty()) return;
  const report::OsimExportOutcome out =
      report::exportSessionOsim(m_records->database(), session.id, model, path);
  if (out.ok)
    m_window.notice()->showNotice(
        tr("Wrote %1: the ankle and subtalar joints of the model turn about the measured axes.")
            .arg(QDir::toNativeSeparators(path)),
        ui::NoticeBar::Level::Info);
  else
    m_window.notice()->showNotice(out.message, ui::NoticeBar::Level::Error);
}

void SessionController::exportFhir(bool pseudonymise) {
  if (!m_records || !m_workspace) return;
  const storage::Session& session = m_workspace->session;
  if (m_records->resultsOfSession(session.id).empty()) {
    m_window.notice()->showNotice(
        tr("Nothing to send to a health record yet: analyse session %1 first.").arg(session.id),
        ui::NoticeBar::Level::Error);
    return;
  }
  // A pseudonymised file's name carries no patient identifier either.
  const QString stem =
      sessionFileStem(m_workspace->patient.identifier, storage::toString(session.side), session.id,
                      QStringLiteral("fhir"), pseudonymise);
  const QString path =
      askSavePath(&m_window,
                  pseudonymise ? tr("Export the pseudonymised HL7 FHIR bundle")
                               : tr("Export the HL7 FHIR bundle for the health record"),
                  tr("FHIR JSON bundles (*.json)"), QStringLiteral("json"), stem);
  if (path.isEmpty()) return;
  report::FhirOptions options;
  options.pseudonymise = pseudonymise;
  const report::FhirExportOutcome out =
      report::exportSessionFhir(m_records->database(), session.id, options, path);
  if (out.ok)
    m_window.notice()->showNotice(
        (pseudonymise
             ? tr("Exported %n observation(s), pseudonymised, to %1.", "", out.observations)
             : tr("Exported %n observation(s) as an HL7 FHIR bundle to %1.", "", out.observations))
            .arg(QDir::toNativeSeparators(path)),
        ui::NoticeBar::Level::Info);
  else
    m_window.notice()->showNotice(out.message, ui::NoticeBar::Level::Error);
}

}  // namespace turmell::app
