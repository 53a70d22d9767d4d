#pragma once

#include <QStyledItemDelegate>

namespace turmell::ui {

// The Results view's clinical summary draws each value against its reference in the table's last
// column: a ROM value as a bar from 0 with its 95 % interval and a tick at the normal value; an
// axis angle as a point with its interval on a ±20° scale around the published mean, which is
// drawn as a line (means only are published: no band is drawn that no source gives). The item's
// data roles hold the numbers (degrees; invalid QVariant: not known).
class ClinicalBarDelegate : public QStyledItemDelegate {
 public:
  enum Role {
    ValueRole = Qt::UserRole + 40,
    Ci95Role,
    ReferenceRole,
    RangeOfMotionRole,
  };
  using QStyledItemDelegate::QStyledItemDelegate;

  void paint(QPainter* painter, const QStyleOptionViewItem& option,
             const QModelIndex& index) const override;
  QSize sizeHint(const QStyleOptionViewItem& option, const QModelIndex& index) const override;

  // The scale a row is drawn on, degrees: [lo, hi].
  static std::pair<double, double> scale(bool rangeOfMotion, double value_deg, double ci95_deg,
                                         double reference_deg);
};

}  // namespace turmell::ui
