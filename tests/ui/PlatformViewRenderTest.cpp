#include <gtest/gtest.h>

#include <QTest>

#include "turmell/ui/PlatformView.h"

// Under Xvfb with the OpenGL renderer: the platform view really renders.
namespace turmell::ui {
namespace {

int pixelsNear(const QImage& image, const QColor& colour, int tolerance) {
  int n = 0;
  for (int y = 0; y < image.height(); ++y) {
    for (int x = 0; x < image.width(); ++x) {
      const QColor c = image.pixelColor(x, y);
      if (std::abs(c.red() - colour.red()) <= tolerance &&
          std::abs(c.green() - colour.green()) <= tolerance &&
          std::abs(c.blue() - colour.blue()) <= tolerance) {
        ++n;
      }
    }
  }
  return n;
}

PlatformViewState state(bool warn) {
  PlatformViewState s;
  s.moduleCentres_base_mm = {Eigen::Vector3d(-150, 0, 0), Eigen::Vector3d(90, -180, 0),
                             Eigen::Vector3d(90, 180, 0)};
  const Eigen::Vector3d A(-122, -1, -100), B(50, -100, -100), C(50, 99, -100);
  s.platform_base_mm = std::array<Eigen::Vector3d, 4>{A, B, C, (A + B + C) / 3.0};
  for (int i = 0; i < 7; ++i) {
    WireState w;
    w.exit_base_mm = i < 3   ? Eigen::Vector3d(-140 - 10 * i, 10 * i, 0)
                     : i < 5 ? Eigen::Vector3d(80 + 20 * i, -200, 0)
                             : Eigen::Vector3d(80 + 10 * i, 180, 0);
    w.end_base_mm = i < 3 ? A : i < 5 ? B : C;
    w.highResidual = warn;
    s.wires.push_back(w);
  }
  s.showSagittalPlane = false;
  return s;
}

TEST(PlatformViewRender, DrawsWarnedWiresInTheirColour) {
  ASSERT_TRUE(Scene3DWidget::openGlAvailable()) << "needs an X server with OpenGL (Xvfb)";
  PlatformView view;
  view.resize(640, 480);
  view.show();
  ASSERT_TRUE(QTest::qWaitForWindowExposed(&view));
  view.setState(state(false));
  view.flush();
  QTest::qWait(300);
  const QImage calm = view.renderToImage();
  ASSERT_FALSE(calm.isNull());
  view.setState(state(true));
  view.flush();
  QTest::qWait(300);
  const QImage warned = view.renderToImage();
  ASSERT_FALSE(warned.isNull());
  const QColor red = PlatformView::highResidualWireColour();
  // Lit cylinders are shaded: count pixels whose colour is red-dominated.
  auto reddish = [](const QImage& image) {
    int n = 0;
    for (int y = 0; y < image.height(); ++y) {
      for (int x = 0; x < image.width(); ++x) {
        const QColor c = image.pixelColor(x, y);
        if (c.red() > 150 && c.green() < 80 && c.blue() < 80) ++n;
      }
    }
    return n;
  };
  EXPECT_GT(reddish(warned), reddish(calm) + 100) << "warned wires should show up red";
  (void)red;
  (void)pixelsNear;
}

TEST(PlatformViewRender, CameraPresetsShowDifferentPictures) {
  ASSERT_TRUE(Scene3DWidget::openGlAvailable());
  PlatformView view;
  view.resize(480, 360);
  view.show();
  ASSERT_TRUE(QTest::qWaitForWindowExposed(&view));
  view.setState(state(false));
  view.flush();
  view.setCameraPreset(Scene3DWidget::CameraPreset::Lateral);
  QTest::qWait(200);
  const QImage lateral = view.renderToImage();
  view.setCameraPreset(Scene3DWidget::CameraPreset::Top);
  QTest::qWait(200);
  const QImage top = view.renderToImage();
  ASSERT_FALSE(lateral.isNull());
  ASSERT_FALSE(top.isNull());
  EXPECT_NE(lateral, top);
}

}  // namespace
}  // namespace turmell::ui
