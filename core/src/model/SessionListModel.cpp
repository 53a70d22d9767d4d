#include "turmell/model/SessionListModel.h"

#include <QLocale>

#include "turmell/model/LocalFormat.h"
#include "turmell/model/PatientListModel.h"

namespace turmell::model {

SessionListModel::SessionListModel(storage::ClinicalRecords& records, QObject* parent)
    : QAbstractTableModel(parent), m_records(records) {}

void SessionListModel::setPatient(qint64 patientId) {
  m_patientId = patientId;
  refresh();
}

void SessionListModel::refresh() {
  beginResetModel();
  m_rows = m_patientId ? m_records.sessionsOfPatient(m_patientId) : std::vector<storage::Session>{};
  m_trialCounts.clear();
  for (const storage::Session& s : m_rows)
    m_trialCounts.push_back(int(m_records.trialsOfSession(s.id).size()));
  m_examiners.clear();
  for (const storage::Examiner& e : m_records.examiners()) m_examiners.insert(e.id, e.name);
  m_devices.clear();
  for (const storage::Device& d : m_records.devices()) m_devices.insert(d.id, d.serial);
  endResetModel();
}

int SessionListModel::rowCount(const QModelIndex& parent) const {
  return parent.isValid() ? 0 : int(m_rows.size());
}

int SessionListModel::columnCount(const QModelIndex& parent) const {
  return parent.isValid() ? 0 : ColumnCount;
}

QVariant SessionListModel::data(const QModelIndex& index, int role) const {
  if (!checkIndex(index, CheckIndexOption::IndexIsValid | CheckIndexOption::ParentIsInvalid))
    return {};
  const storage::Session& s = m_rows[std::size_t(index.row())];
  if (role == RecordIdRole) return s.id;
  if (role != Qt::DisplayRole && role != Qt::EditRole && role != SortRole) return {};
  switch (index.column()) {
    case Date:
      if (role == SortRole) return s.startedAt;
      // Stored in UTC; shown in the user's local time and the locale's format.
      return localDateTime(s.startedAt);
    case Side:
      return storage::toString(s.side);
    case Examiner:
      return s.examinerId ? m_examiners.value(*s.examinerId) : QString();
    case Device:
      return s.deviceId ? m_devices.value(*s.deviceId) : QString();
    case Trials:
      return m_trialCounts[std::size_t(index.row())];
    case Notes:
      return s.notes;
    default:
      return {};
  }
}

QVariant SessionListModel::headerData(int section, Qt::Orientation orientation, int role) const {
  if (orientation != Qt::Horizontal || role != Qt::DisplayRole) return {};
  switch (section) {
    case Date:
      return tr("Date");
    case Side:
      return tr("Side");
    case Examiner:
      return tr("Examiner");
    case Device:
      return tr("Device");
    case Trials:
      return tr("Trials");
    case Notes:
      return tr("Notes");
    default:
      return {};
  }
}

Qt::ItemFlags SessionListModel::flags(const QModelIndex& index) const {
  if (!index.isValid()) return Qt::NoItemFlags;
  Qt::ItemFlags f = Qt::ItemIsSelectable | Qt::ItemIsEnabled | Qt::ItemNeverHasChildren;
  if (index.column() == Side || index.column() == Notes) f |= Qt::ItemIsEditable;
  return f;
}

bool SessionListModel::setData(const QModelIndex& index, const QVariant& value, int role) {
  if (role != Qt::EditRole ||
      !checkIndex(index, CheckIndexOption::IndexIsValid | CheckIndexOption::ParentIsInvalid))
    return false;
  storage::Session s = m_rows[std::size_t(index.row())];
  QString problem;
  if (index.column() == Side) {
    const auto side = storage::sideFromString(value.toString().trimmed().toLower());
    if (!side)
      problem = tr("the side must be left or right, not \"%1\"").arg(value.toString());
    else
      s.side = *side;
  } else if (index.column() == Notes) {
    s.notes = value.toString();
  } else {
    return false;
  }
  if (problem.isEmpty()) problem = m_records.updateSession(s).error;
  if (!problem.isEmpty()) {
    emit editRejected(problem);
    return false;
  }
  m_rows[std::size_t(index.row())] = s;
  emit dataChanged(index, index, {Qt::DisplayRole, Qt::EditRole, SortRole});
  emit sessionChanged(s.id);
  return true;
}

storage::WriteResult SessionListModel::addSession(const storage::Session& session) {
  storage::Session s = session;
  if (s.patientId == 0) s.patientId = m_patientId;
  const storage::WriteResult w = m_records.addSession(s);
  if (!w) {
    emit editRejected(w.error);
    return w;
  }
  if (s.patientId == m_patientId) refresh();
  emit sessionChanged(w.id);
  return w;
}

}  // namespace turmell::model
