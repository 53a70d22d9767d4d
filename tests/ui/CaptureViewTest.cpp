#include <gtest/gtest.h>

#include <QListWidget>
#include <QPushButton>
#include <QScrollBar>
#include <QSignalSpy>
#include <QTest>

#include "turmell/ui/CaptureView.h"

namespace turmell::ui {
namespace {

TrialQuality goodQuality(TrialKind kind) {
  TrialQuality q;
  q.kind = kind;
  q.samples = 400;
  q.rangeCovered_deg = 25.0;
  q.residual_mm = 0.4;
  q.otherJointMoved_deg = 2.0;
  return q;
}

TEST(CaptureView, PlansNeutralThenFlexionThenInversion) {
  CaptureView view;
  view.setPlan(1, 3);
  ASSERT_EQ(view.steps().size(), 7u);
  EXPECT_EQ(view.steps()[0].kind, TrialKind::Neutral);
  EXPECT_EQ(view.steps()[1].kind, TrialKind::Flexion);
  EXPECT_EQ(view.steps()[3].repetition, 3);
  EXPECT_EQ(view.steps()[4].kind, TrialKind::Inversion);
  EXPECT_EQ(view.currentStep(), -1);
}

TEST(CaptureView, AcceptingATrialArmsTheNext) {
  CaptureView view;
  view.setPlan(1, 1);
  QSignalSpy armed(&view, &CaptureView::armRequested);
  QSignalSpy accepted(&view, &CaptureView::acceptRequested);
  view.begin();
  ASSERT_EQ(armed.count(), 1);
  EXPECT_EQ(armed.at(0).at(0).toInt(), 0);
  EXPECT_EQ(view.steps()[0].state, CaptureView::StepState::Waiting);

  view.trialStarted();
  EXPECT_EQ(view.steps()[0].state, CaptureView::StepState::Recording);
  view.trialFinished(goodQuality(TrialKind::Neutral));
  EXPECT_EQ(view.steps()[0].state, CaptureView::StepState::Review);
  view.accept();
  EXPECT_EQ(accepted.count(), 1);
  EXPECT_EQ(view.steps()[0].state, CaptureView::StepState::Accepted);
  ASSERT_EQ(armed.count(), 2);
  EXPECT_EQ(armed.at(1).at(0).toInt(), 1);
  EXPECT_EQ(armed.at(1).at(1).value<TrialKind>(), TrialKind::Flexion);
}

TEST(CaptureView, RedoRepeatsTheSameStep) {
  CaptureView view;
  view.setPlan(1, 1);
  QSignalSpy armed(&view, &CaptureView::armRequested);
  QSignalSpy redone(&view, &CaptureView::redoRequested);
  view.begin();
  view.trialStarted();
  view.trialFinished(goodQuality(TrialKind::Neutral));
  view.redo();
  EXPECT_EQ(redone.count(), 1);
  EXPECT_EQ(view.currentStep(), 0);
  EXPECT_EQ(armed.count(), 2);
  EXPECT_EQ(view.steps()[0].state, CaptureView::StepState::Waiting);
}

TEST(CaptureView, AcceptIsIgnoredUntilTheTrialHasEnded) {
  CaptureView view;
  view.setPlan(1, 1);
  QSignalSpy accepted(&view, &CaptureView::acceptRequested);
  view.begin();
  view.accept();
  view.trialStarted();
  view.accept();
  EXPECT_EQ(accepted.count(), 0);
}

TEST(CaptureView, FinishesAfterTheLastAcceptedTrial) {
  CaptureView view;
  view.setPlan(1, 1);
  QSignalSpy finished(&view, &CaptureView::captureFinished);
  view.begin();
  for (TrialKind kind : {TrialKind::Neutral, TrialKind::Flexion, TrialKind::Inversion}) {
    view.trialStarted();
    view.trialFinished(goodQuality(kind));
    view.accept();
  }
  EXPECT_TRUE(view.finished());
  EXPECT_EQ(view.acceptedCount(), 3);
  EXPECT_EQ(finished.count(), 1);
  // Every trial accepted: no open trial to restart from, so the button is off.
  auto* begin = view.findChild<QPushButton*>(QStringLiteral("beginCapture"));
  ASSERT_TRUE(begin);
  EXPECT_FALSE(begin->isEnabled());
}

TEST(CaptureView, RestartsFromTheFirstOpenTrialWhileOneIsOpen) {
  CaptureView view;
  view.setPlan(1, 1);
  auto* begin = view.findChild<QPushButton*>(QStringLiteral("beginCapture"));
  ASSERT_TRUE(begin);
  EXPECT_TRUE(begin->isEnabled());
  view.begin();
  view.trialStarted();
  view.trialFinished(goodQuality(TrialKind::Neutral));
  view.accept();
  // Waiting for the flexion trial: restarting is offered.
  EXPECT_TRUE(begin->isEnabled());
  EXPECT_TRUE(begin->text().contains(QStringLiteral("first open trial")));
}

TEST(CaptureView, AnInterruptedTrialIsCapturedAgain) {
  CaptureView view;
  view.setPlan(1, 1);
  QSignalSpy armed(&view, &CaptureView::armRequested);
  view.begin();
  view.trialStarted();
  view.interrupt(QStringLiteral("link lost"));
  EXPECT_EQ(view.currentStep(), 0);
  EXPECT_EQ(view.steps()[0].state, CaptureView::StepState::Waiting);
  EXPECT_EQ(armed.count(), 2);
}

}  // namespace
}  // namespace turmell::ui

