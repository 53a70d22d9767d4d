#include "turmell/io/C3dWriter.h"

#include <QStringList>
#include <QtEndian>
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <optional>

namespace turmell::io {
namespace {

constexpr int kBlock = 512;
constexpr int kParameterStartBlock = 2;
constexpr std::uint8_t kParameterKey = 0x50;  // byte 2 of the header and the parameter section
constexpr std::uint8_t kIntelProcessor = 84;
constexpr qint16 kEventLabelKey = 12345;  // header word 148: 4-character event labels
constexpr int kMaxFrames = 65535;         // header words 4 and 5 are 16-bit

enum class Type : std::int8_t { Char = -1, Byte = 1, Int16 = 2, Float = 4 };

// Little-endian (Intel) appends.
void putInt16(QByteArray& out, qint16 v) {
  char b[2];
  qToLittleEndian(v, b);
  out.append(b, 2);
}
void putFloat(QByteArray& out, float v) {
  std::uint32_t bits = 0;
  std::memcpy(&bits, &v, sizeof bits);
  char b[4];
  qToLittleEndian(bits, b);
  out.append(b, 4);
}
void putByte(QByteArray& out, int v) { out.append(static_cast<char>(static_cast<std::int8_t>(v))); }

struct Parameter {
  QByteArray name;
  QByteArray description;
  Type type = Type::Int16;
  std::vector<int> dims;  // empty: a scalar
  QByteArray data;        // little-endian, column-major as the dimensions say
};

struct Group {
  QByteArray name;
  QByteArray description;
  std::vector<Parameter> parameters;
};

class Builder {
 public:
  explicit Builder(QString* error) : m_error(error) {}
  bool ok() const { return m_ok; }
  void fail(const QString& why) {
    if (m_ok && m_error) *m_error = why;
    m_ok = false;
  }

  Parameter int16s(const char* name, const std::vector<qint16>& values, bool scalar = false) {
    Parameter p{name, {}, Type::Int16, {}, {}};
    if (!scalar) p.dims = {static_cast<int>(values.size())};
    for (qint16 v : values) putInt16(p.data, v);
    return p;
  }
  Parameter floats(const char* name, const std::vector<float>& values, bool scalar = false) {
    Parameter p{name, {}, Type::Float, {}, {}};
    if (!scalar) p.dims = {static_cast<int>(values.size())};
    for (float v : values) putFloat(p.data, v);
    return p;
  }
  // A character array [width, n]: each string padded with spaces to the longest.
  Parameter texts(const char* name, const QStringList& values) {
    Parameter p{name, {}, Type::Char, {}, {}};
    std::vector<QByteArray> bytes;
    int width = 1;
    for (const QString& v : values) {
      bytes.push_back(v.toUtf8());
      width = std::max(width, static_cast<int>(bytes.back().size()));
    }
    if (width > 255) fail(QStringLiteral("C3D %1: text longer than 255 bytes").arg(name));
    p.dims = {width, static_cast<int>(values.size())};
    for (const QByteArray& b : bytes) p.data += b.leftJustified(width, ' ');
    return p;
  }
  // A single string: a one-dimensional character array.
  Parameter text(const char* name, const QString& value) {
    Parameter p{name, {}, Type::Char, {}, value.toUtf8()};
    if (p.data.isEmpty()) p.data = " ";
    if (p.data.size() > 255) fail(QStringLiteral("C3D %1: text longer than 255 bytes").arg(name));
    p.dims = {static_cast<int>(p.data.size())};
    return p;
  }

  // The parameter section, padded to whole blocks.
  QByteArray section(const std::vector<Group>& groups) {
    QByteArray body;
    int offsetAt = -1;
    for (std::size_t g = 0; g < groups.size(); ++g) {
      const int id = static_cast<int>(g) + 1;
      offsetAt = entryHead(body, groups[g].name, -id);
      putInt16At(body, offsetAt, static_cast<qint16>(2 + 1 + groups[g].description.size()));
      putByte(body, static_cast<int>(groups[g].description.size()));
      body += groups[g].description;
      for (const Parameter& p : groups[g].parameters) {
        offsetAt = entryHead(body, p.name, id);
        const int start = static_cast<int>(body.size());
        putByte(body, static_cast<int>(p.type));
        putByte(body, static_cast<int>(p.dims.size()));
        for (int d : p.dims) {
          if (d < 0 || d > 255)
            fail(QStringLiteral("C3D %1: dimension %2 over 255")
                     .arg(QString::fromLatin1(p.name))
                     .arg(d));
          body.append(static_cast<char>(static_cast<std::uint8_t>(d)));
        }
        body += p.data;
        putByte(body, static_cast<int>(p.description.size()));
        body += p.description;
        const int length = 2 + static_cast<int>(body.size()) - start;
        if (length > 32767)
          fail(QStringLiteral("C3D %1: parameter too large").arg(QString::fromLatin1(p.name)));
        putInt16At(body, offsetAt, static_cast<qint16>(length));
      }
    }
    // The last entry points nowhere: a reader stops there.
    if (offsetAt >= 0) putInt16At(body, offsetAt, 0);
    const int blocks = static_cast<int>((4 + body.size() + kBlock - 1) / kBlock);
    QByteArray out;
    out.append(static_cast<char>(0x01));
    out.append(static_cast<char>(kParameterKey));
    out.append(static_cast<char>(blocks));
    out.append(static_cast<char>(kIntelProcessor));
    out += body;
    out.append(QByteArray(blocks * kBlock - out.size(), '\0'));
    if (blocks > 255) fail(QStringLiteral("C3D parameter section over 255 blocks"));
    return out;
  }

