#include "labelling/label_canvas.h"

#include <QContextMenuEvent>
#include <QIcon>
#include <QKeyEvent>
#include <QMouseEvent>
#include <QPainter>
#include <QPainterPath>
#include <QTimer>
#include <QWheelEvent>
#include <algorithm>
#include <cmath>
#include <functional>

#include "labelling/image_convert.h"

namespace fj::ui::labelling {
namespace {

constexpr double kHitRadius = 9.0;      // screen px
constexpr double kDragThreshold = 4.0;  // screen px before a press becomes a drag
constexpr double kPointRadius = 5.0;    // screen px
constexpr double kMinZoom = 0.05, kMaxZoom = 64.0;
constexpr int kMagnifierRadius = 85;  // screen px
constexpr double kMagnification = 4.0;

const QColor kSuggestionColour(0xe0, 0x40, 0xfb);
const QColor kBackground(0x3a, 0x3d, 0x41);

// The widget's font grown by `delta` points (fonts set in pixels are left as they are).
QFont grown(QFont f, double delta) {
  if (f.pointSizeF() > 0) f.setPointSizeF(std::max(6.0, f.pointSizeF() + delta));
  return f;
}

double round2(double v) {
  return std::round(v * 100.0) / 100.0;
}

QPointF toQ(const cv::Point2d& p) {
  return {p.x, p.y};
}

QColor errorColour(double fw) {
  if (!std::isfinite(fw)) return QColor(0xbd, 0xbd, 0xbd);
  if (fw < 0.25) return QColor(0x66, 0xbb, 0x6a);
  if (fw < 0.5) return QColor(0xff, 0xb3, 0x00);
  return QColor(0xef, 0x53, 0x50);
}

enum class Drag {
  None,
  PendingPoint,
  Point,
  PendingSuggestion,
  Suggestion,
  PendingEmpty,
  Pan,
  Hand
};

}  // namespace

struct LabelCanvas::Private {
  LabelCanvas* q;
  QImage image, display;
  std::vector<QImage> pyramid;  // display at 1/2, 1/4, ...: zoomed out views of large frames
  QString problem, empty_text;
  core::ImageLabels labels;
  Suggestions suggestions{};
  int current = -1;
  int placement_visibility = 2;
  PointSet set = PointSet::Project15;
  int decided = 0, total = 0;
  std::optional<core::ImageComparison> comparison;
  Mode mode = Mode::Place;
  std::optional<QPointF> measure_first;
  int brightness = 0, contrast = 0;
  bool magnifier = true, names = true;

  double scale = 1.0;
  QPointF offset{0, 0};
  bool fit = true;

  QPointF mouse{0, 0};
  bool mouse_inside = false;
  Drag drag = Drag::None;
  int drag_k = -1;
  QPointF press{0, 0};
  QPointF drag_pos{0, 0};  // image px
  QPointF pan_offset{0, 0};
  QPointF hand_start{0, 0};  // image px
  int hover = -1;
  bool hover_suggestion = false;
  QString message;
  QTimer* message_timer = nullptr;

  explicit Private(LabelCanvas* canvas) : q(canvas) {}

  QPointF toWidget(const QPointF& p) const { return offset + (p + QPointF(0.5, 0.5)) * scale; }
  QPointF toImage(const QPointF& w) const { return (w - offset) / scale - QPointF(0.5, 0.5); }
  bool overImage(const QPointF& p) const {
    return !image.isNull() && p.x() >= -0.5 && p.y() >= -0.5 && p.x() < image.width() - 0.5 &&
           p.y() < image.height() - 0.5;
  }
  QPointF clampToImage(const QPointF& p) const {
    return {std::clamp(p.x(), -0.5, image.width() - 0.5),
            std::clamp(p.y(), -0.5, image.height() - 0.5)};
  }
  QPointF rounded(const QPointF& p) const {
    const QPointF c = clampToImage(p);
    return {round2(c.x()), round2(c.y())};
  }

  // A labelled point's position as drawn (drag previews included).
  std::optional<QPointF> labelPos(int k) const {
    if (!labels.keypoints[k].labelled()) {
      if (drag == Drag::Suggestion && drag_k == k) return drag_pos;
      return std::nullopt;
    }
    if (drag == Drag::Point && drag_k == k) return drag_pos;
    QPointF p = toQ(labels.keypoints[k].pos);
    if (drag == Drag::Hand) p += drag_pos - hand_start;
    return p;
  }
  std::optional<QPointF> suggestionPos(int k) const {
    if (!suggestions[k] || labels.keypoints[k].labelled() || labels.absent[k]) return std::nullopt;
    if (drag == Drag::Suggestion && drag_k == k) return std::nullopt;
    return toQ(suggestions[k]->pos);
  }

