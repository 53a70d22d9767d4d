#include "SessionController.h"

#include <QFutureWatcher>
#include <QtConcurrent>
#include <algorithm>
#include <cmath>

#include "EnumMapping.h"
#include "WorkerPriority.h"
#include "turmell/Version.h"
#include "turmell/analysis/Manifold.h"
#include "turmell/analysis/TwoAxisModel.h"
#include "turmell/ui/ManifoldChart.h"
#include "turmell/ui/ManifoldSurfaceView.h"
#include "turmell/ui/NoticeBar.h"
#include "turmell/ui/ReportView.h"
#include "turmell/ui/ResultsView.h"

// Analysis and results: the fit off the GUI thread, the result shown (this side, the other side,
// a stored one from the history) and the geodesic on the manifold chart.
namespace turmell::app {

Q_LOGGING_CATEGORY(lcResults, "turmell.gui.results")

void SessionController::showStoredResult(qint64 id) {
  if (!m_records || !m_workspace) return;
  const storage::Result* result = nullptr;
  for (const storage::Result& r : m_workspace->results)
    if (r.id == id) result = &r;
  if (!result) return;
  // The tables at once; the chart and the surface (θ by inverse kinematics of every pose) from
  // a worker. The poses are read here, on the thread that owns the connection.
  ui::ResultsView* view = m_window.resultsView();
  ui::AnalysisResult shown = toUi(*result);
  const std::optional<storage::Result> other = otherSideResult();
  shown.clinical = clinicalFor(*result, other);
  view->setResult(shown);
  std::vector<ui::ResultHistoryEntry> history;
  for (const storage::Result& r : m_workspace->results)
    history.push_back({r.id, r.computedAt, r.softwareVersion, r.method});
  view->setHistory(history, id);
  showOtherSide(other);
  m_window.reportView()->setExportEnabled(true);
  if (id == m_workspace->newestResult()->id) showReportPreview();
  const storage::DatabaseConfig config = m_databaseConfig;
  const qint64 sessionId = m_workspace->session.id;
  const quint64 generation = m_generation;
  auto* watcher = new QFutureWatcher<PreparedResult>(this);
  connect(watcher, &QFutureWatcher<PreparedResult>::finished, this, [this, watcher] {
    const PreparedResult prepared = watcher->result();
    watcher->deleteLater();
    if (prepared.generation != m_generation) return;  // another session is on screen
    applyPrepared(prepared);
  });
  watcher->setFuture(
      QtConcurrent::run(&m_background, [stored = *result, config, sessionId, generation] {
        runBelowGuiPriority();
        const session::SessionInput input = readInputOffGuiThread(config, sessionId);
        if (!input.ok()) qCWarning(lcResults) << "stored result without its poses:" << input.error;
        PreparedResult p = prepareStored(stored, input);
        p.generation = generation;
        return p;
      }));
}

void SessionController::applyPrepared(const PreparedResult& prepared) {
  ui::ResultsView* view = m_window.resultsView();
  ui::AnalysisResult shown = prepared.shown;
  const std::optional<storage::Result> other = otherSideResult();
  if (m_workspace) {
    for (const storage::Result& r : m_workspace->results)
      if (r.id == shown.resultId) shown.clinical = clinicalFor(r, other);
  }
  view->setResult(shown);
  view->chart()->clearPicks();
  view->chart()->setData(prepared.chart);
  view->surface()->setData(prepared.surface);
  m_model = prepared.model;
  std::optional<ui::AxisLine> tc, st;
  if (prepared.model) {
    tc = ui::AxisLine{prepared.model->tc.point_mm, prepared.model->tc.direction};
    st = ui::AxisLine{prepared.model->st.point_mm, prepared.model->st.direction};
  }
  std::optional<Eigen::Vector3d> mmp, mlp;
  if (m_workspace && m_workspace->registration) {
    mmp = m_workspace->registration->mmp_mm;
    mlp = m_workspace->registration->mlp_mm;
  }
  QMetaObject::invokeMethod(m_worker,
                            [w = m_worker, mmp, mlp, tc, st] { w->setOverlay(mmp, mlp, tc, st); });
  showOtherSide(other);
  emit resultShown(prepared.shown.resultId);
}

std::optional<storage::Result> SessionController::otherSideResult() const {
  // The newest result of the patient's sessions of the other ankle.
  if (!m_records || !m_workspace) return std::nullopt;
  std::optional<storage::Result> other;
  for (const storage::Session& s : m_records->sessionsOfPatient(m_workspace->patient.id)) {
    if (s.side == m_workspace->session.side) continue;
    for (const storage::Result& r : m_records->resultsOfSession(s.id))
      if (!other || r.computedAt > other->computedAt) other = r;
  }
  return other;
}

ui::ClinicalView SessionController::clinicalFor(const storage::Result& result,
                                                const std::optional<storage::Result>& other) const {
  return clinicalView(result, m_workspace->session.side, other, m_workspace->patient.involvedSide);
}

void SessionController::showOtherSide(const std::optional<storage::Result>& other) {
  // Left/right: the newest result of the patient's sessions of the other ankle.
  if (!m_records || !m_workspace || !m_window.resultsView()->hasResult()) return;
  std::optional<ui::AnalysisResult> otherShown;
  if (other) {
    otherShown = toUi(*other);
    otherShown->clinical =
        clinicalView(*other,
                     m_workspace->session.side == storage::Side::Left ? storage::Side::Right
                                                                      : storage::Side::Left,
                     std::nullopt, std::nullopt);
  }
  m_window.resultsView()->setOtherSide(toUi(m_workspace->session.side), otherShown);
}

void SessionController::analyse(analysis::FitMethod method, bool comparison) {
  if (m_fit.isRunning()) return;
  // session::analyseSession split across threads: a worker reads the stored poses of the
  // session's accepted trials on a connection of its own (with their IMU checks) and fits them;
  // showResult stores the result, on the GUI thread that owns the database connection. Without a
  // database the in-memory poses of the accepted trials are fitted and nothing is stored.
  std::optional<session::SessionInput> given;
  if (!m_records || !m_workspace) {
    if (m_accepted.empty()) {
      m_window.notice()->showNotice(tr("No accepted trials in this session yet: capture first."),
                                    ui::NoticeBar::Level::Info);
      return;
    }
    given.emplace();
    given->poses = m_accepted;
  }
  m_cancelFit = false;
  m_fitProgress_permille = 0;
  m_fitIsComparison = comparison;
  m_window.resultsView()->setFitProgress(0.0);
  analysis::FitOptions options;
  options.method = method;
  options.progress = [this](double fraction, const QString&) {
    m_fitProgress_permille = static_cast<int>(fraction * 1000.0);
    return !m_cancelFit.load();
  };
  m_fitSessionId = m_workspace ? m_workspace->session.id : 0;
  // The worker fits and then prepares everything heavy the views need (prepareFit), so the
  // GUI thread only copies finished data into them.
  const quint64 generation = m_generation;
  const storage::DatabaseConfig config = m_databaseConfig;
  const qint64 sessionId = m_fitSessionId;
  m_fit.setFuture(QtConcurrent::run(&m_background, [given, config, sessionId, options, comparison,
                                                    generation] {
    runBelowGuiPriority();
    const session::SessionInput input = given ? *given : readInputOffGuiThread(config, sessionId);
    PreparedResult p;
    if (!input.ok()) {
      p.inputProblem = input.error;
    } else if (input.poses.empty()) {
      p.inputProblem =
          SessionController::tr("No accepted trials in this session yet: capture first.");
      p.inputProblemIsInfo = true;
    } else {
      p = prepareFit(analysis::fitAnkleAxes(input.poses, options), input, options, comparison);
    }
    p.generation = generation;
    return p;
  }));
}

void SessionController::onFitDone() {
  const PreparedResult prepared = m_fit.result();
  if (prepared.generation != m_generation) return;  // fitted for a session no longer shown
  m_window.resultsView()->setFitProgress(std::nullopt);
  if (!prepared.inputProblem.isEmpty()) {
    m_window.notice()->showNotice(prepared.inputProblem, prepared.inputProblemIsInfo
                                                             ? ui::NoticeBar::Level::Info
                                                             : ui::NoticeBar::Level::Error);
    if (m_demo) emit demoFinished(false);
    return;
  }
  if (!prepared.fit || !prepared.fit->ok()) {
    m_window.notice()->showNotice(
        prepared.fit && prepared.fit->status == analysis::FitStatus::Cancelled
            ? tr("The fit was cancelled.")
            : tr("The fit failed: %1").arg(prepared.fit ? prepared.fit->message : QString()),
        ui::NoticeBar::Level::Warning);
    if (m_demo) emit demoFinished(false);
    return;
  }
  showResult(prepared, m_fitIsComparison);
}

void SessionController::showResult(const PreparedResult& prepared, bool comparison) {
  ui::ResultsView* view = m_window.resultsView();
  if (comparison) {
    view->setComparisonMethodResult(prepared.shown);
    return;
  }
  PreparedResult shown = prepared;
  // The result is part of the session's record: what session::analyseSession stores. Earlier
  // results stay, listed in the history.
  if (m_records && m_workspace && prepared.toStore && m_fitSessionId == m_workspace->session.id) {
    const storage::WriteResult w = m_records->addResult(*prepared.toStore);
    if (!w) {
      m_window.notice()->showNotice(w.error, ui::NoticeBar::Level::Error);
    } else {
      shown.shown.resultId = w.id;
      shown.shown.computedAt = prepared.toStore->computedAt;
      shown.shown.softwareVersion = prepared.toStore->softwareVersion;
      refreshWorkspace();
      refreshProgress();
      std::vector<ui::ResultHistoryEntry> history;
      for (const storage::Result& r : m_workspace->results)
        history.push_back({r.id, r.computedAt, r.softwareVersion, r.method});
      view->setHistory(history, w.id);
    }
  }
  applyPrepared(shown);
  m_window.reportView()->setExportEnabled(true);
  showReportPreview();

  if (m_demo) {
    m_window.showView(ui::MainWindow::View::Results);
    // Show a geodesic across the visited region, as a physiotherapist's two clicks would: from
    // the extreme flexion sample to the extreme inversion sample of the trials.
    ui::ManifoldChart* c = view->chart();
    if (prepared.demoPickFlexion_deg && prepared.demoPickInversion_deg) {
      c->pick(*prepared.demoPickFlexion_deg);
      c->pick(*prepared.demoPickInversion_deg);
    } else {
      emit demoFinished(true);  // no trajectories of both kinds: nothing to click
    }
  }
}

void SessionController::showGeodesic(const QPointF& from, const QPointF& to) {
  if (!m_model) return;
  const analysis::TwoAxisModel model = *m_model;
  const quint64 generation = m_generation;
  auto* watcher = new QFutureWatcher<std::optional<analysis::Geodesic>>(this);
  connect(watcher, &QFutureWatcher<std::optional<analysis::Geodesic>>::finished, this,
          [this, watcher, generation] {
            const std::optional<analysis::Geodesic> g = watcher->result();
            watcher->deleteLater();
            if (generation != m_generation) return;  // another session is on screen
            if (!g) {
              m_window.notice()->showNotice(tr("No geodesic found between these points."),
                                            ui::NoticeBar::Level::Info);
            } else {
              QVector<QPointF> path;
              for (const Eigen::Vector2d& p : g->chart_deg) path.append(QPointF(p.x(), p.y()));
              m_window.resultsView()->chart()->setGeodesic(path, g->length_mm);
            }
            if (m_demo) emit demoFinished(true);
          });
  watcher->setFuture(QtConcurrent::run(&m_background, [model, from, to] {
    runBelowGuiPriority();
    return analysis::geodesic(model, Eigen::Vector2d(from.x(), from.y()),
                              Eigen::Vector2d(to.x(), to.y()));
  }));
}

}  // namespace turmell::app
