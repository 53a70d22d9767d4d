#pragma once

#include <QAbstractTableModel>
#include <vector>

#include "turmell/storage/ClinicalRecords.h"

namespace turmell::model {

// The sessions of one patient, newest first. Side and notes are editable.
class SessionListModel : public QAbstractTableModel {
  Q_OBJECT

 public:
  enum Column { Date, Side, Examiner, Device, Trials, Notes, ColumnCount };

  explicit SessionListModel(storage::ClinicalRecords& records, QObject* parent = nullptr);

  void setPatient(qint64 patientId);  // 0: no patient, no rows
  qint64 patientId() const { return m_patientId; }

  int rowCount(const QModelIndex& parent = {}) const override;
  int columnCount(const QModelIndex& parent = {}) const override;
  QVariant data(const QModelIndex& index, int role = Qt::DisplayRole) const override;
  QVariant headerData(int section, Qt::Orientation orientation,
                      int role = Qt::DisplayRole) const override;
  Qt::ItemFlags flags(const QModelIndex& index) const override;
  bool setData(const QModelIndex& index, const QVariant& value, int role = Qt::EditRole) override;

  storage::WriteResult addSession(const storage::Session& session);
  const storage::Session& sessionAt(int row) const { return m_rows.at(std::size_t(row)); }

 public slots:
  void refresh();

 signals:
  void editRejected(const QString& message);
  void sessionChanged(qint64 sessionId);

 private:
  storage::ClinicalRecords& m_records;
  qint64 m_patientId = 0;
  std::vector<storage::Session> m_rows;
  std::vector<int> m_trialCounts;
  QHash<qint64, QString> m_examiners;
  QHash<qint64, QString> m_devices;
};

}  // namespace turmell::model
