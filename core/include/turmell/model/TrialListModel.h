#pragma once

#include <QAbstractTableModel>
#include <vector>

#include "turmell/storage/ClinicalRecords.h"

namespace turmell::model {

// The trials of one session in start order. A complete trial can be rejected (and a rejected
// one accepted again); notes are editable; recording and interrupted trials keep their status.
class TrialListModel : public QAbstractTableModel {
  Q_OBJECT

 public:
  enum Column { Kind, Status, Start, End, Samples, Notes, ColumnCount };

  explicit TrialListModel(storage::ClinicalRecords& records, QObject* parent = nullptr);

  void setSession(qint64 sessionId);
  qint64 sessionId() const { return m_sessionId; }

  int rowCount(const QModelIndex& parent = {}) const override;
  int columnCount(const QModelIndex& parent = {}) const override;
  QVariant data(const QModelIndex& index, int role = Qt::DisplayRole) const override;
  QVariant headerData(int section, Qt::Orientation orientation,
                      int role = Qt::DisplayRole) const override;
  Qt::ItemFlags flags(const QModelIndex& index) const override;
  bool setData(const QModelIndex& index, const QVariant& value, int role = Qt::EditRole) override;

  const storage::Trial& trialAt(int row) const { return m_rows.at(std::size_t(row)); }

 public slots:
  void refresh();

 signals:
  void editRejected(const QString& message);
  void trialChanged(qint64 trialId);

 private:
  storage::ClinicalRecords& m_records;
  qint64 m_sessionId = 0;
  std::vector<storage::Trial> m_rows;
};

// The computed results of one session, oldest first; read-only.
class ResultListModel : public QAbstractTableModel {
  Q_OBJECT

 public:
  enum Column {
    Computed,
    Method,
    TcDirection,
    StDirection,
    Dorsiflexion_deg,
    Plantarflexion_deg,
    Inversion_deg,
    Eversion_deg,
    Rms_mm,
    ColumnCount
  };

  explicit ResultListModel(storage::ClinicalRecords& records, QObject* parent = nullptr);

  void setSession(qint64 sessionId);

  int rowCount(const QModelIndex& parent = {}) const override;
  int columnCount(const QModelIndex& parent = {}) const override;
  QVariant data(const QModelIndex& index, int role = Qt::DisplayRole) const override;
  QVariant headerData(int section, Qt::Orientation orientation,
                      int role = Qt::DisplayRole) const override;

  const storage::Result& resultAt(int row) const { return m_rows.at(std::size_t(row)); }

 public slots:
  void refresh();

 private:
  storage::ClinicalRecords& m_records;
  qint64 m_sessionId = 0;
  std::vector<storage::Result> m_rows;
};

}  // namespace turmell::model
