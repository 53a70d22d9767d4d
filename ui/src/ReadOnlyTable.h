#pragma once

#include <QHeaderView>
#include <QStringList>
#include <QTableWidget>

// The read-only tables of the Results and Progress views (header-only, private to turmell_ui).
namespace turmell::ui {

// A table of text the user reads and selects by row but does not edit; it never scrolls inside
// itself (see fitTableHeight): its column of the view scrolls as a whole.
inline QTableWidget* makeReadOnlyTable(QWidget* parent, const QStringList& headers) {
  auto* t = new QTableWidget(parent);
  t->setColumnCount(static_cast<int>(headers.size()));
  t->setHorizontalHeaderLabels(headers);
  t->verticalHeader()->setVisible(true);
  t->setEditTriggers(QAbstractItemView::NoEditTriggers);
  t->setSelectionBehavior(QAbstractItemView::SelectRows);
  t->setWordWrap(false);
  t->horizontalHeader()->setStretchLastSection(true);
  t->setVerticalScrollBarPolicy(Qt::ScrollBarAlwaysOff);
  t->setSizeAdjustPolicy(QAbstractScrollArea::AdjustIgnored);
  return t;
}

// A table as tall as its rows, so that it does not scroll inside a strip.
inline void fitTableHeight(QTableWidget* t) {
  int h = t->horizontalHeader()->isHidden() ? 0 : t->horizontalHeader()->sizeHint().height();
  for (int r = 0; r < t->rowCount(); ++r) h += t->rowHeight(r);
  t->setFixedHeight(h + 2 * t->frameWidth() + 2);
}

// A cell the user can select but not edit.
inline QTableWidgetItem* readOnlyItem(const QString& text) {
  auto* i = new QTableWidgetItem(text);
  i->setFlags(Qt::ItemIsEnabled | Qt::ItemIsSelectable);
  return i;
}

}  // namespace turmell::ui
