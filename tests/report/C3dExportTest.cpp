#include <gtest/gtest.h>

#include <QFile>
#include <QJsonDocument>
#include <QJsonObject>
#include <QTemporaryDir>
#include <cmath>
#include <cstring>
#include <map>
#include <memory>

#include "cli/CliRunner.h"
#include "turmell/io/C3dWriter.h"
#include "turmell/report/C3dExport.h"
#include "turmell/session/DemoSession.h"
#include "turmell/session/SessionAnalysis.h"
#include "turmell/storage/AuditLog.h"
#include "turmell/storage/ClinicalRecords.h"
#include "turmell/storage/Database.h"
#include "turmell/storage/Pseudonym.h"

// A C3D reader written here from the specification (c3d.org, "The C3D File Format User Guide"),
// sharing no code with io::c3dFile: the header words, the parameter section walked entry by
// entry through the offsets, and the float frames. Every test checks the writer's bytes through
// it.
namespace turmell::test {
namespace {

// Little-endian (Intel, processor type 84) numbers at a byte position.
std::uint32_t u32(const QByteArray& b, qint64 at) {
  std::uint32_t v = 0;
  for (int i = 3; i >= 0; --i) v = (v << 8) | static_cast<unsigned char>(b.at(at + i));
  return v;
}
int i16(const QByteArray& b, qint64 at) {
  return static_cast<qint16>(static_cast<unsigned char>(b.at(at)) |
                             (static_cast<unsigned char>(b.at(at + 1)) << 8));
}
float f32(const QByteArray& b, qint64 at) {
  const std::uint32_t bits = u32(b, at);
  float f = 0;
  std::memcpy(&f, &bits, 4);
  return f;
}

struct Parameter {
  int type = 0;  // -1 char, 1 byte, 2 int16, 4 float
  std::vector<int> dims;
  QByteArray data;
  QByteArray description;

  float floatAt(int i) const { return f32(data, 4 * i); }
  int int16At(int i) const { return i16(data, 2 * i); }
  // A char array [width, n] as n strings without the trailing spaces.
  QStringList strings() const {
    QStringList out;
    const int width = dims.empty() ? static_cast<int>(data.size()) : dims[0];
    const int n = dims.size() < 2 ? 1 : dims[1];
    for (int i = 0; i < n; ++i) out << QString::fromUtf8(data.mid(i * width, width)).trimmed();
    return out;
  }
};

struct C3d {
  QString error;
  int parameterBlock = 0, key = 0, processor = 0;
  int points = 0, analogPerFrame = 0, firstFrame = 0, lastFrame = 0, dataStart = 0,
      analogSamplesPerFrame = 0, eventKey = 0;
  float scale = 0, rate = 0;
  std::map<QString, std::map<QString, Parameter>> groups;
  std::map<QString, QByteArray> groupDescriptions;
  std::vector<std::vector<float>> frames;  // per frame: X, Y, Z, residual per point; analog