  struct Hit {
    int k = -1;
    bool suggestion = false;
  };
  Hit hitTest(const QPointF& widget_pos) const {
    Hit best;
    double best_d = kHitRadius;
    for (int k = 0; k < core::kHandKeypointCount; ++k) {
      if (auto p = labelPos(k)) {
        const double dist =
            std::hypot(toWidget(*p).x() - widget_pos.x(), toWidget(*p).y() - widget_pos.y());
        if (dist < best_d) best_d = dist, best = {k, false};
      }
    }
    if (best.k >= 0) return best;  // a placed point wins over a suggestion under it
    for (int k = 0; k < core::kHandKeypointCount; ++k) {
      if (auto p = suggestionPos(k)) {
        const double dist =
            std::hypot(toWidget(*p).x() - widget_pos.x(), toWidget(*p).y() - widget_pos.y());
        if (dist < best_d) best_d = dist, best = {k, true};
      }
    }
    return best;
  }

  void refreshDisplay() {
    display = adjustBrightnessContrast(image, brightness, contrast);
    pyramid = halfScalePyramid(display);
  }

  void fitView() {
    if (image.isNull()) return;
    const double s =
        std::min((q->width() - 16.0) / image.width(), (q->height() - 16.0) / image.height());
    scale = std::clamp(s, kMinZoom, kMaxZoom);
    offset = QPointF((q->width() - image.width() * scale) / 2.0,
                     (q->height() - image.height() * scale) / 2.0);
    fit = true;
  }

  void zoomAt(double factor, const QPointF& anchor) {
    if (image.isNull()) return;
    const QPointF at = toImage(anchor);
    scale = std::clamp(scale * factor, kMinZoom, kMaxZoom);
    offset = anchor - (at + QPointF(0.5, 0.5)) * scale;
    fit = false;
    emit q->viewChanged();
    q->update();
  }

  QString cursorText() const {
    if (mode == Mode::MeasureWidth)
      return measure_first ? LabelCanvas::tr("finger width: now the other edge")
                           : LabelCanvas::tr(
                                 "finger width: click one edge of the middle finger "
                                 "across its PIP");
    if (current < 0) return LabelCanvas::tr("all points placed");
    QString text = pointDisplayName(current);
    if (labels.keypoints[current].labelled())
      text = LabelCanvas::tr("re-place %1").arg(text);
    else if (total > 0)
      text = LabelCanvas::tr("%1   %2/%3").arg(text).arg(std::min(decided + 1, total)).arg(total);
    if (placement_visibility == 1) text += LabelCanvas::tr(" (estimated)");
    return text;
  }

