#include "turmell/storage/ClinicalRecords.h"

#include <QSqlQuery>

#include "RecordRows.h"
#include "SqlUtil.h"

// The results of a session's analyses, in the columns of schemas 5 and 7.
namespace turmell::storage {

namespace {

// The columns of schema 5, in bind and read order.
const char* kResultColumnsV5 =
    "tc_moment_x_mm, tc_moment_y_mm, tc_moment_z_mm, tc_sagittal_point_valid, tc_identifiable, "
    "tc_reason, tc_range_deg, st_moment_x_mm, st_moment_y_mm, st_moment_z_mm, "
    "st_sagittal_point_valid, st_identifiable, st_reason, st_range_deg, dorsiflexion_ci95_deg, "
    "plantarflexion_ci95_deg, inversion_ci95_deg, eversion_ci95_deg, sigma_mm, "
    "solver_converged, solver_iterations, solver_starts, solver_best_start, "
    "solver_final_cost_mm2, solver_covariance_ok, solver_termination, neutral_samples, "
    "flexion_samples, inversion_samples, registration_id, calibration_id";
constexpr int kResultColumnsV5Count = 31;

// The columns of schema 7, in bind and read order: per axis the upper triangle of the direction
// covariance.
const char* kResultColumnsV7 =
    ", tc_dir_cov_xx_rad2, tc_dir_cov_xy_rad2, tc_dir_cov_xz_rad2, tc_dir_cov_yy_rad2, "
    "tc_dir_cov_yz_rad2, tc_dir_cov_zz_rad2, st_dir_cov_xx_rad2, st_dir_cov_xy_rad2, "
    "st_dir_cov_xz_rad2, st_dir_cov_yy_rad2, st_dir_cov_yz_rad2, st_dir_cov_zz_rad2";
constexpr int kResultColumnsV7Count = 12;
constexpr int kCovarianceEntries[6][2] = {{0, 0}, {0, 1}, {0, 2}, {1, 1}, {1, 2}, {2, 2}};

void bindResultV7(QSqlQuery& q, const Result& res) {
  for (const AxisResult* a : {&res.tc, &res.st})
    for (const auto& e : kCovarianceEntries)
      q.addBindValue(a->directionCovariance_rad2
                         ? QVariant((*a->directionCovariance_rad2)(e[0], e[1]))
                         : QVariant());
}

// Reads the schema 7 columns starting at column `c`; a covariance with any NULL entry is none.
void readResultV7(const QSqlQuery& q, int c, Result& r) {
  for (AxisResult* a : {&r.tc, &r.st}) {
    Eigen::Matrix3d m;
    bool complete = true;
    for (const auto& e : kCovarianceEntries) {
      const QVariant v = q.value(c++);
      if (v.isNull()) complete = false;
      m(e[0], e[1]) = m(e[1], e[0]) = v.toDouble();
    }
    if (complete) a->directionCovariance_rad2 = m;
  }
}

QVariant optBool(const std::optional<bool>& b) { return b ? QVariant(*b ? 1 : 0) : QVariant(); }

std::optional<bool> boolAt(const QVariant& v) {
  if (v.isNull()) return std::nullopt;
  return v.toLongLong() != 0;
}

void bindResultV5(QSqlQuery& q, const Result& res) {
  for (const AxisResult* a : {&res.tc, &res.st}) {
    for (int i = 0; i < 3; ++i)
      q.addBindValue(a->plucker ? QVariant((*a->plucker)[3 + i]) : QVariant());
    q.addBindValue(optBool(a->sagittalPointValid));
    q.addBindValue(optBool(a->identifiable));
    q.addBindValue(sql::textOrNull(a->reason));
    q.addBindValue(sql::opt(a->range_deg));
  }
  q.addBindValue(sql::opt(res.dorsiflexionCi95_deg));
  q.addBindValue(sql::opt(res.plantarflexionCi95_deg));
  q.addBindValue(sql::opt(res.inversionCi95_deg));
  q.addBindValue(sql::opt(res.eversionCi95_deg));
  q.addBindValue(sql::opt(res.sigma_mm));
  const std::optional<SolverSummary>& s = res.solver;
  q.addBindValue(s ? QVariant(s->converged ? 1 : 0) : QVariant());
  q.addBindValue(s ? QVariant(s->iterations) : QVariant());
  q.addBindValue(s ? QVariant(s->startsTried) : QVariant());
  q.addBindValue(s ? QVariant(s->bestStart) : QVariant());
  q.addBindValue(s ? QVariant(s->finalCost_mm2) : QVariant());
  q.addBindValue(s ? QVariant(s->covarianceOk ? 1 : 0) : QVariant());
  q.addBindValue(s ? sql::textOrNull(s->termination) : QVariant());
  q.addBindValue(sql::opt(res.neutralSamples));
  q.addBindValue(sql::opt(res.flexionSamples));
  q.addBindValue(sql::opt(res.inversionSamples));
  q.addBindValue(sql::opt(res.registrationId));
  q.addBindValue(sql::opt(res.calibrationId));
}

// Reads the schema 5 columns starting at column `c`.
void readResultV5(const QSqlQuery& q, int c, Result& r) {
  for (AxisResult* a : {&r.tc, &r.st}) {
    if (!q.value(c).isNull()) {
      Eigen::Matrix<double, 6, 1> p;
      p << a->direction, rows::vectorAt(q, c);
      a->plucker = p;
    }
    a->sagittalPointValid = boolAt(q.value(c + 3));
    a->identifiable = boolAt(q.value(c + 4));
    a->reason = q.value(c + 5).toString();
    a->range_deg = sql::optDouble(q.value(c + 6));
    c += 7;
  }
  r.dorsiflexionCi95_deg = sql::optDouble(q.value(c));
  r.plantarflexionCi95_deg = sql::optDouble(q.value(c + 1));
  r.inversionCi95_deg = sql::optDouble(q.value(c + 2));
  r.eversionCi95_deg = sql::optDouble(q.value(c + 3));
  r.sigma_mm = sql::optDouble(q.value(c + 4));
  c += 5;
  if (!q.value(c).isNull()) {
    SolverSummary s;
    s.converged = q.value(c).toLongLong() != 0;
    s.iterations = q.value(c + 1).toInt();
    s.startsTried = q.value(c + 2).toInt();
    s.bestStart = q.value(c + 3).toInt();
    s.finalCost_mm2 = q.value(c + 4).toDouble();
    s.covarianceOk = q.value(c + 5).toLongLong() != 0;
    s.termination = q.value(c + 6).toString();
    r.solver = s;
  }
  c += 7;
  r.neutralSamples = sql::optInt(q.value(c));
  r.flexionSamples = sql::optInt(q.value(c + 1));
  r.inversionSamples = sql::optInt(q.value(c + 2));
  r.registrationId = sql::optInt(q.value(c + 3));
  r.calibrationId = sql::optInt(q.value(c + 4));
}

}  // namespace

WriteResult ClinicalRecords::addResult(const Result& res) {
  WriteResult r;
  if (res.sessionId <= 0) return {0, QStringLiteral("the result has no session")};
  if (res.method.isEmpty()) return {0, QStringLiteral("the result names no method")};
  m_db.write(
      [&](QSqlDatabase& db, QString* error) {
        QSqlQuery q(db);
        q.prepare(
            QStringLiteral(
                "INSERT INTO results (session_id, computed_at, method, software_version, "
                "parameters, "
                "frame, tc_point_x_mm, tc_point_y_mm, tc_point_z_mm, tc_dir_x, tc_dir_y, tc_dir_z, "
                "tc_direction_ci95_deg, tc_point_ci95_mm, st_point_x_mm, st_point_y_mm, "
                "st_point_z_mm, st_dir_x, st_dir_y, st_dir_z, st_direction_ci95_deg, "
                "st_point_ci95_mm, dorsiflexion_deg, plantarflexion_deg, inversion_deg, "
                "eversion_deg, rms_mm, %1%3) VALUES (?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, "
                "?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?%2) RETURNING id")
                .arg(QLatin1String(kResultColumnsV5),
                     QStringLiteral(", ?").repeated(kResultColumnsV5Count + kResultColumnsV7Count),
                     QLatin1String(kResultColumnsV7)));
        q.addBindValue(res.sessionId);
        q.addBindValue(rows::isoDateTime(
            res.computedAt.isValid() ? res.computedAt : QDateTime::currentDateTimeUtc()));
        q.addBindValue(res.method);
        q.addBindValue(res.softwareVersion);
        q.addBindValue(sql::textOrNull(res.parameters));
        q.addBindValue(res.frame);
        for (const AxisResult* a : {&res.tc, &res.st}) {
          rows::bindVector(q, a->point_mm);
          rows::bindVector(q, a->direction);
          q.addBindValue(sql::opt(a->directionCi95_deg));
          q.addBindValue(sql::opt(a->pointCi95_mm));
        }
        q.addBindValue(sql::opt(res.dorsiflexion_deg));
        q.addBindValue(sql::opt(res.plantarflexion_deg));
        q.addBindValue(sql::opt(res.inversion_deg));
        q.addBindValue(sql::opt(res.eversion_deg));
        q.addBindValue(sql::opt(res.rms_mm));
        bindResultV5(q, res);
        bindResultV7(q, res);
        if (rows::insertReturningId(q, &r.id, error)) return true;
        *error = rows::explain(*error, QStringLiteral("the result"));
        return false;
      },
      &r.error);
  return r;
}

namespace {

const char* kResultColumns =
    "id, session_id, computed_at, method, software_version, parameters, frame, tc_point_x_mm, "
    "tc_point_y_mm, tc_point_z_mm, tc_dir_x, tc_dir_y, tc_dir_z, tc_direction_ci95_deg, "
    "tc_point_ci95_mm, st_point_x_mm, st_point_y_mm, st_point_z_mm, st_dir_x, st_dir_y, "
    "st_dir_z, st_direction_ci95_deg, st_point_ci95_mm, dorsiflexion_deg, plantarflexion_deg, "
    "inversion_deg, eversion_deg, rms_mm, ";

Result resultFrom(const QSqlQuery& q) {
  Result r;
  r.id = q.value(0).toLongLong();
  r.sessionId = q.value(1).toLongLong();
  r.computedAt = rows::fromIso(q.value(2));
  r.method = q.value(3).toString();
  r.softwareVersion = q.value(4).toString();
  r.parameters = q.value(5).toString();
  r.frame = q.value(6).toString();
  int c = 7;
  for (AxisResult* a : {&r.tc, &r.st}) {
    a->point_mm = rows::vectorAt(q, c);
    a->direction = rows::vectorAt(q, c + 3);
    a->directionCi95_deg = sql::optDouble(q.value(c + 6));
    a->pointCi95_mm = sql::optDouble(q.value(c + 7));
    c += 8;
  }
  r.dorsiflexion_deg = sql::optDouble(q.value(23));
  r.plantarflexion_deg = sql::optDouble(q.value(24));
  r.inversion_deg = sql::optDouble(q.value(25));
  r.eversion_deg = sql::optDouble(q.value(26));
  r.rms_mm = sql::optDouble(q.value(27));
  readResultV5(q, 28, r);
  readResultV7(q, 28 + kResultColumnsV5Count, r);
  return r;
}

}  // namespace

std::optional<Result> ClinicalRecords::result(qint64 id) {
  m_lastReadError.clear();
  QSqlQuery q(m_db.connection());
  q.prepare(QStringLiteral("SELECT %1%2%3 FROM results WHERE id = ?")
                .arg(QLatin1String(kResultColumns), QLatin1String(kResultColumnsV5),
                     QLatin1String(kResultColumnsV7)));
  q.addBindValue(id);
  if (!readQuery(q)) {
    return std::nullopt;
  }
  if (!q.next()) return std::nullopt;
  return resultFrom(q);
}

std::vector<Result> ClinicalRecords::resultsOfSession(qint64 sessionId) {
  m_lastReadError.clear();
  std::vector<Result> out;
  QSqlQuery q(m_db.connection());
  q.prepare(
      QStringLiteral("SELECT %1%2%3 FROM results WHERE session_id = ? ORDER BY computed_at, id")
          .arg(QLatin1String(kResultColumns), QLatin1String(kResultColumnsV5),
               QLatin1String(kResultColumnsV7)));
  q.addBindValue(sessionId);
  if (!readQuery(q)) {
    return out;
  }
  while (q.next()) out.push_back(resultFrom(q));
  return out;
}

}  // namespace turmell::storage
