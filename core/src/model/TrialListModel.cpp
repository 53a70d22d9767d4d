#include "turmell/model/TrialListModel.h"

#include <QLocale>

#include "turmell/model/LocalFormat.h"
#include "turmell/model/PatientListModel.h"

namespace turmell::model {
namespace {

// A stored instant (ms since the epoch, UTC) in the user's local time and the locale's date
// format, to the second.
QString localTime(qint64 ms) {
  const QDateTime t = QDateTime::fromMSecsSinceEpoch(ms, Qt::UTC).toLocalTime();
  return localDate(t.date()) + QLatin1Char(' ') +
         QLocale().toString(t.time(), QStringLiteral("HH:mm:ss"));
}

// Three decimals in the locale's notation; a component that rounds to zero is "0.000", never
// "-0.000".
QString component(double v) {
  const QLocale l;
  const QString text = l.toString(v, 'f', 3);
  const QString zero = l.toString(0.0, 'f', 3);
  return text == l.negativeSign() + zero ? zero : text;
}

QString direction(const Eigen::Vector3d& d) {
  // ";" between components when the decimal separator is a comma.
  const QString sep =
      QLocale().decimalPoint() == QLatin1String(",") ? QStringLiteral("; ") : QStringLiteral(", ");
  return QStringLiteral("(%1%4%2%4%3)")
      .arg(component(d.x()), component(d.y()), component(d.z()), sep);
}

QVariant optional(const std::optional<double>& v) { return v ? QVariant(*v) : QVariant(); }

}  // namespace

TrialListModel::TrialListModel(storage::ClinicalRecords& records, QObject* parent)
    : QAbstractTableModel(parent), m_records(records) {}

void TrialListModel::setSession(qint64 sessionId) {
  m_sessionId = sessionId;
  refresh();
}

void TrialListModel::refresh() {
  beginResetModel();
  m_rows = m_sessionId ? m_records.trialsOfSession(m_sessionId) : std::vector<storage::Trial>{};
  endResetModel();
}

int TrialListModel::rowCount(const QModelIndex& parent) const {
  return parent.isValid() ? 0 : int(m_rows.size());
}

int TrialListModel::columnCount(const QModelIndex& parent) const {
  return parent.isValid() ? 0 : ColumnCount;
}

QVariant TrialListModel::data(const QModelIndex& index, int role) const {
  if (!checkIndex(index, CheckIndexOption::IndexIsValid | CheckIndexOption::ParentIsInvalid))
    return {};
  const storage::Trial& t = m_rows[std::size_t(index.row())];
  if (role == RecordIdRole) return t.id;
  if (role != Qt::DisplayRole && role != Qt::EditRole && role != SortRole) return {};
  switch (index.column()) {
    case Kind:
      return storage::toString(t.kind);
    case Status:
      return storage::toString(t.status);
    case Start:
      return role == SortRole ? QVariant(t.startedAt_ms) : QVariant(localTime(t.startedAt_ms));
    case End:
      if (!t.endedAt_ms) return {};
      return role == SortRole ? QVariant(*t.endedAt_ms) : QVariant(localTime(*t.endedAt_ms));
    case Samples:
      return t.sampleCount;
    case Notes:
      return t.notes;
    default:
      return {};
  }
}

QVariant TrialListModel::headerData(int section, Qt::Orientation orientation, int role) const {
  if (orientation != Qt::Horizontal || role != Qt::DisplayRole) return {};
  switch (section) {
    case Kind:
      return tr("Trial");
    case Status:
      return tr("Status");
    case Start:
      return tr("Start");
    case End:
      return tr("End");
    case Samples:
      return tr("Samples");
    case Notes:
      return tr("Notes");
    default:
      return {};
  }
}

Qt::ItemFlags TrialListModel::flags(const QModelIndex& index) const {
  if (!index.isValid()) return Qt::NoItemFlags;
  Qt::ItemFlags f = Qt::ItemIsSelectable | Qt::ItemIsEnabled | Qt::ItemNeverHasChildren;
  const storage::Trial& t = m_rows[std::size_t(index.row())];
  const bool decided =
      t.status == storage::TrialStatus::Complete || t.status == storage::TrialStatus::Rejected;
  if (index.column() == Notes || (index.column() == Status && decided)) f |= Qt::ItemIsEditable;
  return f;
}

bool TrialListModel::setData(const QModelIndex& index, const QVariant& value, int role) {
  if (role != Qt::EditRole ||
      !checkIndex(index, CheckIndexOption::IndexIsValid | CheckIndexOption::ParentIsInvalid))
    return false;
  storage::Trial t = m_rows[std::size_t(index.row())];
  QString problem;
  if (index.column() == Status) {
    const auto s = storage::trialStatusFromString(value.toString().trimmed().toLower());
    const bool decided =
        t.status == storage::TrialStatus::Complete || t.status == storage::TrialStatus::Rejected;
    if (!s || !decided ||
        (*s != storage::TrialStatus::Complete && *s != storage::TrialStatus::Rejected))
      problem = tr("a %1 trial cannot become \"%2\"; only complete and rejected trials swap")
                    .arg(storage::toString(t.status), value.toString());
    else
      t.status = *s;
  } else if (index.column() == Notes) {
    t.notes = value.toString();
  } else {
    return false;
  }
  if (problem.isEmpty()) problem = m_records.updateTrial(t).error;
  if (!problem.isEmpty()) {
    emit editRejected(problem);
    return false;
  }
  m_rows[std::size_t(index.row())] = t;
  emit dataChanged(index, index, {Qt::DisplayRole, Qt::EditRole, SortRole});
  emit trialChanged(t.id);
  return true;
}

ResultListModel::ResultListModel(storage::ClinicalRecords& records, QObject* parent)
    : QAbstractTableModel(parent), m_records(records) {}

void ResultListModel::setSession(qint64 sessionId) {
  m_sessionId = sessionId;
  refresh();
}

void ResultListModel::refresh() {
  beginResetModel();
  m_rows = m_sessionId ? m_records.resultsOfSession(m_sessionId) : std::vector<storage::Result>{};
  endResetModel();
}

int ResultListModel::rowCount(const QModelIndex& parent) const {
  return parent.isValid() ? 0 : int(m_rows.size());
}

int ResultListModel::columnCount(const QModelIndex& parent) const {
  return parent.isValid() ? 0 : ColumnCount;
}

QVariant ResultListModel::data(const QModelIndex& index, int role) const {
  if (!checkIndex(index, CheckIndexOption::IndexIsValid | CheckIndexOption::ParentIsInvalid))
    return {};
  const storage::Result& r = m_rows[std::size_t(index.row())];
  if (role == RecordIdRole) return r.id;
  if (role != Qt::DisplayRole && role != SortRole) return {};
  switch (index.column()) {
    case Computed:
      return role == SortRole ? QVariant(r.computedAt) : QVariant(localDateTime(r.computedAt));
    case Method:
      return r.method;
    case TcDirection:
      return direction(r.tc.direction);
    case StDirection:
      return direction(r.st.direction);
    case Dorsiflexion_deg:
      return optional(r.dorsiflexion_deg);
    case Plantarflexion_deg:
      return optional(r.plantarflexion_deg);
    case Inversion_deg:
      return optional(r.inversion_deg);
    case Eversion_deg:
      return optional(r.eversion_deg);
    case Rms_mm:
      return optional(r.rms_mm);
    default:
      return {};
  }
}

QVariant ResultListModel::headerData(int section, Qt::Orientation orientation, int role) const {
  if (orientation != Qt::Horizontal || role != Qt::DisplayRole) return {};
  switch (section) {
    case Computed:
      return tr("Computed");
    case Method:
      return tr("Method");
    case TcDirection:
      return tr("TC axis direction");
    case StDirection:
      return tr("ST axis direction");
    case Dorsiflexion_deg:
      return tr("Dorsiflexion (°)");
    case Plantarflexion_deg:
      return tr("Plantarflexion (°)");
    case Inversion_deg:
      return tr("Inversion (°)");
    case Eversion_deg:
      return tr("Eversion (°)");
    case Rms_mm:
      return tr("RMS (mm)");
    default:
      return {};
  }
}

}  // namespace turmell::model
