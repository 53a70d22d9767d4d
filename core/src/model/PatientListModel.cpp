#include "turmell/model/PatientListModel.h"

#include <QLocale>
#include <QLoggingCategory>
#include <cmath>

#include "turmell/model/LocalFormat.h"
#include "turmell/storage/SearchText.h"

Q_LOGGING_CATEGORY(lcModel, "turmell.model")

namespace turmell::model {
namespace {

QVariant optional(const std::optional<double>& v) { return v ? QVariant(*v) : QVariant(); }

// Parses a number typed into a cell; empty text clears the value.
bool parseOptional(const QVariant& value, std::optional<double>* out) {
  if (value.isNull() || value.toString().trimmed().isEmpty()) {
    out->reset();
    return true;
  }
  bool ok = false;
  const double v = value.toString().trimmed().toDouble(&ok);
  if (!ok || !std::isfinite(v)) return false;
  *out = v;
  return true;
}

}  // namespace

PatientListModel::PatientListModel(storage::ClinicalRecords& records, QObject* parent)
    : QAbstractTableModel(parent), m_records(records) {
  refresh();
}

void PatientListModel::refresh() {
  beginResetModel();
  m_rows = m_records.patients();
  endResetModel();
}

int PatientListModel::rowCount(const QModelIndex& parent) const {
  return parent.isValid() ? 0 : int(m_rows.size());
}

int PatientListModel::columnCount(const QModelIndex& parent) const {
  return parent.isValid() ? 0 : ColumnCount;
}

QVariant PatientListModel::data(const QModelIndex& index, int role) const {
  if (!checkIndex(index, CheckIndexOption::IndexIsValid | CheckIndexOption::ParentIsInvalid))
    return {};
  const storage::Patient& p = m_rows[std::size_t(index.row())];
  if (role == RecordIdRole) return p.id;
  // Archived patients stay in the list (their records are kept), marked.
  if (role != Qt::DisplayRole && role != Qt::EditRole && role != SortRole) return {};
  switch (index.column()) {
    case Identifier:
      return p.identifier;
    case Name:
      if (role == Qt::DisplayRole && p.archivedAt.isValid()) return tr("%1 (archived)").arg(p.name);
      return p.name;
    case BirthDate:
      if (role == SortRole || role == Qt::EditRole) return p.birthDate;
      // Shown in the locale's short date with the whole year (a two-digit year is ambiguous
      // for a birth date); sorted and edited as the date itself.
      return p.birthDate.isValid() ? localDate(p.birthDate) : QString();
    case Sex:
      return storage::toString(p.sex);
    case Height_mm:
      return optional(p.height_mm);
    case Weight_kg:
      return optional(p.weight_kg);
    case Notes:
      return p.notes;
    default:
      return {};
  }
}

QVariant PatientListModel::headerData(int section, Qt::Orientation orientation, int role) const {
  if (orientation != Qt::Horizontal || role != Qt::DisplayRole) return {};
  switch (section) {
    case Identifier:
      return tr("Identifier");
    case Name:
      return tr("Name");
    case BirthDate:
      return tr("Birth date");
    case Sex:
      return tr("Sex");
    case Height_mm:
      return tr("Height (mm)");
    case Weight_kg:
      return tr("Weight (kg)");
    case Notes:
      return tr("Notes");
    default:
      return {};
  }
}

Qt::ItemFlags PatientListModel::flags(const QModelIndex& index) const {
  if (!index.isValid()) return Qt::NoItemFlags;
  return Qt::ItemIsSelectable | Qt::ItemIsEnabled | Qt::ItemIsEditable | Qt::ItemNeverHasChildren;
}

bool PatientListModel::setData(const QModelIndex& index, const QVariant& value, int role) {
  if (role != Qt::EditRole ||
      !checkIndex(index, CheckIndexOption::IndexIsValid | CheckIndexOption::ParentIsInvalid))
    return false;
  storage::Patient p = m_rows[std::size_t(index.row())];
  QString problem;
  switch (index.column()) {
    case Identifier:
      p.identifier = value.toString();
      break;
    case Name:
      p.name = value.toString();
      break;
    case BirthDate: {
      QDate d = value.toDate();
      if (!d.isValid() && !value.toString().trimmed().isEmpty()) {
        d = QDate::fromString(value.toString().trimmed(), Qt::ISODate);
        if (!d.isValid()) problem = tr("\"%1\" is not a date (YYYY-MM-DD)").arg(value.toString());
      }
      p.birthDate = d;
      break;
    }
    case Sex: {
      const auto s = storage::sexFromString(value.toString().trimmed().toLower());
      if (!s)
        problem =
            tr("sex must be female, male, other or unknown, not \"%1\"").arg(value.toString());
      else
        p.sex = *s;
      break;
    }
    case Height_mm:
      if (!parseOptional(value, &p.height_mm))
        problem = tr("\"%1\" is not a height in mm").arg(value.toString());
      break;
    case Weight_kg:
      if (!parseOptional(value, &p.weight_kg))
        problem = tr("\"%1\" is not a weight in kg").arg(value.toString());
      break;
    case Notes:
      p.notes = value.toString();
      break;
    default:
      return false;
  }
  if (problem.isEmpty()) problem = storage::validate(p);
  if (problem.isEmpty()) {
    const storage::WriteResult w = m_records.updatePatient(p);
    problem = w.error;
  }
  if (!problem.isEmpty()) {
    qCInfo(lcModel).noquote() << "patient edit refused:" << problem;
    emit editRejected(problem);
    return false;
  }
  m_rows[std::size_t(index.row())] = p;
  emit dataChanged(index, index, {Qt::DisplayRole, Qt::EditRole, SortRole});
  emit patientChanged(p.id);
  return true;
}

bool PatientListModel::removeRows(int row, int count, const QModelIndex& parent) {
  if (parent.isValid() || row < 0 || count <= 0 || row + count > rowCount()) return false;
  for (int i = row + count - 1; i >= row; --i) {
    const qint64 id = m_rows[std::size_t(i)].id;
    const storage::WriteResult w = m_records.removePatient(id);
    if (!w) {
      emit editRejected(w.error);
      return false;
    }
    beginRemoveRows({}, i, i);
    m_rows.erase(m_rows.begin() + i);
    endRemoveRows();
    emit patientChanged(id);
  }
  return true;
}

storage::WriteResult PatientListModel::addPatient(const storage::Patient& patient) {
  const storage::WriteResult w = m_records.addPatient(patient);
  if (!w) {
    emit editRejected(w.error);
    return w;
  }
  storage::Patient stored = patient;
  stored.id = w.id;
  if (auto fresh = m_records.patient(w.id)) stored = *fresh;
  const int row = int(m_rows.size());
  beginInsertRows({}, row, row);
  m_rows.push_back(stored);
  endInsertRows();
  emit patientChanged(w.id);
  return w;
}

int PatientListModel::rowOf(qint64 patientId) const {
  for (std::size_t i = 0; i < m_rows.size(); ++i)
    if (m_rows[i].id == patientId) return int(i);
  return -1;
}

PatientFilterModel::PatientFilterModel(QObject* parent) : QSortFilterProxyModel(parent) {
  setSortRole(SortRole);
  setSortCaseSensitivity(Qt::CaseInsensitive);
}

void PatientFilterModel::setSearchText(const QString& text) {
  if (text == m_search) return;
  m_search = text;
#if QT_VERSION >= QT_VERSION_CHECK(6, 0, 0)
  invalidateFilter();
#endif
}

bool PatientFilterModel::filterAcceptsRow(int sourceRow, const QModelIndex& sourceParent) const {
  const QString needle = m_search.trimmed();
  if (needle.isEmpty()) return true;
  const QAbstractItemModel* source = sourceModel();
  for (int column : {PatientListModel::Name, PatientListModel::Identifier}) {
    const QString text = source->index(sourceRow, column, sourceParent).data().toString();
    if (storage::matchesSearch(text, needle)) return true;
  }
  return false;
}

}  // namespace turmell::model