  const Parameter& p(const char* group, const char* name) const {
    static const Parameter none;
    const auto g = groups.find(QLatin1String(group));
    if (g == groups.end()) return none;
    const auto it = g->second.find(QLatin1String(name));
    return it == g->second.end() ? none : it->second;
  }
  bool has(const char* group, const char* name) const {
    const auto g = groups.find(QLatin1String(group));
    return g != groups.end() && g->second.count(QLatin1String(name)) > 0;
  }
};

// Header words are numbered from 1 as in the specification.
int word(const QByteArray& b, int oneBased) { return i16(b, 2 * (oneBased - 1)); }
float floatWord(const QByteArray& b, int oneBased) { return f32(b, 2 * (oneBased - 1)); }

C3d readC3d(const QByteArray& b) {
  C3d c;
  if (b.size() < 1024 || b.size() % 512 != 0) {
    c.error = QStringLiteral("not whole 512-byte blocks");
    return c;
  }
  c.parameterBlock = static_cast<unsigned char>(b[0]);
  c.key = static_cast<unsigned char>(b[1]);
  c.points = word(b, 2);
  c.analogPerFrame = word(b, 3);
  c.firstFrame = word(b, 4);
  c.lastFrame = static_cast<quint16>(word(b, 5));
  c.scale = floatWord(b, 7);
  c.dataStart = word(b, 9);
  c.analogSamplesPerFrame = word(b, 10);
  c.rate = floatWord(b, 11);
  c.eventKey = word(b, 148);

  const int start = (c.parameterBlock - 1) * 512;
  c.processor = static_cast<unsigned char>(b[start + 3]);
  const int blocks = static_cast<unsigned char>(b[start + 2]);
  const int end = start + blocks * 512;
  std::map<int, QString> groupNames;
  std::vector<std::pair<int, std::pair<QString, Parameter>>> parameters;
  int pos = start + 4;
  while (pos + 4 <= end) {
    const int nameLength = std::abs(static_cast<signed char>(b[pos]));
    const int id = static_cast<signed char>(b[pos + 1]);
    if (nameLength == 0) break;
    const QString name = QString::fromLatin1(b.mid(pos + 2, nameLength));
    const int offsetAt = pos + 2 + nameLength;
    const int offset = i16(b, offsetAt);
    int q = offsetAt + 2;
    if (id < 0) {
      const int d = static_cast<unsigned char>(b[q]);
      groupNames[-id] = name;
      c.groupDescriptions[name] = b.mid(q + 1, d);
    } else {
      Parameter p;
      p.type = static_cast<signed char>(b[q]);
      const int nd = static_cast<unsigned char>(b[q + 1]);
      q += 2;
      int count = 1;
      for (int i = 0; i < nd; ++i) {
        p.dims.push_back(static_cast<unsigned char>(b[q + i]));
        count *= p.dims.back();
      }
      q += nd;
      const int bytes = std::abs(p.type) * count;
      p.data = b.mid(q, bytes);
      q += bytes;
      p.description = b.mid(q + 1, static_cast<unsigned char>(b[q]));
      parameters.push_back({id, {name, p}});
    }
    if (offset == 0) break;
    pos = offsetAt + offset;
  }
  for (const auto& [id, entry] : parameters) {
    if (!groupNames.count(id)) {
      c.error = QStringLiteral("parameter %1 of unknown group %2").arg(entry.first).arg(id);
      return c;
    }
    c.groups[groupNames[id]][entry.first] = entry.second;
  }
  const int perFrame = 4 * c.points + c.analogPerFrame;
  const int frames = c.lastFrame - c.firstFrame + 1;
  const qint64 data = static_cast<qint64>(c.dataStart - 1) * 512;
  if (data + static_cast<qint64>(frames) * perFrame * 4 > b.size()) {
    c.error = QStringLiteral("data past the end of the file");
    return c;
  }
  for (int f = 0; f < frames; ++f) {
    std::vector<float> values;
    for (int i = 0; i < perFrame; ++i) {
      values.push_back(f32(b, data + 4 * (f * perFrame + i)));
    }
    c.frames.push_back(std::move(values));
  }
  return c;
}

QByteArray readAll(const QString& path) {
  QFile f(path);
  return f.open(QIODevice::ReadOnly) ? f.readAll() : QByteArray();
}

// --- The writer on hand-made content --------------------------------------------------------

io::C3dContent smallContent() {
  io::C3dContent c;
  c.rate_hz = 100.0;
  c.points = {{QStringLiteral("A"), QStringLiteral("first"), {}},
              {QStringLiteral("LONGER"), QStringLiteral("second point"), {}}};
  c.analogChannels = {{QStringLiteral("G1"), QStringLiteral("gyro"), QStringLiteral("deg/s")},
                      {QStringLiteral("ACC"), QStringLiteral("accel"), QStringLiteral("m/s^2")}};
  for (int f = 0; f < 3; ++f) {
    io::C3dFrame frame;
    frame.points = {{Eigen::Vector3d(1.25 + f, -2.5, 3e3), true},
                    {Eigen::Vector3d(0.1 * f, 7.0, -8.0), f != 1}};
    frame.analog = {0.5 * f, -9.81};
    c.frames.push_back(frame);
  }
  c.events = {{QStringLiteral("Start"), QStringLiteral("d1"), QStringLiteral("Left"), 0.0},
              {QStringLiteral("Late end"), QStringLiteral("d2"), QStringLiteral("General"), 75.5}};
  c.subject = QStringLiteral("MRN-0042");
  c.company = QStringLiteral("Turmell");
  c.software = QStringLiteral("turmell");
  c.version = QStringLiteral("1.2.3");
  c.extraGroup = QStringLiteral("TURMELL");
  c.extraText = {{QStringLiteral("SESSION_ID"), QStringLiteral("17")}};
  return c;
}

TEST(C3dWriter, HeaderAndParametersFollowTheSpecification) {
  QString error;
  const QByteArray bytes = io::c3dFile(smallContent(), &error);
  ASSERT_FALSE(bytes.isEmpty()) << error.toStdString();
  const C3d c = readC3d(bytes);
  ASSERT_TRUE(c.error.isEmpty()) << c.error.toStdString();
  EXPECT_EQ(c.parameterBlock, 2);
  EXPECT_EQ(c.key, 0x50);
  EXPECT_EQ(c.processor, 84);
  EXPECT_EQ(c.eventKey, 12345);
  EXPECT_EQ(c.points, 2);
  EXPECT_EQ(c.analogPerFrame, 2);
  EXPECT_EQ(c.analogSamplesPerFrame, 1);
  EXPECT_EQ(c.firstFrame, 1);
  EXPECT_EQ(c.lastFrame, 3);
  EXPECT_LT(c.scale, 0.0f);
  EXPECT_FLOAT_EQ(c.rate, 100.0f);

  EXPECT_EQ(c.p("POINT", "USED").int16At(0), 2);
  EXPECT_EQ(c.p("POINT", "FRAMES").int16At(0), 3);
  EXPECT_EQ(c.p("POINT", "DATA_START").int16At(0), c.dataStart);
  EXPECT_FLOAT_EQ(c.p("POINT", "SCALE").floatAt(0), c.scale);
  EXPECT_FLOAT_EQ(c.p("POINT", "RATE").floatAt(0), 100.0f);
  EXPECT_EQ(c.p("POINT", "UNITS").strings(), QStringList{QStringLiteral("mm")});
  EXPECT_EQ(c.p("POINT", "LABELS").strings(), (QStringList{"A", "LONGER"}));
  EXPECT_EQ(c.p("POINT", "DESCRIPTIONS").strings(), (QStringList{"first", "second point"}));
  EXPECT_EQ(c.p("POINT", "LABELS").type, -1);

  EXPECT_EQ(c.p("ANALOG", "USED").int16At(0), 2);
  EXPECT_FLOAT_EQ(c.p("ANALOG", "RATE").floatAt(0), 100.0f);
  EXPECT_FLOAT_EQ(c.p("ANALOG", "GEN_SCALE").floatAt(0), 1.0f);
  EXPECT_FLOAT_EQ(c.p("ANALOG", "SCALE").floatAt(1), 1.0f);
  EXPECT_EQ(c.p("ANALOG", "OFFSET").int16At(1), 0);
  EXPECT_EQ(c.p("ANALOG", "LABELS").strings(), (QStringList{"G1", "ACC"}));
  EXPECT_EQ(c.p("ANALOG", "DESCRIPTIONS").strings(), (QStringList{"gyro", "accel"}));
  EXPECT_EQ(c.p("ANALOG", "UNITS").strings(), (QStringList{"deg/s", "m/s^2"}));

  EXPECT_EQ(c.p("EVENT", "USED").int16At(0), 2);
  EXPECT_EQ(c.p("EVENT", "LABELS").strings(), (QStringList{"Start", "Late end"}));
  EXPECT_EQ(c.p("EVENT", "CONTEXTS").strings(), (QStringList{"Left", "General"}));
  EXPECT_EQ(c.p("EVENT", "DESCRIPTIONS").strings(), (QStringList{"d1", "d2"}));
  const Parameter& times = c.p("EVENT", "TIMES");
  ASSERT_EQ(times.dims, (std::vector<int>{2, 2}));
  EXPECT_FLOAT_EQ(times.floatAt(0), 0.0f);
  EXPECT_FLOAT_EQ(times.floatAt(1), 0.0f);
  EXPECT_FLOAT_EQ(times.floatAt(2), 1.0f);   // minutes
  EXPECT_FLOAT_EQ(times.floatAt(3), 15.5f);  // seconds

  EXPECT_EQ(c.p("TRIAL", "ACTUAL_START_FIELD").int16At(0), 1);
  EXPECT_EQ(c.p("TRIAL", "ACTUAL_END_FIELD").int16At(0), 3);
  EXPECT_EQ(c.p("TRIAL", "ACTUAL_END_FIELD").int16At(1), 0);
  EXPECT_EQ(c.p("SUBJECTS", "NAMES").strings(), QStringList{QStringLiteral("MRN-0042")});
  EXPECT_EQ(c.p("SUBJECTS", "USED").int16At(0), 1);
  EXPECT_EQ(c.p("MANUFACTURER", "COMPANY").strings(), QStringList{QStringLiteral("Turmell")});
  EXPECT_EQ(c.p("MANUFACTURER", "SOFTWARE").strings(), QStringList{QStringLiteral("turmell")});
  EXPECT_EQ(c.p("MANUFACTURER", "VERSION_LABEL").strings(), QStringList{QStringLiteral("1.2.3")});
  EXPECT_EQ(c.p("TURMELL", "SESSION_ID").strings(), QStringList{QStringLiteral("17")});
}

TEST(C3dWriter, FramesHoldFloatPointsResidualsAndAnalog) {
  const io::C3dContent in = smallContent();
  const C3d c = readC3d(io::c3dFile(in));
  ASSERT_TRUE(c.error.isEmpty()) << c.error.toStdString();
  ASSERT_EQ(c.frames.size(), 3u);
  for (std::size_t f = 0; f < 3; ++f) {
    const std::vector<float>& v = c.frames[f];
    ASSERT_EQ(v.size(), 10u);
    for (std::size_t k = 0; k < 2; ++k) {
      const io::C3dPoint& p = in.frames[f].points[k];
      if (p.valid) {
        for (int i = 0; i < 3; ++i) EXPECT_EQ(v[4 * k + i], static_cast<float>(p.p[i]));
        EXPECT_EQ(v[4 * k + 3], 0.0f);
      } else {
        EXPECT_EQ(v[4 * k + 3], -1.0f) << "frame " << f << " point " << k;
      }
    }
    EXPECT_EQ(v[8], static_cast<float>(in.frames[f].analog[0]));
    EXPECT_EQ(v[9], static_cast<float>(in.frames[f].analog[1]));
  }
}

TEST(C3dWriter, RefusesContentItCannotWrite) {
  QString error;
  io::C3dContent c = smallContent();
  c.frames.clear();
  EXPECT_TRUE(io::c3dFile(c, &error).isEmpty());
  EXPECT_FALSE(error.isEmpty());
  c = smallContent();
  c.frames[1].analog.pop_back();
  error.clear();
  EXPECT_TRUE(io::c3dFile(c, &error).isEmpty());
  EXPECT_TRUE(error.contains(QLatin1String("does not match"))) << error.toStdString();
  c = smallContent();
  c.rate_hz = 0.0;
  EXPECT_TRUE(io::c3dFile(c).isEmpty());
  c = smallContent();
  c.pointScale = 0.1;
  EXPECT_TRUE(io::c3dFile(c).isEmpty());
}

// --- A stored demo session ------------------------------------------------------------------

struct Demo {
  QTemporaryDir dir;
  QString path;
  std::unique_ptr<storage::Database> db;
  std::unique_ptr<storage::ClinicalRecords> records;
  session::DemoOutcome out;