namespace turmell::ui {
namespace {

TEST(CaptureView, AcceptedTrialsKeepTheirQualityInThePlan) {
  CaptureView view;
  view.setPlan(1, 1);
  view.begin();
  view.trialStarted();
  view.trialFinished(goodQuality(TrialKind::Neutral));
  view.accept();
  EXPECT_TRUE(view.steps()[0].summary.contains(QStringLiteral("400")));
  EXPECT_TRUE(view.steps()[1].summary.isEmpty());
}

// With the 3D pane beside it the trial list is narrow: a long summary wraps inside the list
// instead of running off its right edge (seen: "(582 sample(s) stored" cut off).
TEST(CaptureView, LongTrialSummariesWrapInsideTheListBesideThe3DPane) {
  CaptureView view;
  QWidget companion;
  companion.setMinimumWidth(400);
  view.setCompanion(&companion);
  std::vector<CaptureView::Step> steps(3);
  steps[0].state = CaptureView::StepState::Accepted;
  steps[0].summary = QStringLiteral("12 345 muestras · 38°");
  steps[1].kind = TrialKind::Flexion;
  steps[1].state = CaptureView::StepState::Accepted;
  steps[1].summary = QStringLiteral("622 samples · 40°");
  steps[2].kind = TrialKind::Inversion;
  view.setSteps(steps);
  view.resize(900, 600);
  view.show();
  ASSERT_TRUE(QTest::qWaitForWindowExposed(&view));
  auto* list = view.findChild<QListWidget*>(QStringLiteral("captureSteps"));
  ASSERT_NE(list, nullptr);
  ASSERT_EQ(list->count(), 3);
  for (int i = 0; i < list->count(); ++i) {
    QListWidgetItem* item = list->item(i);
    const QRect r = list->visualItemRect(item);
    EXPECT_LE(r.right(), list->viewport()->width()) << item->text().toStdString();
    const int needed = list->fontMetrics().horizontalAdvance(
        item->text().section(QLatin1Char('\n'), -1).trimmed());
    EXPECT_LE(needed, list->viewport()->width()) << item->text().toStdString();
  }
  EXPECT_TRUE(list->item(0)->text().contains(QLatin1Char('\n')));
  EXPECT_FALSE(list->horizontalScrollBar()->isVisible());
  view.setCompanion(nullptr);
}

}  // namespace
}  // namespace turmell::ui
