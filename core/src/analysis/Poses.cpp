#include "turmell/analysis/Poses.h"

#include <QFile>
#include <QList>
#include <QStringList>
#include <algorithm>
#include <array>
#include <cmath>

#include "turmell/io/Csv.h"

namespace turmell::analysis {

QString trialName(Trial trial) {
  switch (trial) {
    case Trial::Neutral:
      return QStringLiteral("neutral");
    case Trial::Flexion:
      return QStringLiteral("flexion");
    case Trial::Inversion:
      return QStringLiteral("inversion");
  }
  return {};
}

std::optional<Trial> parseTrialName(const QString& name) {
  for (Trial t : {Trial::Neutral, Trial::Flexion, Trial::Inversion}) {
    if (name == trialName(t)) return t;
  }
  return std::nullopt;
}

LabelledPose makePose(Trial trial, const Eigen::Vector3d& A, const Eigen::Vector3d& B,
                      const Eigen::Vector3d& C) {
  LabelledPose p;
  p.trial = trial;
  p.points = kinematics::PlatformPoints{A, B, C, (A + B + C) / 3.0};
  return p;
}

int minimumSamples(Trial trial) {
  // A circle through one trajectory needs three points; five leave some redundancy. One neutral
  // sample is enough to define the zero pose.
  return trial == Trial::Neutral ? 1 : 5;
}

std::array<int, 3> countByTrial(const std::vector<LabelledPose>& poses) {
  std::array<int, 3> n{0, 0, 0};
  for (const LabelledPose& p : poses) ++n[static_cast<int>(p.trial)];
  return n;
}

std::variant<std::vector<LabelledPose>, QString> parsePosesCsv(const QByteArray& csv) {
  static const QStringList kColumns{
      QStringLiteral("trial"), QStringLiteral("A_x"), QStringLiteral("A_y"), QStringLiteral("A_z"),
      QStringLiteral("B_x"),   QStringLiteral("B_y"), QStringLiteral("B_z"), QStringLiteral("C_x"),
      QStringLiteral("C_y"),   QStringLiteral("C_z")};
  // Two optional columns: a re-expressed base slip's offset group and scale (Poses.h).
  static const QStringList kOffsetColumns{QStringLiteral("offset_group"),
                                          QStringLiteral("offset_scale")};
  static const QStringList kWithOffsets = kColumns + kOffsetColumns;
  std::vector<LabelledPose> poses;
  std::array<QList<int>, 3> linesOf;
  io::CsvReader reader(csv);
  io::CsvRecord record;
  bool seenData = false;
  std::optional<qsizetype> width;  // from the header, or from the first row
  while (reader.next(&record)) {
    const int lineNo = record.line;
    QStringList& fields = record.fields;
    for (QString& f : fields) f = f.trimmed();
    const auto at = [&](int field, const QString& what) {
      return io::csvError(lineNo, record.columns[static_cast<std::size_t>(field)], what);
    };
    if (!seenData && fields.value(0) == QLatin1String("trial")) {
      if (fields != kColumns && fields != kWithOffsets)
        return at(0,
                  QStringLiteral("header must be \"%1\" (optionally followed by \"%2\")")
                      .arg(kColumns.join(QLatin1Char(',')), kOffsetColumns.join(QLatin1Char(','))));
      seenData = true;
      width = fields.size();
      continue;
    }
    seenData = true;
    if (!width && fields.size() == kWithOffsets.size()) width = fields.size();
    const qsizetype expected = width.value_or(kColumns.size());
    if (fields.size() != expected)
      return at(static_cast<int>(fields.size()) - 1,
                QStringLiteral("expected %1 comma-separated fields, found %2")
                    .arg(expected)
                    .arg(fields.size()));
    if (!width) width = expected;
    const std::optional<Trial> trial = parseTrialName(fields[0]);
    if (!trial)
      return at(0, QStringLiteral("unknown trial \"%1\" (expected neutral, flexion or inversion)")
                       .arg(fields[0]));
    double v[9];
    for (int k = 0; k < 9; ++k) {
      bool ok = false;
      v[k] = fields[k + 1].toDouble(&ok);
      if (!ok || !std::isfinite(v[k]))
        return at(
            k + 1,
            QStringLiteral("%1 \"%2\" is not a finite number").arg(kColumns[k + 1], fields[k + 1]));
    }
    LabelledPose pose =
        makePose(*trial, {v[0], v[1], v[2]}, {v[3], v[4], v[5]}, {v[6], v[7], v[8]});
    pose.sourceLine = lineNo;
    if (expected == kWithOffsets.size()) {
      bool ok = false;
      const int group = fields[10].isEmpty() ? -1 : fields[10].toInt(&ok);
      if (!fields[10].isEmpty() && (!ok || group < -1))
        return at(10, QStringLiteral("offset_group \"%1\" is not a group number (or -1 or empty "
                                     "for none)")
                          .arg(fields[10]));
      if (group >= 0) {
        const double scale = fields[11].toDouble(&ok);
        if (!ok || !std::isfinite(scale))
          return at(11,
                    QStringLiteral("offset_scale \"%1\" is not a finite number").arg(fields[11]));
        pose.offsetGroup = group;
        pose.offsetScale = scale;
      }
    }
    const Eigen::Vector3d& A = pose.points.A;
    const Eigen::Vector3d& B = pose.points.B;
    const Eigen::Vector3d& C = pose.points.C;
    if ((B - A).cross(C - A).norm() < 1e-6)
      return at(1, QStringLiteral("vertices A, B, C are collinear"));
    linesOf[static_cast<int>(*trial)].append(lineNo);
    poses.push_back(std::move(pose));
  }
  if (!reader.error().isEmpty()) return reader.error();
  for (Trial t : {Trial::Neutral, Trial::Flexion, Trial::Inversion}) {
    const QList<int>& l = linesOf[static_cast<int>(t)];
    if (l.size() >= minimumSamples(t)) continue;
    QString where =
        l.isEmpty() ? QStringLiteral("none found")
                    : QStringLiteral("found %1, on line%2 %3")
                          .arg(l.size())
                          .arg(l.size() > 1 ? QStringLiteral("s") : QString())
                          .arg(l.size() > 1 ? QStringLiteral("%1–%2").arg(l.first()).arg(l.last())
                                            : QString::number(l.first()));
    return QStringLiteral("trial \"%1\" needs at least %2 samples (%3)")
        .arg(trialName(t))
        .arg(minimumSamples(t))
        .arg(where);
  }
  return poses;
}

std::variant<std::vector<LabelledPose>, QString> loadPosesCsv(const QString& path) {
  QFile file(path);
  if (!file.open(QIODevice::ReadOnly))
    return QStringLiteral("cannot read poses file %1: %2").arg(path, file.errorString());
  auto result = parsePosesCsv(file.readAll());
  if (auto* message = std::get_if<QString>(&result))
    return QStringLiteral("%1: %2").arg(path, *message);
  return result;
}

QByteArray posesToCsv(const std::vector<LabelledPose>& poses) {
  const bool offsets = std::any_of(poses.begin(), poses.end(),
                                   [](const LabelledPose& p) { return p.offsetGroup >= 0; });
  QByteArray out = "trial,A_x,A_y,A_z,B_x,B_y,B_z,C_x,C_y,C_z";
  out += offsets ? ",offset_group,offset_scale\n" : "\n";
  for (const LabelledPose& p : poses) {
    out += trialName(p.trial).toLatin1();
    for (const Eigen::Vector3d* v : {&p.points.A, &p.points.B, &p.points.C}) {
      for (int k = 0; k < 3; ++k) out += ',' + QByteArray::number((*v)[k], 'g', 17);
    }
    if (offsets && p.offsetGroup >= 0)
      out += ',' + QByteArray::number(p.offsetGroup) + ',' +
             QByteArray::number(p.offsetScale, 'g', 17);
    else if (offsets)
      out += ",-1,0";
    out += '\n';
  }
  return out;
}

}  // namespace turmell::analysis