  Demo() {
    path = dir.filePath(QStringLiteral("clinic.sqlite"));
    storage::DatabaseConfig config = storage::DatabaseConfig::sqlite(path);
    config.actor = QStringLiteral("C3D Test");
    db = storage::Database::open(config);
    if (!db) return;
    records = std::make_unique<storage::ClinicalRecords>(*db);
    session::DemoOptions options;
    options.patientName = QStringLiteral("Zoë Secretname");
    options.side = storage::Side::Right;
    options.flexionTrials = 1;
    options.inversionTrials = 1;
    options.script.movement_s = 2.0;
    options.script.pause_s = 0.5;
    out = session::runDemoSession(*records, options);
  }
  static Demo& get() {
    static Demo d;
    return d;
  }
};

Demo& demo() {
  Demo& d = Demo::get();
  EXPECT_TRUE(d.records) << "cannot open the database";
  EXPECT_TRUE(d.out.sessionId > 0) << d.out.error.toStdString();
  return d;
}

// Every frame against the session's poses, its samples' IMUs and the trials' events.
// `subject`: the SUBJECTS:NAMES expected; empty: the patient's identifier (the identified file).
void expectSession(const C3d& c, Demo& d, const std::vector<qint64>& trialIds,
                   const QString& subject = {}) {
  ASSERT_TRUE(c.error.isEmpty()) << c.error.toStdString();
  std::vector<analysis::LabelledPose> poses;
  std::vector<std::vector<double>> imus;
  std::vector<std::pair<qint64, std::pair<std::size_t, std::size_t>>> spans;
  for (qint64 id : trialIds) {
    std::map<qint64, storage::RawSample> samples;
    for (const storage::RawSample& s : d.records->samples(id)) samples[s.deviceSequence] = s;
    const std::size_t first = poses.size();
    for (const storage::PoseRecord& p : d.records->poses(id)) {
      if (p.status != storage::PoseStatus::Ok) continue;
      poses.push_back(analysis::makePose(analysis::Trial::Neutral, p.A_mm, p.B_mm, p.C_mm));
      const storage::RawSample& s = samples.at(*p.deviceSequence);
      std::vector<double> v;
      for (const Eigen::Vector3d* x :
           {&s.imu1Accel_mps2, &s.imu1Gyro_dps, &s.imu2Accel_mps2, &s.imu2Gyro_dps})
        for (int i = 0; i < 3; ++i) v.push_back((*x)[i]);
      imus.push_back(v);
    }
    spans.push_back({id, {first, poses.size() - 1}});
  }
  ASSERT_FALSE(poses.empty());
  EXPECT_EQ(c.lastFrame - c.firstFrame + 1, static_cast<int>(poses.size()));
  EXPECT_EQ(c.p("POINT", "FRAMES").int16At(0), static_cast<int>(poses.size()));
  EXPECT_EQ(c.p("POINT", "LABELS").strings(), (QStringList{"A", "B", "C", "PM"}));
  EXPECT_EQ(c.p("POINT", "UNITS").strings(), QStringList{QStringLiteral("mm")});
  EXPECT_LT(c.p("POINT", "SCALE").floatAt(0), 0.0f);
  EXPECT_FLOAT_EQ(c.rate, 200.0f);  // the demo device's rate
  EXPECT_FLOAT_EQ(c.p("POINT", "RATE").floatAt(0), 200.0f);
  EXPECT_FLOAT_EQ(c.p("ANALOG", "RATE").floatAt(0), 200.0f);
  EXPECT_EQ(c.analogPerFrame, 12);
  const QStringList units = c.p("ANALOG", "UNITS").strings();
  ASSERT_EQ(units.size(), 12);
  EXPECT_EQ(units[0], QStringLiteral("m/s^2"));
  EXPECT_EQ(units[3], QStringLiteral("deg/s"));
  EXPECT_EQ(c.p("ANALOG", "LABELS").strings()[6], QStringLiteral("IMU2_AX"));
  for (std::size_t f = 0; f < poses.size(); ++f) {
    const std::vector<float>& v = c.frames[f];
    const kinematics::PlatformPoints& p = poses[f].points;
    int k = 0;
    for (const Eigen::Vector3d* x : {&p.A, &p.B, &p.C, &p.PM}) {
      for (int i = 0; i < 3; ++i) ASSERT_EQ(v[4 * k + i], static_cast<float>((*x)[i]));
      ASSERT_EQ(v[4 * k + 3], 0.0f);
      ++k;
    }
    for (int i = 0; i < 12; ++i) ASSERT_EQ(v[16 + i], static_cast<float>(imus[f][i]));
  }
  const QStringList labels = c.p("EVENT", "LABELS").strings();
  const Parameter& times = c.p("EVENT", "TIMES");
  ASSERT_EQ(labels.size(), 2 * static_cast<int>(spans.size()));
  for (std::size_t t = 0; t < spans.size(); ++t) {
    const auto trial = d.records->trial(spans[t].first);
    const QString kind = storage::toString(trial->kind);
    EXPECT_TRUE(labels[2 * t].startsWith(kind, Qt::CaseInsensitive)) << labels[2 * t].toStdString();
    EXPECT_TRUE(labels[2 * t].endsWith(QLatin1String("start")));
    EXPECT_TRUE(labels[2 * t + 1].endsWith(QLatin1String("end")));
    for (int e = 0; e < 2; ++e) {
      const std::size_t frame = e == 0 ? spans[t].second.first : spans[t].second.second;
      const double seconds =
          60.0 * times.floatAt(2 * (2 * t + e)) + times.floatAt(2 * (2 * t + e) + 1);
      EXPECT_NEAR(seconds, static_cast<double>(frame) / 200.0, 1e-3);
    }
  }
  EXPECT_EQ(c.p("EVENT", "CONTEXTS").strings()[0], QStringLiteral("Right"));
  const auto patient = d.records->patient(d.out.patientId);
  EXPECT_EQ(c.p("SUBJECTS", "NAMES").strings(),
            QStringList{subject.isEmpty() ? patient->identifier : subject});
  EXPECT_EQ(c.p("MANUFACTURER", "COMPANY").strings(), QStringList{QStringLiteral("Turmell")});
  EXPECT_EQ(c.p("TRIAL", "ACTUAL_END_FIELD").int16At(0), static_cast<int>(poses.size()));
}

TEST(C3dExport, SessionFramesAreTheAnalysedPosesInOrder) {
  Demo& d = demo();
  ASSERT_TRUE(d.out.sessionId > 0);
  const QString file = d.dir.filePath(QStringLiteral("session.c3d"));
  const report::C3dExportOutcome o =
      report::exportSessionC3d(*d.db, d.out.sessionId, std::nullopt, file);
  ASSERT_TRUE(o.ok) << o.message.toStdString();
  const QByteArray bytes = readAll(file);
  EXPECT_EQ(o.bytes, bytes.size());
  EXPECT_FALSE(bytes.contains("Secretname"));  // the identifier only, never the name
  const C3d c = readC3d(bytes);
  expectSession(c, d, d.out.trialIds);

  // The very poses the session's analysis uses, in its order.
  const auto poses = session::sessionPoses(*d.records, d.out.sessionId);
  ASSERT_EQ(c.frames.size(), poses.size());
  for (std::size_t f = 0; f < poses.size(); ++f)
    for (int i = 0; i < 3; ++i) ASSERT_EQ(c.frames[f][i], static_cast<float>(poses[f].points.A[i]));

  const auto entries = storage::auditEntries(*d.db, QStringLiteral("sessions"), d.out.sessionId);
  ASSERT_FALSE(entries.empty());
  const QJsonObject last = QJsonDocument::fromJson(entries.back().newValues.toUtf8()).object();
  EXPECT_EQ(entries.back().operation, QStringLiteral("EXPORT"));
  EXPECT_EQ(last.value(QStringLiteral("event")).toString(), QStringLiteral("c3d exported"));
  EXPECT_EQ(last.value(QStringLiteral("sha256")).toString(), o.sha256);
  EXPECT_EQ(last.value(QStringLiteral("frames")).toInt(), o.frames);
}

TEST(C3dExport, PseudonymisedFileNamesNobody) {
  Demo& d = demo();
  ASSERT_TRUE(d.out.sessionId > 0);
  const auto patient = d.records->patient(d.out.patientId);
  ASSERT_TRUE(patient);
  const auto pseudonym = storage::patientPseudonym(*d.db, d.out.patientId);
  ASSERT_TRUE(pseudonym);
  const QString file = d.dir.filePath(QStringLiteral("pseudonymised.c3d"));
  const report::C3dExportOutcome o =
      report::exportSessionC3d(*d.db, d.out.sessionId, std::nullopt, file, true);
  ASSERT_TRUE(o.ok) << o.message.toStdString();
  const QByteArray bytes = readAll(file);
  EXPECT_FALSE(bytes.contains(patient->identifier.toUtf8()));
  EXPECT_FALSE(bytes.contains("Secretname"));
  // The same frames, events and parameters as the identified file; the pseudonym as subject.
  expectSession(readC3d(bytes), d, d.out.trialIds, *pseudonym);
  const auto entries = storage::auditEntries(*d.db, QStringLiteral("sessions"), d.out.sessionId);
  ASSERT_FALSE(entries.empty());
  const QJsonObject last = QJsonDocument::fromJson(entries.back().newValues.toUtf8()).object();
  EXPECT_EQ(last.value(QStringLiteral("event")).toString(), QStringLiteral("c3d exported"));
  EXPECT_TRUE(last.value(QStringLiteral("pseudonymised")).toBool());

  // The command line: the C3D and the poses CSV's header carry the pseudonym, not the patient.
  const QString cliFile = d.dir.filePath(QStringLiteral("cli-pseudonymised.c3d"));
  const QString csv = d.dir.filePath(QStringLiteral("cli-pseudonymised.csv"));
  const CliResult r =
      runCli({QStringLiteral("export"), QStringLiteral("--pseudonymise"), QStringLiteral("--c3d"),
              cliFile, QStringLiteral("--poses"), csv, QStringLiteral("--database"), d.path,
              QStringLiteral("--session"), QString::number(d.out.sessionId)});
  ASSERT_EQ(r.exitCode, 0) << r.errLine().toStdString();
  expectSession(readC3d(readAll(cliFile)), d, d.out.trialIds, *pseudonym);
  const QByteArray text = readAll(csv);
  EXPECT_TRUE(text.contains(pseudonym->toUtf8())) << text.left(200).toStdString();
  EXPECT_FALSE(text.contains(patient->identifier.toUtf8()));
  EXPECT_FALSE(text.contains("Secretname"));
}

TEST(C3dExport, OneTrialAlone) {
  Demo& d = demo();
  ASSERT_GE(d.out.trialIds.size(), 2u);
  const qint64 trial = d.out.trialIds[1];
  const QString file = d.dir.filePath(QStringLiteral("trial.c3d"));
  const report::C3dExportOutcome o = report::exportSessionC3d(*d.db, d.out.sessionId, trial, file);
  ASSERT_TRUE(o.ok) << o.message.toStdString();
  expectSession(readC3d(readAll(file)), d, {trial});
}

TEST(C3dExport, ErrorsWriteNothing) {
  Demo& d = demo();
  const QString file = d.dir.filePath(QStringLiteral("never.c3d"));
  auto o = report::exportSessionC3d(*d.db, 9999, std::nullopt, file);
  EXPECT_FALSE(o.ok);
  EXPECT_EQ(o.message, QStringLiteral("session 9999 does not exist"));
  o = report::exportSessionC3d(*d.db, d.out.sessionId, 9999, file);
  EXPECT_EQ(o.message, QStringLiteral("trial 9999 is not in session %1").arg(d.out.sessionId));
  const qint64 trial = d.out.trialIds.back();
  ASSERT_TRUE(d.records->setTrialExclusion(trial, true, QStringLiteral("C3D test")));
  o = report::exportSessionC3d(*d.db, d.out.sessionId, trial, file);
  EXPECT_EQ(o.message, QStringLiteral("trial %1 is not accepted (complete, excluded)").arg(trial));
  ASSERT_TRUE(d.records->setTrialExclusion(trial, false, {}));
  EXPECT_FALSE(QFile::exists(file));
}

TEST(C3dExport, CommandLineWritesTheSameFileAndOneLineErrors) {
  Demo& d = demo();
  const QString file = d.dir.filePath(QStringLiteral("cli.c3d"));
  const QString session = QString::number(d.out.sessionId);
  CliResult r =
      runCli({QStringLiteral("export"), QStringLiteral("--c3d"), file, QStringLiteral("--database"),
              d.path, QStringLiteral("--session"), session});
  ASSERT_EQ(r.exitCode, 0) << r.errLine().toStdString();
  EXPECT_TRUE(r.err.isEmpty()) << r.errLine().toStdString();
  expectSession(readC3d(readAll(file)), d, d.out.trialIds);

  const QString never = d.dir.filePath(QStringLiteral("cli-never.c3d"));
  r = runCli({QStringLiteral("export"), QStringLiteral("--c3d"), never,
              QStringLiteral("--database"), d.path, QStringLiteral("--session"),
              QStringLiteral("9999")});
  EXPECT_EQ(r.exitCode, 1);
  EXPECT_EQ(r.errLine(), QStringLiteral("turmell-cli export: session 9999 does not exist"));
  r = runCli({QStringLiteral("export"), QStringLiteral("--c3d"), never,
              QStringLiteral("--database"), d.path, QStringLiteral("--session"), session,
              QStringLiteral("--trial"), QStringLiteral("9999")});
  EXPECT_EQ(r.exitCode, 1);
  EXPECT_EQ(r.errLine(),
            QStringLiteral("turmell-cli export: trial 9999 is not in session %1").arg(session));
  r = runCli({QStringLiteral("export"), QStringLiteral("--c3d"), never,
              QStringLiteral("--database"), d.path, QStringLiteral("--session"), session,
              QStringLiteral("--trial"), QStringLiteral("x")});
  EXPECT_EQ(r.exitCode, 2);
  EXPECT_EQ(r.errLine(), QStringLiteral("turmell-cli export: --trial \"x\" is not a trial id"));
  // A folder where the file should go: the one-line reason, no audit entry's second line.
  r = runCli({QStringLiteral("export"), QStringLiteral("--c3d"), d.dir.path(),
              QStringLiteral("--database"), d.path, QStringLiteral("--session"), session});
  EXPECT_EQ(r.exitCode, 1);
  EXPECT_EQ(r.err.count('\n'), 1) << r.errLine().toStdString();
  EXPECT_FALSE(QFile::exists(never));
}

}  // namespace
}  // namespace turmell::test
