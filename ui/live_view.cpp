#include "live_view.h"

#include <QMouseEvent>
#include <QPainter>
#include <QPainterPath>
#include <QWheelEvent>
#include <algorithm>

#include "palette.h"

namespace fj::ui {

QString reasonText(core::Reason reason) {
  using core::Reason;
  switch (reason) {
    case Reason::NoForeground:
      return LiveView::tr("No hand in view");
    case Reason::HandTooSmall:
      return LiveView::tr("The object in view is too small to be a hand");
    case Reason::HandTouchesBorder:
      return LiveView::tr("The hand is partly outside the view");
    case Reason::WristNotFound:
      return LiveView::tr("The wrist could not be found");
    case Reason::TooFewFingertips:
      return LiveView::tr("Not all five fingertips are visible");
    case Reason::ThumbNotFound:
      return LiveView::tr("The thumb could not be identified");
    case Reason::GapNotFound:
      return LiveView::tr("A gap between two fingers was not found");
    case Reason::JointOutsideHand:
      return LiveView::tr("A joint lies outside the hand");
    case Reason::JointDistanceImplausible:
      return LiveView::tr("A joint lies implausibly far from the palm");
    case Reason::FingersCross:
      return LiveView::tr("Two fingers cross");
    case Reason::McpsOverlap:
      return LiveView::tr("Two knuckles (MCP joints) overlap");
    case Reason::FingerLengthImplausible:
      return LiveView::tr("Finger lengths are implausible");
    case Reason::FingerWidthImplausible:
      return LiveView::tr("Finger widths are implausible");
    case Reason::FingerSpreadImplausible:
      return LiveView::tr("The fingers or the thumb are spread implausibly far");
    case Reason::WrongHand:
      return LiveView::tr("The other hand is expected");
    case Reason::BackgroundSizeMismatch:
      return LiveView::tr("The empty-table frame has another size than the camera image");
    case Reason::ImageUnreadable:
      return LiveView::tr("The image cannot be read");
    case Reason::ImageUnsupported:
      return LiveView::tr("The image format is not supported");
  }
  return LiveView::tr("Unknown problem");
}

LiveView::LiveView(QWidget* parent) : QWidget(parent) {
  setMinimumSize(320, 240);
  setMouseTracking(false);
  setFocusPolicy(Qt::StrongFocus);
  setAutoFillBackground(false);
  setAccessibleName(tr("Camera view"));
}

void LiveView::setFrame(const QImage& image, const core::DetectionResult& result) {
  const bool size_changed = image.size() != image_.size();
  image_ = image;
  result_ = result;
  message_.clear();
  if (size_changed && fit_) zoomToFit();
  update();
}

void LiveView::setLayers(const Layers& layers) {
  layers_ = layers;
  update();
}

void LiveView::setWorkingArea(const QRectF& area) {
  working_area_ = area;
  update();
}

void LiveView::setMessage(const QString& message) {
  message_ = message;
  update();
}

QPointF LiveView::toImage(QPointF w) const {
  return (w - offset_) / zoom_ - QPointF(0.5, 0.5);
}
QPointF LiveView::toWidget(QPointF i) const {
  return (i + QPointF(0.5, 0.5)) * zoom_ + offset_;
}

void LiveView::zoomToFit() {
  fit_ = true;
  if (image_.isNull()) return;
  zoom_ = std::min(width() / static_cast<double>(image_.width()),
                   height() / static_cast<double>(image_.height()));
  offset_ =
      QPointF((width() - image_.width() * zoom_) / 2.0, (height() - image_.height() * zoom_) / 2.0);
  update();
}

void LiveView::zoomOneToOne() {
  zoomAt(1.0 / zoom_, rect().center());
}
void LiveView::zoomIn() {
  zoomAt(1.25, rect().center());
}
void LiveView::zoomOut() {
  zoomAt(0.8, rect().center());
}

void LiveView::zoomAt(double factor, QPointF at) {
  const QPointF img = toImage(at);
  zoom_ = std::clamp(zoom_ * factor, 0.05, 40.0);
  offset_ = at - (img + QPointF(0.5, 0.5)) * zoom_;
  fit_ = false;
  update();
}

void LiveView::wheelEvent(QWheelEvent* e) {
  zoomAt(e->angleDelta().y() > 0 ? 1.15 : 1.0 / 1.15, e->position());
  e->accept();
}

void LiveView::mousePressEvent(QMouseEvent* e) {
  if (e->button() == Qt::LeftButton || e->button() == Qt::MiddleButton) {
    dragging_ = true;
    drag_from_ = e->position().toPoint();
    setCursor(Qt::ClosedHandCursor);
  }
}

void LiveView::mouseMoveEvent(QMouseEvent* e) {
  if (!dragging_) return;
  offset_ += e->position() - QPointF(drag_from_);
  drag_from_ = e->position().toPoint();
  fit_ = false;
  update();
}

void LiveView::mouseReleaseEvent(QMouseEvent*) {
  dragging_ = false;
  unsetCursor();
}

void LiveView::mouseDoubleClickEvent(QMouseEvent*) {
  zoomToFit();
}

void LiveView::resizeEvent(QResizeEvent*) {
  if (fit_) zoomToFit();
}

void LiveView::paintEvent(QPaintEvent*) {
  QPainter p(this);
  p.fillRect(rect(), QColor(24, 24, 24));
  if (!image_.isNull()) {
    p.save();
    p.translate(offset_);
    p.scale(zoom_, zoom_);
    p.setRenderHint(QPainter::SmoothPixmapTransform, zoom_ < 2.0);
    p.drawImage(QPointF(0, 0), image_);
    p.translate(0.5, 0.5);  // image px coordinates: origin at the centre of the top-left pixel
    p.setRenderHint(QPainter::Antialiasing, true);
    paintLayers(p);
    p.restore();
  }
  QString banner = message_;
  if (banner.isEmpty() && layers_.reasons && !image_.isNull() &&
      result_.status != core::Status::Detected) {
    QStringList lines;
    for (core::Reason r : result_.reasons) lines << reasonText(r);
    // An error says what exactly is wrong (e.g. the sizes of the frame and of the calibration).
    if (result_.status == core::Status::Error && !result_.error_message.empty())
      lines << QString::fromStdString(result_.error_message);
    banner = lines.join(QLatin1Char('\n'));
  }
  if (!banner.isEmpty()) {
    QFont f = font();
    f.setPointSizeF(f.pointSizeF() * 1.3);
    p.setFont(f);
    const QRect box =
        p.fontMetrics().boundingRect(rect().adjusted(12, 12, -12, -12), Qt::TextWordWrap, banner);
    p.fillRect(box.adjusted(-8, -6, 8, 6), QColor(0, 0, 0, 170));
    p.setPen(message_.isEmpty() ? kOrange : Qt::white);
    p.drawText(box, Qt::TextWordWrap, banner);
  }
  if (image_.isNull() && message_.isEmpty()) {
    p.setPen(Qt::lightGray);
    p.drawText(rect(), Qt::AlignCenter, tr("No camera image"));
  }
}

void LiveView::paintLayers(QPainter& p) const {
  const core::DetectionResult& r = result_;
  const double px = 1.0 / zoom_;  // one widget pixel in image px
  auto pen = [&](const QColor& c, double widget_width) {
    QPen q(c);
    q.setWidthF(widget_width * px);
    q.setCapStyle(Qt::RoundCap);
    return q;
  };
  auto dot = [&](QPointF at, const QColor& c, double radius_widget) {
    p.setPen(pen(Qt::black, 1.5));
    p.setBrush(c);
    p.drawEllipse(at, radius_widget * px, radius_widget * px);
  };
  auto P = [](cv::Point2f q) { return QPointF(q.x, q.y); };

  if (layers_.working_area && !working_area_.isEmpty()) {
    p.setPen(pen(QColor(255, 255, 255, 200), 2.0));
    p.setBrush(Qt::NoBrush);
    QPen dash = pen(QColor(255, 255, 255, 200), 2.0);
    dash.setStyle(Qt::DashLine);
    p.setPen(dash);
    p.drawRect(working_area_.translated(-0.5, -0.5));
  }
  if (layers_.hand_area && r.contour.size() > 2) {
    QPolygonF poly;
    for (const auto& c : r.contour) poly << QPointF(c.x, c.y);
    p.setPen(pen(QColor(90, 160, 255), 1.5));
    p.setBrush(QColor(60, 120, 255, 60));
    p.drawPolygon(poly);
    if (r.wrist_cut) {
      p.setPen(pen(Qt::white, 1.5));
      p.drawLine(P(r.wrist_a), P(r.wrist_b));
    }
  }
  if (layers_.centre_axes && r.sd_main_px > 0) {
    const QPointF c = P(r.centre);
    const QPointF a = P(r.axis_main * (2.0f * r.sd_main_px)),
                  b = P(r.axis_minor * (2.0f * r.sd_minor_px));
    p.setPen(pen(Qt::white, 2.0));
    p.drawLine(c, c + a);
    p.setPen(pen(QColor(200, 200, 200), 1.5));
    p.drawLine(c - b, c + b);
    dot(c, Qt::white, 4);
  }
  const bool fingers = r.hasJoints();
  if (fingers && layers_.finger_vectors) {
    for (core::Finger f : core::kAllFingers) {
      const auto& fr = r.fingers[core::idx(f)];
      p.setPen(pen(fingerColor(f), 2.5));
      if (f == core::Finger::Thumb && fr.centre_line.size() > 1) {
        QPolygonF line;
        for (const auto& q : fr.centre_line) line << P(q);
        p.drawPolyline(line);
      } else {
        p.drawLine(P(fr.tip.pos), P(fr.mcp.pos));
      }
    }
    p.setPen(pen(kPurple, 1.5));
    for (const auto& split : r.gap_splits)
      for (std::size_t i = 1; i < split.size(); ++i) p.drawLine(P(split[i - 1]), P(split[i]));
  }
  if (layers_.gaps)
    for (const auto& g : r.gaps)
      if (g.valid) dot(P(g.pos), kPurple, 4.5);
  if (layers_.tips) {
    if (fingers)
      for (core::Finger f : core::kAllFingers)
        dot(P(r.fingers[core::idx(f)].tip.pos), fingerColor(f), 6);
    else
      for (const auto& c : r.tip_candidates) dot(P(c), kYellow, 5);
  }
  if (fingers && layers_.joints) {
    QFont font = p.font();
    font.setPointSizeF(std::max(1.0, 9.0 * px));
    font.setBold(true);
    p.setFont(font);
    for (core::Finger f : core::kAllFingers) {
      const auto& fr = r.fingers[core::idx(f)];
      for (const core::Keypoint* k : {&fr.dip, &fr.pip, &fr.mcp})
        if (k->valid) dot(P(k->pos), fingerColor(f), k == &fr.dip ? 3.5 : 5.5);
      if (layers_.labels) {
        const QPointF off(8 * px, -6 * px);
        QPainterPath text;
        text.addText(P(fr.pip.pos) + off, font, f == core::Finger::Thumb ? tr("IP") : tr("PIP"));
        text.addText(P(fr.mcp.pos) + off, font, tr("MCP"));
        p.setPen(pen(Qt::black, 3.0));
        p.setBrush(Qt::NoBrush);
        p.drawPath(text);
        p.setPen(Qt::NoPen);
        p.setBrush(fingerColor(f));
        p.drawPath(text);
      }
    }
  }
}

}  // namespace fj::ui
