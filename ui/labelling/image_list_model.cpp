#include "labelling/image_list_model.h"

#include <QColor>
#include <QIcon>
#include <QPainter>
#include <QPixmap>

#include "labelling/label_document.h"

namespace fj::ui::labelling {
namespace {

QIcon statusIcon(ImageStatus status, bool flagged, bool missing) {
  static QIcon icons[3][2][2];
  QIcon& icon = icons[static_cast<int>(status)][flagged][missing];
  if (!icon.isNull()) return icon;
  QPixmap pm(28, 16);
  pm.fill(Qt::transparent);
  QPainter p(&pm);
  p.setRenderHint(QPainter::Antialiasing);
  const QRectF dot(2, 2, 12, 12);
  const QColor green(0x43, 0xa0, 0x47), amber(0xff, 0xa0, 0x00), grey(0x9e, 0x9e, 0x9e);
  if (missing) {
    p.setPen(QPen(grey, 1.5, Qt::DotLine));
    p.drawEllipse(dot);
  } else if (status == ImageStatus::Done) {
    p.setPen(Qt::NoPen);
    p.setBrush(green);
    p.drawEllipse(dot);
    p.setPen(QPen(Qt::white, 1.8));
    p.drawPolyline(QPolygonF({QPointF(5, 8), QPointF(7.5, 10.5), QPointF(11, 5.5)}));
  } else if (status == ImageStatus::Partial) {
    p.setPen(QPen(amber, 1.5));
    p.setBrush(Qt::NoBrush);
    p.drawEllipse(dot);
    p.setPen(Qt::NoPen);
    p.setBrush(amber);
    p.drawPie(dot, 90 * 16, 180 * 16);
  } else {
    p.setPen(QPen(grey, 1.5));
    p.setBrush(Qt::NoBrush);
    p.drawEllipse(dot);
  }
  if (flagged) {
    const QColor red(0xe5, 0x39, 0x35);
    p.setPen(QPen(red.darker(130), 1.2));
    p.drawLine(QPointF(18.5, 2), QPointF(18.5, 15));
    p.setPen(Qt::NoPen);
    p.setBrush(red);
    p.drawPolygon(QPolygonF({QPointF(19, 2), QPointF(26, 4.5), QPointF(19, 8)}));
  }
  p.end();
  icon = QIcon(pm);
  return icon;
}

}  // namespace

ImageListModel::ImageListModel(LabelDocument* doc, QObject* parent)
    : QAbstractTableModel(parent), doc_(doc) {}

int ImageListModel::rowCount(const QModelIndex& parent) const {
  return parent.isValid() ? 0 : doc_->rowCount();
}

int ImageListModel::columnCount(const QModelIndex& parent) const {
  return parent.isValid() ? 0 : ColumnCount;
}

QVariant ImageListModel::data(const QModelIndex& index, int role) const {
  if (!index.isValid()) return {};
  const int row = index.row();
  const ImageStatus status = doc_->status(row);
  switch (role) {
    case Qt::DisplayRole:
      if (index.column() == NameColumn) return doc_->fileName(row);
      if (status == ImageStatus::NotStarted) return QStringLiteral("–");
      return tr("%1/%2").arg(doc_->decided(row)).arg(pointSetSize(doc_->pointSet()));
    case Qt::DecorationRole:
      if (index.column() == NameColumn)
        return statusIcon(status, doc_->flagged(row), !doc_->onDisk(row));
      return {};
    case Qt::ForegroundRole:
      if (!doc_->onDisk(row)) return QColor(0x9e, 0x9e, 0x9e);
      if (index.column() == PointsColumn && status == ImageStatus::NotStarted)
        return QColor(0x9e, 0x9e, 0x9e);
      return {};
    case Qt::TextAlignmentRole:
      if (index.column() == PointsColumn) return int(Qt::AlignRight | Qt::AlignVCenter);
      return {};
    case Qt::ToolTipRole: {
      QString s = status == ImageStatus::Done      ? tr("done")
                  : status == ImageStatus::Partial ? tr("partly labelled")
                                                   : tr("not started");
      if (doc_->flagged(row)) s += tr(", flagged for review");
      if (!doc_->onDisk(row)) s += tr(", image file missing");
      return QStringLiteral("%1: %2").arg(doc_->fileName(row), s);
    }
    case StatusRole:
      return static_cast<int>(status);
    case FlaggedRole:
      return doc_->flagged(row);
    default:
      return {};
  }
}

QVariant ImageListModel::headerData(int section, Qt::Orientation orientation, int role) const {
  if (orientation != Qt::Horizontal || role != Qt::DisplayRole) return {};
  return section == NameColumn ? tr("Image") : tr("Points");
}

void ImageListModel::refreshAll() {
  beginResetModel();
  endResetModel();
}

void ImageListModel::refreshRow(int row) {
  if (row < 0 || row >= rowCount()) return;
  emit dataChanged(index(row, 0), index(row, ColumnCount - 1));
}

ImageFilterModel::ImageFilterModel(LabelDocument* doc, QObject* parent)
    : QSortFilterProxyModel(parent), doc_(doc) {}

void ImageFilterModel::setFilter(Filter f) {
  filter_ = f;
  invalidateFilter();
}

void ImageFilterModel::setText(const QString& text) {
  text_ = text.trimmed();
  invalidateFilter();
}

void ImageFilterModel::setPinnedRow(int source_row) {
  if (pinned_ == source_row) return;
  pinned_ = source_row;
  invalidateFilter();
}

bool ImageFilterModel::filterAcceptsRow(int row, const QModelIndex&) const {
  if (row == pinned_) return true;
  const ImageStatus s = doc_->status(row);
  switch (filter_) {
    case Filter::All:
      break;
    case Filter::Unfinished:
      if (s == ImageStatus::Done) return false;
      break;
    case Filter::NotStarted:
      if (s != ImageStatus::NotStarted) return false;
      break;
    case Filter::Partial:
      if (s != ImageStatus::Partial) return false;
      break;
    case Filter::Done:
      if (s != ImageStatus::Done) return false;
      break;
    case Filter::Flagged:
      if (!doc_->flagged(row)) return false;
      break;
  }
  if (text_.isEmpty()) return true;
  if (doc_->fileName(row).contains(text_, Qt::CaseInsensitive)) return true;
  const core::ImageLabels lab = doc_->state(row).labels;
  if (lab.subject_id &&
      QString::fromStdString(*lab.subject_id).contains(text_, Qt::CaseInsensitive))
    return true;
  return lab.notes && QString::fromStdString(*lab.notes).contains(text_, Qt::CaseInsensitive);
}

}  // namespace fj::ui::labelling
