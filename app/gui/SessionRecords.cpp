#include "SessionController.h"

#include <QDir>
#include <QFileDialog>
#include <QMessageBox>
#include <QPushButton>
#include <QSettings>
#include <algorithm>
#include <cmath>

#include "SaveDialog.h"
#include "turmell/storage/Backup.h"
#include "turmell/ui/LivePlots.h"
#include "turmell/ui/LiveView.h"
#include "turmell/ui/NoticeBar.h"
#include "turmell/ui/NumberFormat.h"
#include "turmell/ui/PatientDialog.h"
#include "turmell/ui/SettingsDialog.h"
#include "turmell/ui/StatusBanner.h"

// The records the examiner edits from the window: patients, the database's backup and restore,
// and the settings.
namespace turmell::app {

void SessionController::newPatient() {
  if (!m_records) return;
  ui::PatientDialog dialog(storage::Patient{}, &m_window);
  // Through the model: one row is inserted (a full reload of a large clinic's list would
  // block the UI). A refusal (a duplicate identifier) keeps the form open with the reason.
  if (m_modelRecords != m_records.get()) reloadPatients();  // models over these records
  while (dialog.exec() == QDialog::Accepted) {
    const storage::WriteResult r = m_patientModel->addPatient(dialog.patient());
    if (r) {
      selectPatient(r.id);
      return;
    }
    dialog.showStoreError(r.error);
  }
}

void SessionController::editPatient() {
  if (!m_records || !m_patient) return;
  const std::optional<storage::Patient> current = m_records->patient(m_patient->id);
  if (!current) return;
  ui::PatientDialog dialog(*current, &m_window);
  while (dialog.exec() == QDialog::Accepted) {
    const storage::WriteResult r = m_records->updatePatient(dialog.patient());
    if (r) {
      m_patient = m_records->patient(current->id);
      reloadPatients();
      refreshWorkspace();
      updateContext();
      refreshProgress();  // the involved side may have changed
      m_window.notice()->showNotice(tr("The record of %1 is saved.").arg(m_patient->name),
                                    ui::NoticeBar::Level::Info);
      return;
    }
    dialog.showStoreError(r.error);
  }
}

void SessionController::removeOrArchivePatient() {
  if (!m_records || !m_patient) return;
  const storage::Patient patient = *m_patient;
  const std::size_t sessions = m_records->sessionsOfPatient(patient.id).size();
  QMessageBox box(&m_window);
  box.setObjectName(QStringLiteral("removePatientBox"));
  box.setIcon(QMessageBox::Question);
  box.setWindowTitle(tr("Archive or delete patient"));
  storage::WriteResult r;
  QString done;
  if (patient.archivedAt.isValid()) {
    box.setText(tr("%1 is archived since %2. Take the patient out of the archive?")
                    .arg(patient.name, ui::formatLocalDateTime(patient.archivedAt)));
    box.setStandardButtons(QMessageBox::Yes | QMessageBox::Cancel);
    if (box.exec() != QMessageBox::Yes) return;
    r = m_records->archivePatient(patient.id, false);
    done = tr("%1 is out of the archive.").arg(patient.name);
  } else if (sessions > 0) {
    box.setText(tr("%1 has %n session(s). A patient with sessions is never deleted: archive the "
                   "patient? Every record is kept and the archive can be undone.",
                   nullptr, static_cast<int>(sessions))
                    .arg(patient.name));
    box.setStandardButtons(QMessageBox::Yes | QMessageBox::Cancel);
    box.button(QMessageBox::Yes)->setText(tr("&Archive"));
    if (box.exec() != QMessageBox::Yes) return;
    r = m_records->archivePatient(patient.id, true);
    done = tr("%1 is archived.").arg(patient.name);
  } else {
    box.setIcon(QMessageBox::Warning);
    box.setText(tr("Delete %1 (%2)? The patient has no session. This cannot be undone; it is "
                   "recorded in the audit log.")
                    .arg(patient.name, patient.identifier));
    box.setStandardButtons(QMessageBox::Yes | QMessageBox::Cancel);
    box.button(QMessageBox::Yes)->setText(tr("&Delete"));
    box.setDefaultButton(QMessageBox::Cancel);
    if (box.exec() != QMessageBox::Yes) return;
    r = m_records->removePatient(patient.id);
    done = tr("%1 is deleted.").arg(patient.name);
  }
  if (!r) {
    m_window.notice()->showNotice(r.error, ui::NoticeBar::Level::Error);
    return;
  }
  reloadPatients();
  if (m_records->patient(patient.id))
    selectPatient(patient.id);
  else {
    m_patient.reset();
    reloadSessions();
    setWorkspace(nullptr);
  }
  m_window.notice()->showNotice(done, ui::NoticeBar::Level::Info);
}

void SessionController::backupDatabase() {
  if (!m_database || !administering(tr("back up or restore the records"))) return;
  QFileDialog dialog(&m_window, tr("Back up the records database"));
  dialog.setObjectName(QStringLiteral("backupDialog"));
  dialog.setOption(QFileDialog::DontUseNativeDialog);
  dialog.setAcceptMode(QFileDialog::AcceptSave);
  dialog.setNameFilter(tr("Turmell databases (*.sqlite)"));
  dialog.setDefaultSuffix(QStringLiteral("sqlite"));
  dialog.selectFile(
      QStringLiteral("turmell-backup-%1.sqlite").arg(QDate::currentDate().toString(Qt::ISODate)));
  if (dialog.exec() != QDialog::Accepted || dialog.selectedFiles().isEmpty()) return;
  const QString path = dialog.selectedFiles().constFirst();
  const storage::BackupReport r = storage::backupDatabase(*m_database, path);
  if (r.ok)
    m_window.notice()->showNotice(
        tr("Backed up to %1 (checked).").arg(QDir::toNativeSeparators(path)),
        ui::NoticeBar::Level::Info);
  else
    m_window.notice()->showNotice(tr("No backup written: %1").arg(r.message),
                                  ui::NoticeBar::Level::Error);
}

void SessionController::restoreDatabase() {
  if (!m_database || !administering(tr("back up or restore the records"))) return;
  if (m_databaseConfig.backend != storage::Backend::Sqlite) {
    m_window.notice()->showNotice(
        tr("A clinic server database is backed up and restored on the server (pg_dump)."),
        ui::NoticeBar::Level::Info);
    return;
  }
  if (m_writer) {
    m_window.notice()->showNotice(tr("Finish or stop the trial being captured first."),
                                  ui::NoticeBar::Level::Info);
    return;
  }
  const QString backup = askOpenPath(&m_window, tr("Restore the records database from a backup"),
                                     tr("Turmell databases (*.sqlite *.bak);;All files (*)"),
                                     QStringLiteral("restoreDialog"));
  if (backup.isEmpty()) return;
  QMessageBox confirm(QMessageBox::Warning, tr("Restore database"),
                      tr("Replace every record of %1 with the backup %2? The current file is "
                         "kept as %1.before-restore.")
                          .arg(QDir::toNativeSeparators(m_databaseConfig.sqlitePath),
                               QDir::toNativeSeparators(backup)),
                      QMessageBox::Yes | QMessageBox::Cancel, &m_window);
  confirm.setObjectName(QStringLiteral("restoreConfirmBox"));
  confirm.setDefaultButton(QMessageBox::Cancel);
  if (confirm.exec() != QMessageBox::Yes) return;
  // Closed here before the file is replaced (the restore refuses an open target), then opened
  // again: every view starts from the restored records.
  setWorkspace(nullptr);
  m_patient.reset();
  refreshProgress();
  m_patients.setSourceModel(nullptr);
  m_sessions.setSourceModel(nullptr);
  m_patientModel.reset();
  m_sessionModel.reset();
  m_modelRecords = nullptr;
  m_records.reset();
  m_database.reset();
  const storage::BackupReport r = storage::restoreDatabase(backup, m_databaseConfig.sqlitePath);
  QString message;
  const bool reopened = openRecords(&message);
  if (!r.ok)
    m_window.notice()->showNotice(tr("Nothing restored: %1").arg(r.message),
                                  ui::NoticeBar::Level::Error);
  else if (!reopened)
    m_window.notice()->showNotice(
        tr("Restored, but the database cannot be opened: %1").arg(message),
        ui::NoticeBar::Level::Error);
  else
    m_window.notice()->showNotice(
        tr("Restored from %1; the replaced file is kept as .before-restore.")
            .arg(QDir::toNativeSeparators(backup)),
        ui::NoticeBar::Level::Info);
  if (reopened) accountsChanged();
}

void SessionController::editSettings() {
  // The settings hold the clinic's limits (calibration age, trial quality, the idle lock): an
  // administrator's (issue 18).
  if (!administering(tr("change the settings"))) return;
  ui::SettingsDialog dialog(m_settings, &m_window);
  if (dialog.exec() != QDialog::Accepted) return;
  const QString oldLanguage = m_settings.language;
  m_settings = dialog.settings();
  QSettings store;
  m_settings.save(store);
  m_window.banner()->setCalibrationMaxAgeDays(m_settings.calibrationMaxAgeDays);
  m_window.liveView()->plots()->setWindow(m_settings.plotWindow_s);
  m_window.liveView()->plots()->setJerkThreshold(m_settings.jerkThreshold);
  refreshProgress();  // the repeatability may have changed
  updateIdleLock();
  if (m_settings.language != oldLanguage) {
    m_window.notice()->showNotice(tr("The new language is used from the next start."),
                                  ui::NoticeBar::Level::Info);
  }
}

}  // namespace turmell::app
