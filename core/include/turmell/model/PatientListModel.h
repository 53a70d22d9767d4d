#pragma once

#include <QAbstractTableModel>
#include <QSortFilterProxyModel>
#include <vector>

#include "turmell/storage/ClinicalRecords.h"

// Qt item models over the clinical records, for the UI to use directly. Edits are validated
// (storage::validate) and written through the audited repository; a refused edit leaves the
// model unchanged and emits editRejected() with a one-line message.
namespace turmell::model {

// Extra roles shared by the record models.
enum Role {
  RecordIdRole = Qt::UserRole + 1,  // the row's database id (qint64)
  SortRole,                         // numbers as numbers, dates as dates
};

// All patients, one row each. Columns below; heights in mm, weights in kg.
class PatientListModel : public QAbstractTableModel {
  Q_OBJECT

 public:
  enum Column { Identifier, Name, BirthDate, Sex, Height_mm, Weight_kg, Notes, ColumnCount };

  explicit PatientListModel(storage::ClinicalRecords& records, QObject* parent = nullptr);

  int rowCount(const QModelIndex& parent = {}) const override;
  int columnCount(const QModelIndex& parent = {}) const override;
  QVariant data(const QModelIndex& index, int role = Qt::DisplayRole) const override;
  QVariant headerData(int section, Qt::Orientation orientation,
                      int role = Qt::DisplayRole) const override;
  Qt::ItemFlags flags(const QModelIndex& index) const override;
  bool setData(const QModelIndex& index, const QVariant& value, int role = Qt::EditRole) override;
  bool removeRows(int row, int count, const QModelIndex& parent = {}) override;

  // Adds a patient (validated, audited); the new row appears in the model.
  storage::WriteResult addPatient(const storage::Patient& patient);
  const storage::Patient& patientAt(int row) const { return m_rows.at(std::size_t(row)); }
  int rowOf(qint64 patientId) const;  // -1 if absent

 public slots:
  void refresh();  // reload from the database (another workstation may have written)

 signals:
  void editRejected(const QString& message);
  void patientChanged(qint64 patientId);

 private:
  storage::ClinicalRecords& m_records;
  std::vector<storage::Patient> m_rows;
};

// Search and sort over a PatientListModel: rows whose name or identifier contains the search
// text (ignoring case); sorting by SortRole.
class PatientFilterModel : public QSortFilterProxyModel {
  Q_OBJECT

 public:
  explicit PatientFilterModel(QObject* parent = nullptr);
  void setSearchText(const QString& text);
  QString searchText() const { return m_search; }

 protected:
  bool filterAcceptsRow(int sourceRow, const QModelIndex& sourceParent) const override;

 private:
  QString m_search;
};

}  // namespace turmell::model
