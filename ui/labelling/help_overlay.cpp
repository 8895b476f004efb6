#include "labelling/help_overlay.h"

#include <QAction>
#include <QEvent>
#include <QPainter>
#include <QResizeEvent>

namespace fj::ui::labelling {

HelpOverlay::HelpOverlay(QWidget* parent) : QWidget(parent) {
  setAttribute(Qt::WA_TransparentForMouseEvents, false);
  setFocusPolicy(Qt::NoFocus);
  parent->installEventFilter(this);
  setGeometry(parent->rect());
  hide();
}

void HelpOverlay::setSections(const QList<Section>& sections) {
  sections_ = sections;
  update();
}

HelpOverlay::Section HelpOverlay::fromActions(const QString& title,
                                              const QList<QAction*>& actions) {
  Section s;
  s.title = title;
  for (QAction* a : actions) {
    if (!a || a->isSeparator() || a->shortcuts().isEmpty()) continue;
    QStringList keys;
    for (const QKeySequence& k : a->shortcuts()) {
      const QString t = k.toString(QKeySequence::NativeText);
      if (!keys.contains(t)) keys << t;
    }
    QString text =
        a->property("helpText").isValid() ? a->property("helpText").toString() : a->text();
    text.remove(QLatin1Char('&'));
    text.remove(QStringLiteral("…"));
    s.rows.append({keys.join(QStringLiteral(" / ")), text});
  }
  return s;
}

bool HelpOverlay::eventFilter(QObject* watched, QEvent* event) {
  if (watched == parentWidget() && event->type() == QEvent::Resize)
    setGeometry(parentWidget()->rect());
  return QWidget::eventFilter(watched, event);
}

void HelpOverlay::mousePressEvent(QMouseEvent*) {
  hide();
}

void HelpOverlay::paintEvent(QPaintEvent*) {
  QPainter p(this);
  p.setRenderHint(QPainter::Antialiasing);
  p.fillRect(rect(), QColor(0, 0, 0, 110));
  QFont base = font();
  QFont bold = base;
  bold.setBold(true);
  QFont title = bold;
  if (base.pointSizeF() > 0) title.setPointSizeF(base.pointSizeF() + 3);
  const QFontMetrics fm(base), fb(bold), ft(title);
  const int line = fm.height() + 3;
  const int col_gap = 28;
  const int margin = 22;

  // Lay the sections out in columns, filling each to the available height.
  const int avail_h = height() - 2 * margin - ft.height() - 60;
  struct Placed {
    int col, y;
  };
  QList<Placed> placed;
  QList<int> col_widths;
  int col = 0, y = 0, max_h = 0;
  int keys_w = 0;
  for (const Section& s : sections_)
    for (const auto& r : s.rows) keys_w = std::max(keys_w, fb.horizontalAdvance(r.first));
  keys_w = std::min(keys_w, 190);
  for (const Section& s : sections_) {
    const int h = fb.height() + 6 + static_cast<int>(s.rows.size()) * line + 12;
    if (y > 0 && y + h > avail_h) {
      ++col;
      y = 0;
    }
    placed.append({col, y});
    int w = fb.horizontalAdvance(s.title);
    for (const auto& r : s.rows) w = std::max(w, keys_w + 12 + fm.horizontalAdvance(r.second));
    while (col_widths.size() <= col) col_widths.append(0);
    col_widths[col] = std::max(col_widths[col], w);
    y += h;
    max_h = std::max(max_h, y);
  }
  int total_w = 0;
  for (int w : col_widths) total_w += w + col_gap;
  total_w = std::max(total_w - col_gap, 200);
  QRectF card(0, 0, total_w + 2 * margin, max_h + 2 * margin + ft.height() + 14 + line);
  card.moveCenter(QRectF(rect()).center());
  if (card.top() < 8) card.moveTop(8);
  p.setPen(QPen(QColor(255, 255, 255, 50), 1));
  p.setBrush(QColor(24, 26, 30, 238));
  p.drawRoundedRect(card, 10, 10);

  p.setFont(title);
  p.setPen(Qt::white);
  p.drawText(QPointF(card.left() + margin, card.top() + margin + ft.ascent()),
             tr("Labelling keys"));
  p.setFont(base);
  p.setPen(QColor(0xb0, 0xbe, 0xc5));
  p.drawText(QRectF(card.left() + margin, card.top() + margin, total_w, ft.height()),
             Qt::AlignRight | Qt::AlignVCenter, tr("F1 or ? shows and hides this, Esc closes"));
  const double top = card.top() + margin + ft.height() + 14;
  QList<int> col_x;
  int x = static_cast<int>(card.left()) + margin;
  for (int w : col_widths) {
    col_x.append(x);
    x += w + col_gap;
  }
  for (int i = 0; i < sections_.size(); ++i) {
    const Section& s = sections_[i];
    const double sx = col_x[placed[i].col];
    double sy = top + placed[i].y;
    p.setFont(bold);
    p.setPen(QColor(0x80, 0xd8, 0xff));
    p.drawText(QPointF(sx, sy + fb.ascent()), s.title);
    sy += fb.height() + 6;
    for (const auto& r : s.rows) {
      p.setFont(bold);
      p.setPen(QColor(0xff, 0xe0, 0x82));
      p.drawText(QRectF(sx, sy, keys_w, line), Qt::AlignLeft | Qt::AlignVCenter,
                 fb.elidedText(r.first, Qt::ElideRight, keys_w));
      p.setFont(base);
      p.setPen(QColor(0xec, 0xef, 0xf1));
      p.drawText(QRectF(sx + keys_w + 12, sy, col_widths[placed[i].col] - keys_w - 12, line),
                 Qt::AlignLeft | Qt::AlignVCenter, r.second);
      sy += line;
    }
  }
}

}  // namespace fj::ui::labelling
