#pragma once

#include <Eigen/Core>
#include <QByteArray>
#include <QString>
#include <utility>
#include <vector>

// The bytes of a C3D file (c3d.org, "The C3D File Format User Guide"): 512-byte blocks, the
// header in block 1, the parameter section from block 2 (Intel processor type 84), then the 3D
// point and analog data as 32-bit IEEE floats (negative POINT:SCALE), one analog sample per frame.
// Knows nothing of sessions or storage; the groups it writes are listed in
// docs/interoperability.md.
namespace turmell::io {

struct C3dLabel {
  QString label;        // ASCII, at most 32 characters
  QString description;  // at most 255 characters
  QString unit;         // analog channels only ("m/s^2"); points use C3dContent::pointUnits
};

struct C3dPoint {
  Eigen::Vector3d p = Eigen::Vector3d::Zero();  // in C3dContent::pointUnits
  bool valid = true;  // false: residual word −1, coordinates written as 0
};

struct C3dFrame {
  std::vector<C3dPoint> points;  // one per C3dContent::points
  std::vector<double> analog;    // one per C3dContent::analogChannels
};

struct C3dEvent {
  QString label;        // e.g. "Flexion start"
  QString description;  // free text
  QString context;      // "Left", "Right" or "General"
  double time_s = 0.0;  // from the first frame: frame k (1-based) is at (k − 1) / rate
};

struct C3dContent {
  double rate_hz = 0.0;  // frames per second, > 0
  QString pointUnits = QStringLiteral("mm");
  // Negative (float data); its magnitude is the residual's unit, in pointUnits.
  double pointScale = -0.1;
  std::vector<C3dLabel> points;
  std::vector<C3dLabel> analogChannels;
  std::vector<C3dFrame> frames;  // 1 to 65535 frames
  std::vector<C3dEvent> events;  // at most 255
  QString subject;               // SUBJECTS:NAMES (one subject); empty: no SUBJECTS group
  QString company;               // MANUFACTURER:COMPANY
  QString software;              // MANUFACTURER:SOFTWARE
  QString version;               // MANUFACTURER:VERSION_LABEL
  // Extra text parameters in a group of the writer's choosing (empty name: none), e.g. the
  // session's identifiers: (parameter name, value) pairs.
  QString extraGroup;
  QString extraGroupDescription;
  std::vector<std::pair<QString, QString>> extraText;
};

// The whole file. Empty, and *error (if given) with a one-line reason, when the content cannot
// be written (no frames or more than 65535, a frame whose sizes do not match the labels, a
// rate that is not positive, a label or text too long for a parameter).
QByteArray c3dFile(const C3dContent& content, QString* error = nullptr);

}  // namespace turmell::io