  using Map = std::function<QPointF(const QPointF&)>;
  void drawOverlays(QPainter& p, const Map& map, bool in_magnifier) const;
  void drawCursorLabel(QPainter& p) const;
  void drawMagnifier(QPainter& p) const;
  void drawMessage(QPainter& p) const;
  void drawReticle(QPainter& p) const;
};

void LabelCanvas::Private::drawReticle(QPainter& p) const {
  // A fine cross with a gap: the exact spot stays visible under it.
  p.setRenderHint(QPainter::Antialiasing, false);
  const QPointF c = mouse;
  const double gap = 3, len = 11;
  for (const auto& [colour, width] :
       {std::pair{QColor(0, 0, 0, 200), 3.0}, std::pair{QColor(255, 255, 255, 240), 1.0}}) {
    p.setPen(QPen(colour, width, Qt::SolidLine, Qt::FlatCap));
    p.drawLine(QPointF(c.x() - len, c.y()), QPointF(c.x() - gap, c.y()));
    p.drawLine(QPointF(c.x() + gap, c.y()), QPointF(c.x() + len, c.y()));
    p.drawLine(QPointF(c.x(), c.y() - len), QPointF(c.x(), c.y() - gap));
    p.drawLine(QPointF(c.x(), c.y() + gap), QPointF(c.x(), c.y() + len));
  }
  p.setRenderHint(QPainter::Antialiasing, true);
}

void LabelCanvas::Private::drawMessage(QPainter& p) const {
  if (message.isEmpty()) return;
  QFont f = q->font();
  p.setFont(f);
  const QFontMetrics fm(f);
  const int max_w = std::max(200, q->width() * 3 / 4);
  QRect text =
      fm.boundingRect(QRect(0, 0, max_w, 1000), Qt::TextWordWrap | Qt::AlignCenter, message);
  QRectF box(0, 0, text.width() + 24, text.height() + 14);
  box.moveCenter(QPointF(q->width() / 2.0, q->height() - box.height() / 2.0 - 14));
  p.setRenderHint(QPainter::Antialiasing, true);
  p.setPen(QPen(QColor(255, 255, 255, 50), 1));
  p.setBrush(QColor(20, 22, 26, 225));
  p.drawRoundedRect(box, 6, 6);
  p.setPen(QColor(0xec, 0xef, 0xf1));
  p.drawText(box.adjusted(12, 7, -12, -7), Qt::TextWordWrap | Qt::AlignCenter, message);
}

void LabelCanvas::Private::drawOverlays(QPainter& p, const Map& map, bool in_magnifier) const {
  p.setRenderHint(QPainter::Antialiasing, true);
  const double r = in_magnifier ? kPointRadius + 1.0 : kPointRadius;

  // Skeleton lines between placed points; dashed towards suggestions.
  for (const auto& [a, b] : core::handSkeleton()) {
    const auto la = labelPos(a), lb = labelPos(b);
    const auto sa = suggestionPos(a), sb = suggestionPos(b);
    const auto pa = la ? la : sa, pb = lb ? lb : sb;
    if (!pa || !pb) continue;
    const bool suggested = !la || !lb;
    const QPointF wa = map(*pa), wb = map(*pb);
    const int finger = fingerOf(b);
    const bool palm = fingerOf(a) != fingerOf(b) || a == 0;
    QColor col =
        suggested ? kSuggestionColour : (palm ? QColor(0xe0, 0xe0, 0xe0) : fingerColour(b));
    if (finger < 0) col = QColor(0xe0, 0xe0, 0xe0);
    if (comparison) col.setAlpha(110);  // the error lines matter more there
    p.setPen(QPen(QColor(0, 0, 0, comparison ? 60 : 150), suggested ? 3.0 : 4.0, Qt::SolidLine,
                  Qt::RoundCap));
    p.drawLine(wa, wb);
    QPen pen(col, suggested ? 1.5 : 2.0, suggested ? Qt::DashLine : Qt::SolidLine, Qt::RoundCap);
    p.setPen(pen);
    p.drawLine(wa, wb);
  }

  // Comparison: the other labelling as crosses, an error line from each of our points to it.
  if (comparison) {
    for (int k = 0; k < core::kHandKeypointCount; ++k) {
      const auto& c = comparison->points[k];
      if (!c.in_b) continue;
      const QPointF b = map(toQ(c.b));
      const QColor col = c.compared() ? errorColour(c.error_fw) : QColor(0xbd, 0xbd, 0xbd);
      if (c.compared()) {
        const QPointF a = map(labelPos(k).value_or(toQ(c.a)));
        p.setPen(QPen(QColor(0, 0, 0, 170), 5.0, Qt::SolidLine, Qt::RoundCap));
        p.drawLine(a, b);
        p.setPen(QPen(col, 3.0, Qt::SolidLine, Qt::RoundCap));
        p.drawLine(a, b);
      }
      p.setPen(QPen(QColor(0, 0, 0, 180), 4.0, Qt::SolidLine, Qt::RoundCap));
      p.drawLine(b + QPointF(-r, -r), b + QPointF(r, r));
      p.drawLine(b + QPointF(-r, r), b + QPointF(r, -r));
      p.setPen(QPen(col, 2.0, Qt::SolidLine, Qt::RoundCap));
      p.drawLine(b + QPointF(-r, -r), b + QPointF(r, r));
      p.drawLine(b + QPointF(-r, r), b + QPointF(r, -r));
      if (!in_magnifier && c.compared() && std::isfinite(c.error_fw) && c.error_fw >= 0.5) {
        const QString t = LabelCanvas::tr("%1 FW").arg(c.error_fw, 0, 'f', 2);
        QFont f = p.font();
        f.setPointSizeF(7.5);
        f.setBold(true);
        p.setFont(f);
        const QPointF at = b + QPointF(r + 3, r + 9);
        p.setPen(QColor(0, 0, 0, 200));
        p.drawText(at + QPointF(1, 1), t);
        p.setPen(col);
        p.drawText(at, t);
      }
    }
  }

  // The measured finger width.
  if (labels.finger_width_line) {
    const QPointF a = map(toQ((*labels.finger_width_line)[0]));
    const QPointF b = map(toQ((*labels.finger_width_line)[1]));
    p.setPen(QPen(QColor(0, 0, 0, 170), 4.0, Qt::SolidLine, Qt::FlatCap));
    p.drawLine(a, b);
    p.setPen(QPen(QColor(0x00, 0xe5, 0xff), 2.0, Qt::SolidLine, Qt::FlatCap));
    p.drawLine(a, b);
    const QPointF d = b - a;
    const double len = std::hypot(d.x(), d.y());
    if (len > 1) {
      const QPointF n(-d.y() / len * 5, d.x() / len * 5);
      p.drawLine(a - n, a + n);
      p.drawLine(b - n, b + n);
    }
    if (!in_magnifier && labels.finger_width_px) {
      QFont f = p.font();
      f.setPointSizeF(8.0);
      p.setFont(f);
      const QString t = LabelCanvas::tr("FW %1 px").arg(*labels.finger_width_px, 0, 'f', 1);
      const QPointF at = b + QPointF(6, 4);
      p.setPen(QColor(0, 0, 0, 200));
      p.drawText(at + QPointF(1, 1), t);
      p.setPen(QColor(0x00, 0xe5, 0xff));
      p.drawText(at, t);
    }
  }
  if (mode == Mode::MeasureWidth && measure_first) {
    const QPointF a = map(*measure_first);
    const QPointF b = map(toImage(mouse));
    p.setPen(QPen(QColor(0x00, 0xe5, 0xff), 1.5, Qt::DashLine));
    p.drawLine(a, b);
    p.drawEllipse(a, 3, 3);
  }

  // Suggestions: hollow dashed rings in one colour that says "not yours yet".
  for (int k = 0; k < core::kHandKeypointCount; ++k) {
    const auto s = suggestionPos(k);
    if (!s) continue;
    const QPointF w = map(*s);
    p.setBrush(
        QColor(kSuggestionColour.red(), kSuggestionColour.green(), kSuggestionColour.blue(), 60));
    p.setPen(QPen(QColor(0, 0, 0, 170), 3.5));
    p.drawEllipse(w, r + 1, r + 1);
    p.setPen(QPen(kSuggestionColour, 2.0, Qt::DashLine));
    p.drawEllipse(w, r + 1, r + 1);
    p.setBrush(kSuggestionColour);
    p.setPen(Qt::NoPen);
    p.drawEllipse(w, 1.5, 1.5);
  }

  // Placed points: filled when visible, a ring when occluded or estimated.
  for (int k = 0; k < core::kHandKeypointCount; ++k) {
    const auto l = labelPos(k);
    if (!l) continue;
    const QPointF w = map(*l);
    const QColor col = fingerColour(k);
    const bool estimated = labels.keypoints[k].labelled() && labels.keypoints[k].visibility == 1;
    p.setPen(QPen(QColor(0, 0, 0, 200), 1.2));
    p.setBrush(Qt::NoBrush);
    p.drawEllipse(w, r + 1.6, r + 1.6);
    if (estimated) {
      p.setPen(QPen(Qt::white, 1.2));
      p.setBrush(QColor(255, 255, 255, 70));
      p.drawEllipse(w, r + 0.6, r + 0.6);
      p.setPen(QPen(col, 2.4));
      p.setBrush(Qt::NoBrush);
      p.drawEllipse(w, r - 0.8, r - 0.8);
    } else {
      p.setPen(QPen(Qt::white, 1.4));
      p.setBrush(col);
      p.drawEllipse(w, r, r);
    }
    // The exact spot: a dark centre dot at any zoom.
    p.setPen(Qt::NoPen);
    p.setBrush(estimated ? col : QColor(0, 0, 0, 200));
    p.drawEllipse(w, 1.1, 1.1);
  }

  // The current point (placed or suggested): a double ring.
  if (current >= 0) {
    std::optional<QPointF> c = labelPos(current);
    if (!c) c = suggestionPos(current);
    if (c) {
      const QPointF w = map(*c);
      p.setBrush(Qt::NoBrush);
      p.setPen(QPen(QColor(0, 0, 0, 200), 4.0));
      p.drawEllipse(w, r + 5, r + 5);
      p.setPen(QPen(Qt::white, 2.0));
      p.drawEllipse(w, r + 5, r + 5);
    }
  }

  // Names beside the points.
  if (names && !in_magnifier) {
    QFont f = p.font();
    f.setPointSizeF(7.5);
    p.setFont(f);
    for (int k = 0; k < core::kHandKeypointCount; ++k) {
      auto pos = labelPos(k);
      const bool suggested = !pos;
      if (!pos) pos = suggestionPos(k);
      if (!pos) continue;
      const QString t =
          suggested || k == current || hover == k ? pointDisplayName(k) : pointShortName(k);
      const QPointF at = map(*pos) + QPointF(r + 4, -r - 1);
      p.setPen(QColor(0, 0, 0, 190));
      p.drawText(at + QPointF(1, 1), t);
      p.setPen(suggested ? kSuggestionColour.lighter(140) : Qt::white);
      p.drawText(at, t);
    }
  }
}

void LabelCanvas::Private::drawCursorLabel(QPainter& p) const {
  const QString text = cursorText();
  QFont f = grown(q->font(), 0.5);
  f.setBold(true);
  p.setFont(f);
  const QFontMetrics fm(f);
  const int dot = mode == Mode::Place && current >= 0 ? 12 : 0;
  QRectF box(0, 0, fm.horizontalAdvance(text) + 14 + dot, fm.height() + 8);
  QPointF at = mouse + QPointF(20, 16);
  if (at.x() + box.width() > q->width() - 4) at.setX(mouse.x() - 20 - box.width());
  if (at.y() + box.height() > q->height() - 4) at.setY(mouse.y() - 16 - box.height());
  box.moveTopLeft(at);
  p.setRenderHint(QPainter::Antialiasing, true);
  p.setPen(QPen(QColor(255, 255, 255, 60), 1.0));
  p.setBrush(QColor(20, 22, 26, 215));
  p.drawRoundedRect(box, 5, 5);
  if (dot) {
    p.setPen(QPen(Qt::white, 1.0));
    p.setBrush(placement_visibility == 1 ? Qt::NoBrush : QBrush(fingerColour(current)));
    if (placement_visibility == 1) p.setPen(QPen(fingerColour(current), 2.0));
    p.drawEllipse(QPointF(box.left() + 11, box.center().y()), 4.5, 4.5);
  }
  p.setPen(Qt::white);
  p.drawText(box.adjusted(7 + dot, 0, -7, 0), Qt::AlignVCenter | Qt::AlignLeft, text);
}

void LabelCanvas::Private::drawMagnifier(QPainter& p) const {
  const double m = std::min(scale * kMagnification, 96.0);
  const int R = kMagnifierRadius;
  // Beside the cursor, where it fits: above right, above left, below left, then below right (the
  // name of the next point sits below right of the cursor).
  const double off = R + 36;
  QPointF centre = mouse + QPointF(off, -off);
  for (const QPointF& c :
       {QPointF(off, -off), QPointF(-off, -off), QPointF(-off, off), QPointF(off, off)}) {
    const QPointF at_c = mouse + c;
    if (at_c.x() - R >= 4 && at_c.x() + R <= q->width() - 4 && at_c.y() - R >= 4 &&
        at_c.y() + R <= q->height() - 4) {
      centre = at_c;
      break;
    }
  }
  const QPointF at = toImage(mouse);
  const Map map = [&](const QPointF& ip) { return centre + (ip - at) * m; };

  p.save();
  QPainterPath clip;
  clip.addEllipse(centre, R, R);
  p.setClipPath(clip);
  p.fillPath(clip, kBackground);
  QTransform t;
  t.translate(centre.x() - (at.x() + 0.5) * m, centre.y() - (at.y() + 0.5) * m);
  t.scale(m, m);
  p.setTransform(t);
  p.setRenderHint(QPainter::SmoothPixmapTransform, false);
  // Only the pixels under the lens: drawing a cropped source keeps this fast on large images.
  const int half = static_cast<int>(std::ceil(R / m)) + 2;
  const QRect src = QRect(static_cast<int>(std::floor(at.x())) - half,
                          static_cast<int>(std::floor(at.y())) - half, 2 * half + 1, 2 * half + 1)
                        .intersected(display.rect());
  p.drawImage(QRectF(src), display, src);
  p.resetTransform();
  if (m >= 14) {  // the pixel grid, for sub-pixel placement
    p.setPen(QPen(QColor(0, 0, 0, 40), 1.0));
    for (int x = src.left(); x <= src.right() + 1; ++x) {
      const double wx = map(QPointF(x - 0.5, 0)).x();
      p.drawLine(QPointF(wx, centre.y() - R), QPointF(wx, centre.y() + R));
    }
    for (int y = src.top(); y <= src.bottom() + 1; ++y) {
      const double wy = map(QPointF(0, y - 0.5)).y();
      p.drawLine(QPointF(centre.x() - R, wy), QPointF(centre.x() + R, wy));
    }
  }
  drawOverlays(p, map, true);
  // Crosshair with a gap at the exact spot.
  p.setRenderHint(QPainter::Antialiasing, false);
  for (const QColor& c : {QColor(0, 0, 0, 190), QColor(255, 255, 255, 230)}) {
    const double o = c.red() == 0 ? 1.0 : 0.0;
    p.setPen(QPen(c, 1.0));
    p.drawLine(QPointF(centre.x() - R, centre.y() + o), QPointF(centre.x() - 6, centre.y() + o));
    p.drawLine(QPointF(centre.x() + 6, centre.y() + o), QPointF(centre.x() + R, centre.y() + o));
    p.drawLine(QPointF(centre.x() + o, centre.y() - R), QPointF(centre.x() + o, centre.y() - 6));
    p.drawLine(QPointF(centre.x() + o, centre.y() + 6), QPointF(centre.x() + o, centre.y() + R));
  }
  p.restore();
  p.setRenderHint(QPainter::Antialiasing, true);
  p.setBrush(Qt::NoBrush);
  p.setPen(QPen(QColor(0, 0, 0, 180), 3.0));
  p.drawEllipse(centre, R, R);
  p.setPen(QPen(QColor(255, 255, 255, 220), 1.5));
  p.drawEllipse(centre, R, R);
  // Sub-pixel coordinates under the lens.
  const QString coords =
      QStringLiteral("x %1   y %2").arg(at.x(), 0, 'f', 2).arg(at.y(), 0, 'f', 2);
  QFont f = grown(q->font(), -1.0);
  p.setFont(f);
  const QFontMetrics fm(f);
  QRectF box(0, 0, fm.horizontalAdvance(coords) + 12, fm.height() + 4);
  box.moveCenter(centre + QPointF(0, R - box.height() / 2 - 6));
  p.setPen(Qt::NoPen);
  p.setBrush(QColor(20, 22, 26, 200));
  p.drawRoundedRect(box, 4, 4);
  p.setPen(Qt::white);
  p.drawText(box, Qt::AlignCenter, coords);
}

QIcon LabelCanvas::legendIcon(Marker marker, const QColor& colour) {
  QPixmap pm(22, 18);
  pm.fill(Qt::transparent);
  QPainter p(&pm);
  p.setRenderHint(QPainter::Antialiasing);
  const QPointF c(11, 9);
  const double r = kPointRadius;
  switch (marker) {
    case Marker::Visible:
      p.setPen(QPen(QColor(0, 0, 0, 200), 1.2));
      p.drawEllipse(c, r + 1.6, r + 1.6);
      p.setPen(QPen(Qt::white, 1.4));
      p.setBrush(colour);
      p.drawEllipse(c, r, r);
      break;
    case Marker::Estimated:
      p.setPen(QPen(QColor(0, 0, 0, 200), 1.2));
      p.drawEllipse(c, r + 1.6, r + 1.6);
      p.setPen(QPen(Qt::white, 1.2));
      p.setBrush(QColor(255, 255, 255, 70));
      p.drawEllipse(c, r + 0.6, r + 0.6);
      p.setPen(QPen(colour, 2.4));
      p.setBrush(Qt::NoBrush);
      p.drawEllipse(c, r - 0.8, r - 0.8);
      break;
    case Marker::Suggestion:
      p.setBrush(
          QColor(kSuggestionColour.red(), kSuggestionColour.green(), kSuggestionColour.blue(), 60));
      p.setPen(QPen(QColor(0, 0, 0, 170), 3.5));
      p.drawEllipse(c, r + 1, r + 1);
      p.setPen(QPen(kSuggestionColour, 2.0, Qt::DashLine));
      p.drawEllipse(c, r + 1, r + 1);
      break;
    case Marker::Other:
      for (const auto& [col, w] : {std::pair{QColor(0, 0, 0, 180), 4.0}, std::pair{colour, 2.0}}) {
        p.setPen(QPen(col, w, Qt::SolidLine, Qt::RoundCap));
        p.drawLine(c + QPointF(-r, -r), c + QPointF(r, r));
        p.drawLine(c + QPointF(-r, r), c + QPointF(r, -r));
      }
      break;
  }
  p.end();
  return QIcon(pm);
}

QColor LabelCanvas::errorColour(double fw) {
  return labelling::errorColour(fw);
}

LabelCanvas::LabelCanvas(QWidget* parent) : QWidget(parent), d(std::make_unique<Private>(this)) {
  setMouseTracking(true);
  setFocusPolicy(Qt::StrongFocus);
  setAttribute(Qt::WA_OpaquePaintEvent);
  setCursor(Qt::CrossCursor);
  setMinimumSize(240, 180);
  d->empty_text = tr("Open a folder of hand images (Ctrl+O)");
  d->message_timer = new QTimer(this);
  d->message_timer->setSingleShot(true);
  connect(d->message_timer, &QTimer::timeout, this, [this] {
    d->message.clear();
    update();
  });
}

void LabelCanvas::showMessage(const QString& text, int ms) {
  d->message = text;
  if (text.isEmpty())
    d->message_timer->stop();
  else
    d->message_timer->start(ms);
  update();
}

LabelCanvas::~LabelCanvas() = default;

void LabelCanvas::setImage(const QImage& image, const QString& problem) {
  d->image = image;
  d->problem = problem;
  d->refreshDisplay();
  d->drag = Drag::None;
  d->measure_first.reset();
  d->fitView();
  emit viewChanged();
  update();
}

bool LabelCanvas::hasImage() const {
  return !d->image.isNull();
}

QSize LabelCanvas::imageSize() const {
  return d->image.size();
}

void LabelCanvas::setLabels(const core::ImageLabels& labels, const Suggestions& suggestions) {
  d->labels = labels;
  d->suggestions = suggestions;
  update();
}

void LabelCanvas::setCurrentPoint(int keypoint) {
  d->current = keypoint;
  update();
}

int LabelCanvas::currentPoint() const {
  return d->current;
}

void LabelCanvas::setPlacementVisibility(int visibility) {
  d->placement_visibility = visibility == 1 ? 1 : 2;
  update();
}

void LabelCanvas::setPointSet(PointSet set) {
  d->set = set;
  update();
}

void LabelCanvas::setProgress(int decided, int total) {
  d->decided = decided;
  d->total = total;
  update();
}

void LabelCanvas::setComparison(const std::optional<core::ImageComparison>& comparison) {
  d->comparison = comparison;
  update();
}

void LabelCanvas::setMode(Mode mode) {
  d->mode = mode;
  d->measure_first.reset();
  update();
}

LabelCanvas::Mode LabelCanvas::mode() const {
  return d->mode;
}

void LabelCanvas::setBrightnessContrast(int brightness, int contrast) {
  d->brightness = brightness;
  d->contrast = contrast;
  d->refreshDisplay();
  update();
}

void LabelCanvas::setMagnifierEnabled(bool on) {
  d->magnifier = on;
  update();
}

bool LabelCanvas::magnifierEnabled() const {
  return d->magnifier;
}

void LabelCanvas::setShowNames(bool on) {
  d->names = on;
  update();
}

void LabelCanvas::setEmptyText(const QString& text) {
  d->empty_text = text;
  update();
}

double LabelCanvas::zoom() const {
  return d->scale;
}

void LabelCanvas::zoomBy(double factor) {
  const QPointF anchor = d->mouse_inside ? d->mouse : QPointF(width() / 2.0, height() / 2.0);
  d->zoomAt(factor, anchor);
}

void LabelCanvas::fitToWindow() {
  d->fitView();
  emit viewChanged();
  update();
}

void LabelCanvas::actualSize() {
  d->zoomAt(1.0 / d->scale, QPointF(width() / 2.0, height() / 2.0));
}

QPointF LabelCanvas::toWidget(const QPointF& image_px) const {
  return d->toWidget(image_px);
}

QPointF LabelCanvas::toImage(const QPointF& widget_pos) const {
  return d->toImage(widget_pos);
}

void LabelCanvas::paintEvent(QPaintEvent*) {
  QPainter p(this);
  p.fillRect(rect(), kBackground);
  if (d->image.isNull()) {
    p.setFont(grown(font(), 2.0));
    p.setPen(QColor(0xcf, 0xd8, 0xdc));
    p.drawText(rect().adjusted(24, 24, -24, -24), Qt::AlignCenter | Qt::TextWordWrap,
               d->problem.isEmpty() ? d->empty_text : d->problem);
    d->drawMessage(p);
    return;
  }
  // Zoomed out, draw from the pyramid level nearest above the zoom: little left to scale.
  const QImage* source = &d->display;
  double level_scale = 1.0;
  for (const QImage& level : d->pyramid) {
    if (d->scale > level_scale / 2.0) break;
    source = &level;
    level_scale /= 2.0;
  }
  QTransform t;
  t.translate(d->offset.x(), d->offset.y());
  t.scale(d->scale, d->scale);
  p.setTransform(t);
  p.setRenderHint(QPainter::SmoothPixmapTransform, d->scale < 2.0);
  p.drawImage(QRectF(0, 0, d->image.width(), d->image.height()), *source);
  p.resetTransform();
  // A thin frame around the image so that a white table does not melt into the window.
  p.setPen(QPen(QColor(0, 0, 0, 120), 1.0));
  p.setBrush(Qt::NoBrush);
  p.drawRect(QRectF(d->toWidget({-0.5, -0.5}),
                    d->toWidget({d->image.width() - 0.5, d->image.height() - 0.5})));

  d->drawOverlays(
      p, [this](const QPointF& ip) { return d->toWidget(ip); }, false);

  const bool dragging = d->drag == Drag::Pan || d->drag == Drag::Point ||
                        d->drag == Drag::Suggestion || d->drag == Drag::Hand;
  if (d->mouse_inside && d->magnifier && d->overImage(d->toImage(d->mouse)) && d->drag != Drag::Pan)
    d->drawMagnifier(p);
  if (d->mouse_inside && !dragging && d->hover < 0 && d->overImage(d->toImage(d->mouse))) {
    d->drawReticle(p);
    d->drawCursorLabel(p);
  }
  d->drawMessage(p);
}

void LabelCanvas::resizeEvent(QResizeEvent*) {
  if (d->fit) d->fitView();
  emit viewChanged();
}

void LabelCanvas::mousePressEvent(QMouseEvent* event) {
  setFocus(Qt::MouseFocusReason);
  d->press = event->position();
  d->mouse = event->position();
  if (d->image.isNull()) return;
  if (event->button() == Qt::MiddleButton) {
    d->drag = Drag::Pan;
    d->pan_offset = d->offset;
    setCursor(Qt::ClosedHandCursor);
    return;
  }
  if (event->button() != Qt::LeftButton) return;
  const QPointF ip = d->toImage(event->position());
  if (d->mode == Mode::MeasureWidth) {
    if (!d->overImage(ip)) return;
    if (!d->measure_first) {
      d->measure_first = d->rounded(ip);
    } else {
      const QPointF a = *d->measure_first;
      d->measure_first.reset();
      emit widthMeasured(a, d->rounded(ip));
    }
    update();
    return;
  }
  const auto hit = d->hitTest(event->position());
  d->drag_k = hit.k;
  if (hit.k >= 0 && !hit.suggestion && (event->modifiers() & Qt::ControlModifier) &&
      (event->modifiers() & Qt::ShiftModifier)) {
    d->drag = Drag::Hand;
    d->hand_start = ip;
    d->drag_pos = ip;
    setCursor(Qt::SizeAllCursor);
  } else if (hit.k >= 0) {
    d->drag = hit.suggestion ? Drag::PendingSuggestion : Drag::PendingPoint;
  } else {
    d->drag = Drag::PendingEmpty;
    d->pan_offset = d->offset;
  }
}

void LabelCanvas::mouseMoveEvent(QMouseEvent* event) {
  d->mouse = event->position();
  d->mouse_inside = true;
  const QPointF ip = d->toImage(event->position());
  const double moved =
      std::hypot(event->position().x() - d->press.x(), event->position().y() - d->press.y());
  switch (d->drag) {
    case Drag::PendingPoint:
      if (moved > kDragThreshold) d->drag = Drag::Point, setCursor(Qt::ClosedHandCursor);
      break;
    case Drag::PendingSuggestion:
      if (moved > kDragThreshold) d->drag = Drag::Suggestion, setCursor(Qt::ClosedHandCursor);
      break;
    case Drag::PendingEmpty:
      if (moved > kDragThreshold) d->drag = Drag::Pan, setCursor(Qt::ClosedHandCursor);
      break;
    default:
      break;
  }
  switch (d->drag) {
    case Drag::Point:
    case Drag::Suggestion:
    case Drag::Hand:
      d->drag_pos = d->rounded(ip);
      break;
    case Drag::Pan:
      d->offset = d->pan_offset + (event->position() - d->press);
      d->fit = false;
      emit viewChanged();
      break;
    default: {
      const auto hit = d->hitTest(event->position());
      d->hover = d->mode == Mode::Place ? hit.k : -1;
      d->hover_suggestion = hit.suggestion;
      // Over the image the canvas draws its own fine reticle instead of the system cursor.
      setCursor(d->hover >= 0 ? Qt::OpenHandCursor
                              : (d->overImage(ip) ? Qt::BlankCursor : Qt::CrossCursor));
      break;
    }
  }
  emit cursorMoved(ip, d->overImage(ip));
  update();
}

void LabelCanvas::mouseReleaseEvent(QMouseEvent* event) {
  const Drag drag = d->drag;
  const int k = d->drag_k;
  d->drag = Drag::None;
  setCursor(d->hover >= 0 ? Qt::OpenHandCursor : Qt::BlankCursor);
  const QPointF ip = d->rounded(d->toImage(event->position()));
  switch (drag) {
    case Drag::PendingPoint:
    case Drag::PendingSuggestion:
      emit pointClicked(k);
      break;
    case Drag::Point:
      emit moveRequested(k, ip);
      break;
    case Drag::Suggestion:
      emit suggestionMoved(k, ip);
      break;
    case Drag::Hand:
      emit handMoveRequested(ip - d->hand_start);
      break;
    case Drag::PendingEmpty:
      if (!d->overImage(d->toImage(event->position()))) break;
      if (d->current >= 0)
        emit placeRequested(d->current, ip, d->placement_visibility);
      else
        emit nothingToPlace();
      break;
    default:
      break;
  }
  update();
}

void LabelCanvas::mouseDoubleClickEvent(QMouseEvent* event) {
  // The first click already did its work; a second click on a suggestion accepts it.
  const auto hit = d->hitTest(event->position());
  if (event->button() == Qt::LeftButton && hit.k >= 0 && hit.suggestion)
    emit suggestionAcceptRequested(hit.k);
}

void LabelCanvas::wheelEvent(QWheelEvent* event) {
  if (d->image.isNull()) return;
  const double steps = event->angleDelta().y() / 120.0;
  if (steps == 0) return;
  d->mouse = event->position();
  d->zoomAt(std::pow(1.2, steps), event->position());
  event->accept();
}

void LabelCanvas::keyPressEvent(QKeyEvent* event) {
  const int k = d->current;
  if (event->key() == Qt::Key_Escape) {
    if (d->drag != Drag::None || d->mode == Mode::MeasureWidth) {
      d->drag = Drag::None;
      if (d->mode == Mode::MeasureWidth) {
        d->mode = Mode::Place;
        d->measure_first.reset();
        emit measureCancelled();
      }
      update();
      return;
    }
  }
  QPointF step;
  switch (event->key()) {
    case Qt::Key_Left:
      step = {-1, 0};
      break;
    case Qt::Key_Right:
      step = {1, 0};
      break;
    case Qt::Key_Up:
      step = {0, -1};
      break;
    case Qt::Key_Down:
      step = {0, 1};
      break;
    default:
      QWidget::keyPressEvent(event);
      return;
  }
  // Arrow keys nudge the current placed point by one screen pixel (Shift: ten).
  if (k < 0 || !d->labels.keypoints[k].labelled()) return;
  const double px = ((event->modifiers() & Qt::ShiftModifier) ? 10.0 : 1.0) / d->scale;
  const QPointF to = d->rounded(toQ(d->labels.keypoints[k].pos) + step * px);
  emit nudgeRequested(k, to);
}

void LabelCanvas::leaveEvent(QEvent*) {
  d->mouse_inside = false;
  d->hover = -1;
  emit cursorMoved({}, false);
  update();
}

void LabelCanvas::contextMenuEvent(QContextMenuEvent* event) {
  const auto hit = d->hitTest(event->pos());
  emit contextMenuRequested(hit.k >= 0 ? hit.k : d->current, event->globalPos());
}

}  // namespace fj::ui::labelling