 private:
  // Name length, id and name; returns where the offset word goes (written as 0 for now).
  static int entryHead(QByteArray& body, const QByteArray& name, int id) {
    putByte(body, static_cast<int>(name.size()));
    putByte(body, id);
    body += name;
    const int at = static_cast<int>(body.size());
    putInt16(body, 0);
    return at;
  }
  static void putInt16At(QByteArray& body, int at, qint16 v) {
    qToLittleEndian(v, body.data() + at);
  }

  QString* m_error;
  bool m_ok = true;
};

QStringList labelsOf(const std::vector<C3dLabel>& l, QString C3dLabel::*field) {
  QStringList out;
  for (const C3dLabel& x : l) out << x.*field;
  return out;
}

std::optional<QString> check(const C3dContent& c) {
  if (!(c.rate_hz > 0.0) || !std::isfinite(c.rate_hz))
    return QStringLiteral("C3D frame rate must be positive");
  if (!(c.pointScale < 0.0)) return QStringLiteral("C3D float data need a negative POINT:SCALE");
  if (c.frames.empty()) return QStringLiteral("no frames to write");
  if (c.frames.size() > static_cast<std::size_t>(kMaxFrames))
    return QStringLiteral("%1 frames: a C3D header holds at most %2")
        .arg(c.frames.size())
        .arg(kMaxFrames);
  if (c.points.size() > 255 || c.analogChannels.size() > 255 || c.events.size() > 255)
    return QStringLiteral("more than 255 points, analog channels or events");
  for (const C3dFrame& f : c.frames)
    if (f.points.size() != c.points.size() || f.analog.size() != c.analogChannels.size())
      return QStringLiteral("a frame does not match the point and analog labels");
  return std::nullopt;
}

std::vector<Group> groups(const C3dContent& c, int dataStartBlock, Builder& b) {
  const auto frames = static_cast<int>(c.frames.size());
  const auto rate = static_cast<float>(c.rate_hz);
  std::vector<Group> out;

  Group point{"POINT", "3D point trajectories", {}};
  point.parameters = {
      b.int16s("USED", {static_cast<qint16>(c.points.size())}, true),
      // A 16-bit signed count; beyond 32767 frames as a float, as several writers do.
      frames <= 32767 ? b.int16s("FRAMES", {static_cast<qint16>(frames)}, true)
                      : b.floats("FRAMES", {static_cast<float>(frames)}, true),
      b.int16s("DATA_START", {static_cast<qint16>(dataStartBlock)}, true),
      b.floats("SCALE", {static_cast<float>(c.pointScale)}, true),
      b.floats("RATE", {rate}, true),
      b.text("UNITS", c.pointUnits),
      b.texts("LABELS", labelsOf(c.points, &C3dLabel::label)),
      b.texts("DESCRIPTIONS", labelsOf(c.points, &C3dLabel::description)),
  };
  out.push_back(std::move(point));

  const auto channels = c.analogChannels.size();
  Group analog{"ANALOG", "Analog channels, one sample per frame", {}};
  analog.parameters = {
      b.int16s("USED", {static_cast<qint16>(channels)}, true),
      b.floats("RATE", {rate}, true),
      b.floats("GEN_SCALE", {1.0f}, true),
      b.floats("SCALE", std::vector<float>(channels, 1.0f)),
      b.int16s("OFFSET", std::vector<qint16>(channels, 0)),
      b.text("FORMAT", QStringLiteral("SIGNED")),
      b.int16s("BITS", {16}, true),
  };
  if (channels > 0) {
    analog.parameters.push_back(b.texts("LABELS", labelsOf(c.analogChannels, &C3dLabel::label)));
    analog.parameters.push_back(
        b.texts("DESCRIPTIONS", labelsOf(c.analogChannels, &C3dLabel::description)));
    analog.parameters.push_back(b.texts("UNITS", labelsOf(c.analogChannels, &C3dLabel::unit)));
  }
  out.push_back(std::move(analog));

  Group event{"EVENT", "Events", {}};
  event.parameters = {b.int16s("USED", {static_cast<qint16>(c.events.size())}, true)};
  if (!c.events.empty()) {
    QStringList labels, descriptions, contexts;
    Parameter times{"TIMES", {}, Type::Float, {2, static_cast<int>(c.events.size())}, {}};
    for (const C3dEvent& e : c.events) {
      labels << e.label;
      descriptions << e.description;
      contexts << e.context;
      const double minutes = std::floor(e.time_s / 60.0);
      putFloat(times.data, static_cast<float>(minutes));
      putFloat(times.data, static_cast<float>(e.time_s - 60.0 * minutes));
    }
    event.parameters.push_back(b.texts("LABELS", labels));
    event.parameters.push_back(b.texts("DESCRIPTIONS", descriptions));
    event.parameters.push_back(b.texts("CONTEXTS", contexts));
    event.parameters.push_back(std::move(times));
  }
  out.push_back(std::move(event));

  // First and last frame as unsigned 32-bit numbers in two 16-bit words (low, high).
  Group trial{"TRIAL", "Trial", {}};
  trial.parameters = {b.int16s("ACTUAL_START_FIELD", {1, 0}),
                      b.int16s("ACTUAL_END_FIELD", {static_cast<qint16>(frames & 0xffff),
                                                    static_cast<qint16>(frames >> 16)})};
  out.push_back(std::move(trial));

  if (!c.subject.isEmpty()) {
    Group subjects{"SUBJECTS", "Subjects", {}};
    subjects.parameters = {b.int16s("USED", {1}, true), b.texts("NAMES", {c.subject}),
                           b.int16s("USES_PREFIXES", {0}, true)};
    out.push_back(std::move(subjects));
  }

  Group manufacturer{"MANUFACTURER", "Software that wrote the file", {}};
  manufacturer.parameters = {b.text("COMPANY", c.company), b.text("SOFTWARE", c.software),
                             b.text("VERSION_LABEL", c.version)};
  out.push_back(std::move(manufacturer));

  if (!c.extraGroup.isEmpty()) {
    Group extra{c.extraGroup.toLatin1().toUpper(), c.extraGroupDescription.toUtf8(), {}};
    for (const auto& [name, value] : c.extraText) {
      const QByteArray n = name.toLatin1().toUpper();
      extra.parameters.push_back(b.text(n.constData(), value));
    }
    out.push_back(std::move(extra));
  }
  return out;
}

QByteArray header(const C3dContent& c, int dataStartBlock) {
  QByteArray h;
  h.append(static_cast<char>(kParameterStartBlock));
  h.append(static_cast<char>(kParameterKey));
  putInt16(h, static_cast<qint16>(c.points.size()));
  putInt16(h, static_cast<qint16>(c.analogChannels.size()));                // × 1 sample per frame
  putInt16(h, 1);                                                           // first frame
  putInt16(h, static_cast<qint16>(static_cast<quint16>(c.frames.size())));  // last frame
  putInt16(h, 0);  // maximum interpolation gap: none interpolated
  putFloat(h, static_cast<float>(c.pointScale));
  putInt16(h, static_cast<qint16>(dataStartBlock));
  putInt16(h, 1);  // analog samples per frame
  putFloat(h, static_cast<float>(c.rate_hz));
  h.append(QByteArray(kBlock - h.size(), '\0'));
  // Word 148 (1-based): the key saying the header's event section uses 4-character labels; no
  // events there (word 149 = 0): they are in the EVENT group.
  qToLittleEndian(kEventLabelKey, h.data() + 2 * (148 - 1));
  return h;
}

}  // namespace

QByteArray c3dFile(const C3dContent& content, QString* error) {
  if (auto why = check(content)) {
    if (error) *error = *why;
    return {};
  }
  Builder builder(error);
  // The data start depends on the parameter section's length, which the DATA_START value does
  // not change (a fixed-size int16): build once to measure, once to write.
  const int blocks = static_cast<int>(builder.section(groups(content, 0, builder)).size() / kBlock);
  const int dataStart = kParameterStartBlock + blocks;
  const QByteArray parameters = builder.section(groups(content, dataStart, builder));
  if (!builder.ok()) return {};

  QByteArray out = header(content, dataStart);
  out += parameters;
  for (const C3dFrame& f : content.frames) {
    for (const C3dPoint& p : f.points) {
      const bool valid = p.valid && p.p.allFinite();
      for (int i = 0; i < 3; ++i) putFloat(out, valid ? static_cast<float>(p.p[i]) : 0.0f);
      putFloat(out, valid ? 0.0f : -1.0f);  // residual word
    }
    for (double a : f.analog) putFloat(out, static_cast<float>(a));
  }
  const auto tail = out.size() % kBlock;
  if (tail != 0) out.append(QByteArray(kBlock - tail, '\0'));
  return out;
}

}  // namespace turmell::io
