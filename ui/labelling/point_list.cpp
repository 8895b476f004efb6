#include "labelling/point_list.h"

#include <QHeaderView>
#include <QPainter>

#include "labelling/skeleton_template.h"

namespace fj::ui::labelling {
namespace {

enum Column { NameColumn, KeysColumn, StateColumn, PositionColumn };

QIcon swatch(int keypoint, int visibility, bool suggested) {
  QPixmap pm(14, 14);
  pm.fill(Qt::transparent);
  QPainter p(&pm);
  p.setRenderHint(QPainter::Antialiasing);
  const QColor c = fingerColour(keypoint);
  if (suggested) {
    p.setPen(QPen(QColor(0xe0, 0x40, 0xfb), 1.6, Qt::DashLine));
    p.drawEllipse(QRectF(2, 2, 10, 10));
  } else if (visibility == 2) {
    p.setPen(QPen(c.darker(140), 1));
    p.setBrush(c);
    p.drawEllipse(QRectF(2, 2, 10, 10));
  } else if (visibility == 1) {
    p.setPen(QPen(c, 2.2));
    p.drawEllipse(QRectF(2.5, 2.5, 9, 9));
  } else {
    p.setPen(QPen(c.lighter(130), 1, Qt::DotLine));
    p.drawEllipse(QRectF(2.5, 2.5, 9, 9));
  }
  return QIcon(pm);
}

}  // namespace

PointList::PointList(QWidget* parent) : QTreeWidget(parent) {
  setColumnCount(4);
  setHeaderLabels({tr("Point"), tr("Keys"), tr("State"), tr("Position (px)")});
  setRootIsDecorated(false);
  setUniformRowHeights(true);
  setSelectionMode(QAbstractItemView::SingleSelection);
  setAllColumnsShowFocus(true);
  setFocusPolicy(Qt::ClickFocus);  // the keys belong to the canvas
  header()->setStretchLastSection(true);
  header()->setSectionResizeMode(NameColumn, QHeaderView::ResizeToContents);
  header()->setSectionResizeMode(KeysColumn, QHeaderView::ResizeToContents);
  header()->setSectionResizeMode(StateColumn, QHeaderView::ResizeToContents);
  rebuild();
  connect(this, &QTreeWidget::currentItemChanged, this, [this](QTreeWidgetItem* item) {
    if (!updating_ && item) emit pointChosen(item->data(0, Qt::UserRole).toInt());
  });
}

void PointList::setPointSet(PointSet set) {
  set_ = set;
  rebuild();
}

void PointList::rebuild() {
  updating_ = true;
  clear();
  // The guided order first, then the optional points.
  std::vector<int> order = guidedOrder(set_);
  for (int k = 0; k < core::kHandKeypointCount; ++k)
    if (!inPointSet(set_, k)) order.push_back(k);
  for (int k : order) {
    auto* item = new QTreeWidgetItem(this);
    item->setData(0, Qt::UserRole, k);
    item->setText(NameColumn, pointDisplayName(k));
    item->setText(KeysColumn, pointKeysText(k));
    if (!inPointSet(set_, k)) {
      QFont f = item->font(NameColumn);
      f.setItalic(true);
      for (int c = 0; c < columnCount(); ++c) {
        item->setFont(c, f);
        item->setForeground(c, palette().color(QPalette::Disabled, QPalette::Text));
      }
      item->setToolTip(NameColumn, tr("Optional: not part of the point set"));
    }
  }
  updating_ = false;
}

void PointList::setState(const core::ImageLabels& labels, const Suggestions& suggestions) {
  for (int i = 0; i < topLevelItemCount(); ++i) {
    QTreeWidgetItem* item = topLevelItem(i);
    const int k = item->data(0, Qt::UserRole).toInt();
    const auto& p = labels.keypoints[k];
    const bool suggested = !p.labelled() && !labels.absent[k] && suggestions[k].has_value();
    item->setIcon(NameColumn, swatch(k, p.visibility, suggested));
    QString state, pos;
    if (p.visibility == 2)
      state = tr("visible");
    else if (p.visibility == 1)
      state = tr("estimated");
    else if (labels.absent[k])
      state = tr("absent");
    else if (suggested)
      state = tr("suggested");
    else
      state = inPointSet(set_, k) ? tr("to place") : QStringLiteral("–");
    if (p.labelled())
      pos = QStringLiteral("%1, %2").arg(p.pos.x, 0, 'f', 2).arg(p.pos.y, 0, 'f', 2);
    else if (suggested)
      pos = QStringLiteral("%1, %2")
                .arg(suggestions[k]->pos.x, 0, 'f', 1)
                .arg(suggestions[k]->pos.y, 0, 'f', 1);
    item->setText(StateColumn, state);
    item->setText(PositionColumn, pos);
  }
}

void PointList::setCurrentPoint(int keypoint) {
  updating_ = true;
  QTreeWidgetItem* found = nullptr;
  for (int i = 0; i < topLevelItemCount(); ++i)
    if (topLevelItem(i)->data(0, Qt::UserRole).toInt() == keypoint) found = topLevelItem(i);
  setCurrentItem(found);
  if (!found) clearSelection();
  if (found) scrollToItem(found);
  updating_ = false;
}

}  // namespace fj::ui::labelling
