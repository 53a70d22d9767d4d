#include "turmell/report/ReportCharts.h"

#include <Eigen/Geometry>
#include <QPainter>
#include <QPainterPath>
#include <algorithm>
#include <cmath>
#include <map>

#include "ChartStyle.h"
#include "turmell/analysis/Manifold.h"
#include "turmell/geometry/OrthographicView.h"

namespace turmell::report {
namespace {

using namespace chart;

QColor trialColour(storage::TrialKind kind) {
  switch (kind) {
    case storage::TrialKind::Flexion:
      return kFlexion;
    case storage::TrialKind::Inversion:
      return kInversion;
    case storage::TrialKind::Neutral:
      break;
  }
  return kNeutral;
}

}  // namespace

QImage renderManifoldChart(const ReportData& data, const ReportText& t, QSize size) {
  QImage image = blank(size);
  QPainter p(&image);
  p.setRenderHint(QPainter::Antialiasing);
  p.setRenderHint(QPainter::TextAntialiasing);
  const double unit = size.width() / 480.0;  // drawn for a 480-unit wide chart
  const QRectF plot(62 * unit, 14 * unit, size.width() - 78 * unit,
                    size.height() - 14 * unit - 78 * unit);
  if (!data.model || !data.result) {
    noData(p, plot,
           t(QT_TRANSLATE_NOOP("Report",
                               "No stored result: the session has not been "
                               "analysed.")),
           unit);
    return image;
  }

  // The chart's extent: every solved angle and the stored ROM, with a margin.
  const storage::Result& r = *data.result;
  double lo1 = -r.plantarflexion_deg.value_or(0.0), hi1 = r.dorsiflexion_deg.value_or(0.0);
  double lo2 = -r.eversion_deg.value_or(0.0), hi2 = r.inversion_deg.value_or(0.0);
  for (const TrialReport& tr : data.trials)
    for (const Eigen::Vector2d& a : tr.theta_deg) {
      if (!a.allFinite()) continue;
      lo1 = std::min(lo1, a.x());
      hi1 = std::max(hi1, a.x());
      lo2 = std::min(lo2, a.y());
      hi2 = std::max(hi2, a.y());
    }
  const double m1 = std::max(3.0, 0.08 * (hi1 - lo1)), m2 = std::max(3.0, 0.08 * (hi2 - lo2));
  lo1 -= m1;
  hi1 += m1;
  lo2 -= m2;
  hi2 += m2;
  auto toPx = [&](double th1, double th2) {
    return QPointF(plot.left() + (th1 - lo1) / (hi1 - lo1) * plot.width(),
                   plot.bottom() - (th2 - lo2) / (hi2 - lo2) * plot.height());
  };

  // Grid and ticks.
  p.setFont(font(10 * unit));
  const QFontMetricsF fm(p.font());
  const double step1 = niceStep(hi1 - lo1, 8), step2 = niceStep(hi2 - lo2, 6);
  for (double v = std::ceil(lo1 / step1) * step1; v <= hi1; v += step1) {
    const QPointF a = toPx(v, lo2), b = toPx(v, hi2);
    p.setPen(QPen(std::abs(v) < 1e-9 ? kNeutral : kGrid, (std::abs(v) < 1e-9 ? 1.2 : 0.8) * unit));
    p.drawLine(a, b);
    p.setPen(kInk);
    const QString label = t.number(v, 0);
    p.drawText(QPointF(a.x() - fm.horizontalAdvance(label) / 2, a.y() + fm.ascent() + 4 * unit),
               label);
  }
  for (double v = std::ceil(lo2 / step2) * step2; v <= hi2; v += step2) {
    const QPointF a = toPx(lo1, v), b = toPx(hi1, v);
    p.setPen(QPen(std::abs(v) < 1e-9 ? kNeutral : kGrid, (std::abs(v) < 1e-9 ? 1.2 : 0.8) * unit));
    p.drawLine(a, b);
    p.setPen(kInk);
    const QString label = t.number(v, 0);
    p.drawText(QPointF(a.x() - fm.horizontalAdvance(label) - 5 * unit, a.y() + fm.ascent() / 2 - 1),
               label);
  }

  // The visited region of the fit's samples.
  const std::vector<Eigen::Vector2d> outline = analysis::romOutline(data.fitAngles_deg());
  if (outline.size() >= 3) {
    QPolygonF poly;
    for (const Eigen::Vector2d& a : outline) poly << toPx(a.x(), a.y());
    QColor fill = kRegion;
    fill.setAlpha(40);
    p.setPen(QPen(kRegion, 1.5 * unit));
    p.setBrush(fill);
    p.drawPolygon(poly);
    p.setBrush(Qt::NoBrush);
  }

  // The stored ROM limits.
  p.setPen(QPen(kInk, 1.2 * unit, Qt::DashLine));
  if (r.dorsiflexion_deg)
    p.drawLine(toPx(*r.dorsiflexion_deg, lo2), toPx(*r.dorsiflexion_deg, hi2));
  if (r.plantarflexion_deg)
    p.drawLine(toPx(-*r.plantarflexion_deg, lo2), toPx(-*r.plantarflexion_deg, hi2));
  if (r.inversion_deg) p.drawLine(toPx(lo1, *r.inversion_deg), toPx(hi1, *r.inversion_deg));
  if (r.eversion_deg) p.drawLine(toPx(lo1, -*r.eversion_deg), toPx(hi1, -*r.eversion_deg));

  // Trajectories.
  p.setClipRect(plot);
  for (const TrialReport& tr : data.trials) {
    const QColor c = trialColour(tr.trial.kind);
    if (tr.trial.kind == storage::TrialKind::Neutral) {
      p.setPen(Qt::NoPen);
      p.setBrush(c);
      for (const Eigen::Vector2d& a : tr.theta_deg)
        if (a.allFinite()) p.drawEllipse(toPx(a.x(), a.y()), 1.6 * unit, 1.6 * unit);
      p.setBrush(Qt::NoBrush);
      continue;
    }
    QPainterPath path;
    bool started = false;
    for (const Eigen::Vector2d& a : tr.theta_deg) {
      if (!a.allFinite()) continue;
      if (!started)
        path.moveTo(toPx(a.x(), a.y()));
      else
        path.lineTo(toPx(a.x(), a.y()));
      started = true;
    }
    QColor line = c;
    if (!tr.usedInFit) line.setAlpha(90);
    p.setPen(QPen(line, 1.6 * unit, tr.usedInFit ? Qt::SolidLine : Qt::DotLine));
    p.drawPath(path);
  }
  p.setClipping(false);

  // Frame, axis titles, legend.
  p.setPen(QPen(kInk, 1.0 * unit));
  p.drawRect(plot);
  p.setFont(font(11 * unit));
  const QString x = t(QT_TRANSLATE_NOOP("Report",
                                        "θ1 talocrural (°): plantarflexion − / + "
                                        "dorsiflexion"));
  p.drawText(QRectF(plot.left(), plot.bottom() + 20 * unit, plot.width(), 18 * unit),
             Qt::AlignHCenter | Qt::AlignTop, x);
  p.save();
  p.translate(14 * unit, plot.center().y());
  p.rotate(-90);
  p.drawText(QRectF(-plot.height() / 2, -9 * unit, plot.height(), 18 * unit), Qt::AlignCenter,
             t(QT_TRANSLATE_NOOP("Report", "θ2 subtalar (°): eversion − / + inversion")));
  p.restore();
  p.setFont(font(10 * unit));
  QPointF at(plot.left(), size.height() - 16 * unit);
  at.rx() += legendEntry(p, at, kRegion, t(QT_TRANSLATE_NOOP("Report", "visited region")), unit,
                         Qt::SolidLine, true);
  at.rx() += legendEntry(p, at, kFlexion, t(QT_TRANSLATE_NOOP("Report", "flexion")), unit);
  at.rx() += legendEntry(p, at, kInversion, t(QT_TRANSLATE_NOOP("Report", "inversion")), unit);
  legendEntry(p, at, kInk, t(QT_TRANSLATE_NOOP("Report", "stored ROM")), unit, Qt::DashLine);
  return image;
}

QImage renderSnapshot(const ReportData& data, const ReportText& t, QSize size) {
  QImage image = blank(size);
  QPainter p(&image);
  p.setRenderHint(QPainter::Antialiasing);
  p.setRenderHint(QPainter::TextAntialiasing);
  const double unit = size.width() / 480.0;

  // Orthographic camera: azimuth 35° from the +x axis towards −y, elevation 22°; base z up.
  const auto camera = geometry::OrthographicView::at(35.0, 22.0);
  auto project = [&](const Eigen::Vector3d& q) { return camera.project(q); };

  // What is drawn, to fit the view around it.
  const kinematics::PlatformPoints platform =
      data.model ? data.model->neutral : data.profile.homeVertices_base();
  std::vector<Eigen::Vector3d> extent{platform.A, platform.B, platform.C};
  for (const device::Sensor& s : data.profile.sensors) extent.push_back(s.anchor_base_mm);
  for (const TrialReport& tr : data.trials)
    for (const storage::PoseRecord& pose : tr.poses)
      if (pose.status == storage::PoseStatus::Ok)
        for (const Eigen::Vector3d* v : {&pose.A_mm, &pose.B_mm, &pose.C_mm}) extent.push_back(*v);
  // The axes are drawn 120 mm each side of their point nearest the platform centre.
  auto axisEnds = [&](const storage::AxisResult& a) {
    const Eigen::Vector3d d = a.direction.normalized();
    const Eigen::Vector3d centre = a.point_mm + d * d.dot(platform.PM - a.point_mm);
    return std::pair<Eigen::Vector3d, Eigen::Vector3d>(centre - 120.0 * d, centre + 120.0 * d);
  };
  if (data.result)
    for (const storage::AxisResult* a : {&data.result->tc, &data.result->st}) {
      const auto [from, to] = axisEnds(*a);
      extent.push_back(from);
      extent.push_back(to);
    }
  Eigen::Vector2d lo(1e18, 1e18), hi(-1e18, -1e18);
  for (const Eigen::Vector3d& q : extent) {
    const Eigen::Vector2d s = project(q);
    lo = lo.cwiseMin(s);
    hi = hi.cwiseMax(s);
  }
  const QRectF view(24 * unit, 20 * unit, size.width() - 84 * unit, size.height() - 60 * unit);
  const double scale = std::min(view.width() / std::max(1.0, hi.x() - lo.x()),
                                view.height() / std::max(1.0, hi.y() - lo.y()));
  const Eigen::Vector2d mid = (lo + hi) / 2;
  auto px = [&](const Eigen::Vector3d& q) {
    const Eigen::Vector2d s = project(q) - mid;
    return QPointF(view.center().x() + s.x() * scale, view.center().y() - s.y() * scale);
  };

  // Base modules: their wire exits and the plate through the module centres.
  std::map<char, std::vector<Eigen::Vector3d>> modules;
  for (const device::Sensor& s : data.profile.sensors)
    modules[s.module].push_back(s.anchor_base_mm);
  QPolygonF plate;
  for (const auto& [name, anchors] : modules) {
    Eigen::Vector3d c = Eigen::Vector3d::Zero();
    for (const Eigen::Vector3d& a : anchors) c += a;
    c /= static_cast<double>(anchors.size());
    plate << px(c);
  }
  p.setPen(QPen(QColor(0x9a, 0xa5, 0xae), 1.2 * unit));
  p.setBrush(QColor(0xee, 0xf1, 0xf3));
  p.drawPolygon(plate);
  p.setFont(font(11 * unit, true));
  for (const auto& [name, anchors] : modules) {
    QPolygonF module;
    for (const Eigen::Vector3d& a : anchors) module << px(a);
    p.setPen(QPen(kInk, 1.2 * unit));
    p.setBrush(QColor(0x55, 0x60, 0x6a));
    if (module.size() >= 3)
      p.drawPolygon(module);
    else
      p.drawPolyline(module);
    for (const QPointF& q : module) p.drawEllipse(q, 2.5 * unit, 2.5 * unit);
    // The label centred above the module, inside the picture.
    p.setPen(kInk);
    const QString label =
        t(QT_TRANSLATE_NOOP("Report", "module")) + QLatin1Char(' ') + QLatin1Char(name);
    const QRectF box = module.boundingRect();
    const double width = QFontMetricsF(p.font()).horizontalAdvance(label);
    const double x =
        std::clamp(box.center().x() - width / 2, 2 * unit, size.width() - width - 2 * unit);
    const QFontMetricsF fm(p.font());
    const QPointF at(x, box.top() - 8 * unit);
    p.fillRect(QRectF(at.x() - 2 * unit, at.y() - fm.ascent(), width + 4 * unit, fm.height()),
               QColor(255, 255, 255, 200));
    p.drawText(at, label);
  }
  p.setBrush(Qt::NoBrush);

  // Wires at the neutral pose.
  p.setPen(QPen(QColor(0xb0, 0xb8, 0xbf), 0.8 * unit));
  for (const device::Sensor& s : data.profile.sensors)
    p.drawLine(px(s.anchor_base_mm), px(device::vertexOf(platform, s.vertex)));

  // Trajectories of the vertices.
  for (const TrialReport& tr : data.trials) {
    if (tr.trial.kind == storage::TrialKind::Neutral) continue;
    QColor c = trialColour(tr.trial.kind);
    c.setAlpha(tr.usedInFit ? 200 : 70);
    p.setPen(QPen(c, 1.0 * unit));
    for (int v = 0; v < 3; ++v) {
      QPolygonF line;
      for (const storage::PoseRecord& pose : tr.poses) {
        if (pose.status != storage::PoseStatus::Ok) continue;
        line << px(v == 0 ? pose.A_mm : v == 1 ? pose.B_mm : pose.C_mm);
      }
      p.drawPolyline(line);
    }
  }

  // The platform at the neutral pose.
  QPolygonF tri{px(platform.A), px(platform.B), px(platform.C)};
  p.setPen(QPen(kInk, 1.6 * unit));
  p.setBrush(QColor(0xf2, 0xc1, 0x4e, 150));
  p.drawPolygon(tri);
  p.setBrush(Qt::NoBrush);
  p.setFont(font(10 * unit, true));
  const char* names[] = {"A", "B", "C"};
  for (int i = 0; i < 3; ++i)
    p.drawText(tri[i] + QPointF(4 * unit, 12 * unit), QLatin1String(names[i]));

  // The axes, with their sagittal points.
  auto drawAxis = [&](const storage::AxisResult& axis, const QColor& c, const QString& label) {
    const auto [from, to] = axisEnds(axis);
    const QPointF a = px(from), b = px(to);
    p.setPen(QPen(c, 2.4 * unit));
    p.drawLine(a, b);
    p.setBrush(c);
    p.drawEllipse(px(axis.point_mm), 3.0 * unit, 3.0 * unit);
    p.setBrush(Qt::NoBrush);
    p.setFont(font(12 * unit, true));
    p.drawText(b + QPointF(4 * unit, 0), label);
  };
  if (data.result) {
    drawAxis(data.result->tc, kTc, QStringLiteral("TC"));
    drawAxis(data.result->st, kSt, QStringLiteral("ST"));
  }

  // The base frame's axes at the origin, 60 mm long.
  p.setFont(font(10 * unit));
  const QPointF o = px(Eigen::Vector3d::Zero());
  const char* axisNames[] = {"x", "y", "z"};
  for (int i = 0; i < 3; ++i) {
    const QPointF e = px(60.0 * Eigen::Vector3d::Unit(i));
    p.setPen(QPen(kNeutral, 1.2 * unit));
    p.drawLine(o, e);
    p.drawText(e + QPointF(3 * unit, -3 * unit), QLatin1String(axisNames[i]));
  }

  p.setFont(font(10 * unit));
  QPointF at(view.left(), size.height() - 14 * unit);
  at.rx() += legendEntry(p, at, kTc, t(QT_TRANSLATE_NOOP("Report", "TC axis")), unit);
  at.rx() += legendEntry(p, at, kSt, t(QT_TRANSLATE_NOOP("Report", "ST axis")), unit);
  at.rx() += legendEntry(p, at, kFlexion, t(QT_TRANSLATE_NOOP("Report", "flexion")), unit);
  legendEntry(p, at, kInversion, t(QT_TRANSLATE_NOOP("Report", "inversion")), unit);
  if (!data.result)
    noData(p, view,
           t(QT_TRANSLATE_NOOP("Report", "No stored result: the session has not been analysed.")),
           unit);
  return image;
}

}  // namespace turmell::report
