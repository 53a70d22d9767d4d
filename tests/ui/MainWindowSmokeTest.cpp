#include <gtest/gtest.h>

#include <QTest>

#include "turmell/ui/MainWindow.h"

namespace turmell::ui {
namespace {

TEST(MainWindow, OpensAndShows) {
  MainWindow window;
  window.show();
  ASSERT_TRUE(QTest::qWaitForWindowExposed(&window));
  EXPECT_TRUE(window.isVisible());
  EXPECT_TRUE(window.windowTitle().startsWith(QStringLiteral("Turmell")));
}

}  // namespace
}  // namespace turmell::ui
