// Renders the application icon (an SVG) into the PNG sizes of the freedesktop hicolor theme at
// build time, so that the package's bitmaps always come from the one drawn source.
//   turmell-render-icon ICON.svg OUT_DIR SIZE...   writes OUT_DIR/<SIZE>x<SIZE>/<name>.png
#include <QCoreApplication>
#include <QDir>
#include <QFileInfo>
#include <QImage>
#include <QPainter>
#include <QSvgRenderer>
#include <cstdio>

int main(int argc, char* argv[]) {
  if (argc < 4) {
    std::fprintf(stderr, "usage: turmell-render-icon ICON.svg OUT_DIR SIZE...\n");
    return 2;
  }
  // Painting shapes into a QImage needs no display and no Qt Gui application (the icon has no
  // text, so no fonts).
  QCoreApplication app(argc, argv);
  const QString source = QString::fromLocal8Bit(argv[1]);
  QSvgRenderer renderer(source);
  if (!renderer.isValid()) {
    std::fprintf(stderr, "turmell-render-icon: %s is not a valid SVG\n", argv[1]);
    return 1;
  }
  const QString name = QFileInfo(source).completeBaseName();
  for (int i = 3; i < argc; ++i) {
    bool ok = false;
    const int size = QString::fromLatin1(argv[i]).toInt(&ok);
    if (!ok || size < 8 || size > 1024) {
      std::fprintf(stderr, "turmell-render-icon: %s is not an icon size (8 to 1024)\n", argv[i]);
      return 2;
    }
    QImage image(size, size, QImage::Format_ARGB32_Premultiplied);
    image.fill(Qt::transparent);
    QPainter painter(&image);
    painter.setRenderHint(QPainter::Antialiasing);
    renderer.render(&painter);
    painter.end();
    const QString dir = QStringLiteral("%1/%2x%2").arg(QString::fromLocal8Bit(argv[2])).arg(size);
    const QString out = QStringLiteral("%1/%2.png").arg(dir, name);
    if (!QDir().mkpath(dir) || !image.save(out, "PNG")) {
      std::fprintf(stderr, "turmell-render-icon: cannot write %s\n", qPrintable(out));
      return 1;
    }
  }
  return 0;
}
