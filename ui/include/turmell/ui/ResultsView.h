#pragma once

#include <QWidget>
#include <optional>

#include "turmell/ui/ViewState.h"

QT_BEGIN_NAMESPACE
class QComboBox;
class QLabel;
class QProgressBar;
class QPushButton;
class QScrollArea;
class QTableWidget;
class QTabWidget;
class QToolButton;
QT_END_NAMESPACE

namespace turmell::ui {

class ManifoldChart;
class ManifoldSurfaceView;

// The session's results: the axes table (direction, sagittal point, Plücker coordinates, 95 %
// confidence, identifiable or not), the ROM table, PoE vs circle method on demand (with the
// difference of each quantity), the manifold
// chart with geodesics and the PM surface, and the left/right comparison when both ankles of the
// patient are measured.
class ResultsView : public QWidget {
  Q_OBJECT

 public:
  // The clinical name of a quantity by its key (the CLI's keys: "dorsiflexion_deg", …,
  // "tc_about_x_deg", …), in the user's language; an unknown key as it is.
  static QString clinicalName(const QString& key);

  explicit ResultsView(QWidget* parent = nullptr);

  // The result the tables show (the session's stored result), and optionally the other method's
  // for comparison (shown side by side).
  void setResult(const AnalysisResult& result);
  void setComparisonMethodResult(const std::optional<AnalysisResult>& other);
  // The other ankle of the same patient, when measured.
  void setOtherSide(Side thisSide, const std::optional<AnalysisResult>& other);
  // The session's stored results, oldest first, and the one shown; an older one chosen in the
  // list is asked for by historyResultRequested.
  void setHistory(const std::vector<ResultHistoryEntry>& entries, qint64 shownResultId);
  // Everything back to "no result": tables, comparison, chart, geodesic, surface, history.
  void clear();

  // A fit running in the background: progress 0..1, or hidden when done.
  void setFitProgress(std::optional<double> fraction);

  ManifoldChart* chart() const { return m_chart; }
  ManifoldSurfaceView* surface() const { return m_surface; }
  QTableWidget* axesTable() const { return m_axes; }
  // The clinical summary: a row per ROM value and axis angle (columns quantity, value, ± 95 %,
  // reference; the references' sources under it); empty without a clinical view of the result.
  QTableWidget* clinicalTable() const { return m_clinical; }
  // The limb symmetry index line under it; empty without both sides and an involved side.
  QString symmetryText() const;
  // The device-frame vectors and Plücker coordinates, folded away under "Technical details".
  bool technicalDetailsShown() const;
  void setTechnicalDetailsShown(bool shown);
  QTableWidget* romTable() const { return m_rom; }
  QTableWidget* comparisonTable() const { return m_sides; }
  // The shown result against the other method's (hidden until one is compared): a row per
  // quantity; columns quantity, shown method, other method, difference.
  QTableWidget* methodComparisonTable() const { return m_methods; }
  // The clinical explanation of the shown geodesic under the chart; empty without one.
  QString geodesicExplanation() const;
  bool hasResult() const { return m_result.has_value(); }
  const std::optional<AnalysisResult>& result() const { return m_result; }
  bool showsOtherSide() const;
  QComboBox* historyList() const { return m_history; }
  // "Computed <local date> by <version>" of the shown result; empty without one.
  QString provenanceText() const;

 signals:
  // Fit the session again with this method ("poe" or "circles").
  void compareMethodRequested(const QString& method);
  void cancelFitRequested();
  void historyResultRequested(qint64 resultId);

 private:
  void fillAxes();
  void fillRom();
  void fillClinical();
  void fillMethods();

  std::optional<AnalysisResult> m_result;
  std::optional<AnalysisResult> m_otherMethod;
  QLabel* m_summary = nullptr;
  QLabel* m_provenance = nullptr;
  QComboBox* m_history = nullptr;
  QTableWidget* m_axes = nullptr;
  QTableWidget* m_clinical = nullptr;
  QLabel* m_clinicalLabel = nullptr;
  QLabel* m_symmetry = nullptr;
  QLabel* m_sources = nullptr;
  QWidget* m_technical = nullptr;
  QToolButton* m_technicalToggle = nullptr;
  QTableWidget* m_rom = nullptr;
  QTableWidget* m_sides = nullptr;
  QLabel* m_sidesLabel = nullptr;
  QTableWidget* m_methods = nullptr;
  QLabel* m_methodsLabel = nullptr;
  QLabel* m_geodesicNote = nullptr;
  QScrollArea* m_leftScroll = nullptr;
  QPushButton* m_compare = nullptr;
  QProgressBar* m_progress = nullptr;
  QPushButton* m_cancel = nullptr;
  ManifoldChart* m_chart = nullptr;
  ManifoldSurfaceView* m_surface = nullptr;
};

}  // namespace turmell::ui
