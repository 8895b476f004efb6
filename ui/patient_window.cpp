#include "patient_window.h"

#include <QCoreApplication>
#include <QEvent>
#include <QFontMetricsF>
#include <QGuiApplication>
#include <QKeyEvent>
#include <QPainter>
#include <QPainterPath>
#include <QScreen>
#include <QTextToSpeech>
#include <QWindow>
#include <cmath>

#include "palette.h"

namespace fj::ui {
namespace {

// A stylised right hand, palm down, fingers pointing up, in a unit box [0,1]x[0,1].
QPainterPath handOutline() {
  QPainterPath path;
  path.setFillRule(Qt::WindingFill);
  path.addRoundedRect(QRectF(0.18, 0.45, 0.56, 0.45), 0.08, 0.08);  // palm
  const double xs[4] = {0.20, 0.34, 0.48, 0.62};
  const double tops[4] = {0.10, 0.02, 0.07,
                          0.20};  // little..index for a right hand seen from above
  for (int i = 0; i < 4; ++i)
    path.addRoundedRect(QRectF(xs[i], tops[i], 0.11, 0.55 - tops[i]), 0.055, 0.055);
  // Thumb, angled out to the side.
  QPainterPath thumb;
  thumb.addRoundedRect(QRectF(-0.06, -0.25, 0.12, 0.42), 0.06, 0.06);
  QTransform t;
  t.translate(0.80, 0.62);
  t.rotate(40);
  path.addPath(t.map(thumb));
  return path.simplified();
}

QColor stateColor(core::GuidanceState s) {
  switch (s) {
    case core::GuidanceState::Stable:
      return kGreen;
    case core::GuidanceState::HoldingStill:
      return kSkyBlue;
    case core::GuidanceState::NoHand:
      return Qt::white;
    default:
      return kOrange;
  }
}

}  // namespace

namespace {
// The context of the patient's texts (as PatientWindow::tr would use), looked up through the
// patient's own language.
constexpr char kContext[] = "fj::ui::PatientWindow";
}  // namespace

QString guidanceMessage(const core::StabilityUpdate& u, std::optional<core::Handedness> expected,
                        double hold_time_s, const PatientLanguage* language) {
  using core::GuidanceState;
  const auto t = [language](const char* source, int n = -1) {
    return language ? language->translate(kContext, source, n)
                    : QCoreApplication::translate(kContext, source, nullptr, n);
  };
  const bool left = expected && *expected == core::Handedness::Left;
  const bool right = expected && *expected == core::Handedness::Right;
  switch (u.state) {
    case GuidanceState::NoHand:
      if (left)
        return t(
            QT_TRANSLATE_NOOP("fj::ui::PatientWindow", "Place your left hand inside the frame"));
      if (right)
        return t(
            QT_TRANSLATE_NOOP("fj::ui::PatientWindow", "Place your right hand inside the frame"));
      return t(QT_TRANSLATE_NOOP("fj::ui::PatientWindow", "Place your hand inside the frame"));
    case GuidanceState::PartlyOutside:
      return t(QT_TRANSLATE_NOOP("fj::ui::PatientWindow", "Move your hand fully inside the frame"));
    case GuidanceState::WrongHand:
      if (left) return t(QT_TRANSLATE_NOOP("fj::ui::PatientWindow", "Please use your left hand"));
      return t(QT_TRANSLATE_NOOP("fj::ui::PatientWindow", "Please use your right hand"));
    case GuidanceState::NotAccepted:
      for (core::Reason r : u.reasons)
        if (r == core::Reason::FingersCross || r == core::Reason::FingerSpreadImplausible ||
            r == core::Reason::FingerLengthImplausible)
          return t(QT_TRANSLATE_NOOP("fj::ui::PatientWindow",
                                     "Keep your fingers straight and a little apart"));
      return t(QT_TRANSLATE_NOOP("fj::ui::PatientWindow", "Spread your fingers a little"));
    case GuidanceState::Moving:
      return t(QT_TRANSLATE_NOOP("fj::ui::PatientWindow", "Hold still"));
    case GuidanceState::HoldingStill: {
      const int left_s = static_cast<int>(std::ceil(std::max(0.0, hold_time_s - u.held_s)));
      return t(QT_TRANSLATE_N_NOOP("fj::ui::PatientWindow", "Hold still — %n s"),
               std::max(1, left_s));
    }
    case GuidanceState::Stable:
      return t(QT_TRANSLATE_NOOP("fj::ui::PatientWindow",
                                 "Thank you — keep your hand still while the scan runs"));
  }
  return {};
}

QRectF patientMessageBox(QSize window) {
  const int W = window.width(), H = window.height();
  const int text_h = std::max(48, H / 5);
  return {W * 0.03, H - text_h - H * 0.02, W * 0.94, double(text_h)};
}

QFont patientMessageFont(QFont font, const QString& text, QSize window) {
  const QRectF box = patientMessageBox(window);
  font.setBold(true);
  const int largest = std::max(18, int(box.height()) / 3);
  for (int px = largest; px > kSmallestMessagePx; px -= std::max(1, px / 16)) {
    font.setPixelSize(px);
    const QRectF needed =
        QFontMetricsF(font).boundingRect(box, Qt::AlignCenter | Qt::TextWordWrap, text);
    if (needed.width() <= box.width() && needed.height() <= box.height()) return font;
  }
  font.setPixelSize(kSmallestMessagePx);
  return font;
}

PatientWindow::PatientWindow(QWidget* parent) : QWidget(parent, Qt::Window) {
  setMinimumSize(480, 360);
  retranslate();
}

QString PatientWindow::text(const char* source) const {
  return language_.translate(kContext, source);
}

void PatientWindow::setLanguage(const QString& code) {
  language_.setLanguage(code);
  if (speech_) speech_->setLocale(QLocale(language_.effectiveLanguage()));
  retranslate();
  update();
}

void PatientWindow::retranslate() {
  setWindowTitle(text(QT_TR_NOOP("FingerJoint — patient view")));
  setAccessibleName(text(QT_TR_NOOP("Patient guidance")));
  spoken_.clear();  // say the prompt again, in the new language
  refreshMessage();
}

PatientWindow::~PatientWindow() = default;

void PatientWindow::setFrame(const QImage& image, const core::StabilityUpdate& guidance) {
  image_ = image;
  update_ = guidance;
  state_ = guidance.state;
  progress_ = guidance.state == core::GuidanceState::Stable ? 1.0 : guidance.progress;
  refreshMessage();
  update();
}

void PatientWindow::setExpectedHand(std::optional<core::Handedness> hand) {
  expected_ = hand;
  refreshMessage();
  update();
}

void PatientWindow::setWorkingArea(const QRectF& area) {
  working_area_ = area;
  update();
}

void PatientWindow::setMirrored(bool mirrored) {
  mirrored_ = mirrored;
  update();
}

void PatientWindow::setSpeechEnabled(bool enabled) {
  speech_enabled_ = enabled;
  if (enabled && !speech_) {
    speech_ = new QTextToSpeech(this);  // without an engine it stays in the error state, harmlessly
    speech_->setLocale(QLocale(language_.effectiveLanguage()));
  }
  spoken_.clear();
  refreshMessage();
}

void PatientWindow::showOnScreen(int index, bool full_screen) {
  const auto screens = QGuiApplication::screens();
  QScreen* screen =
      (index >= 0 && index < screens.size()) ? screens[index] : QGuiApplication::primaryScreen();
  if (screen) {
    setGeometry(screen->availableGeometry().adjusted(40, 40, -40, -40));
    if (windowHandle()) windowHandle()->setScreen(screen);
  }
  if (full_screen)
    showFullScreen();
  else
    showNormal();
  raise();
}

void PatientWindow::refreshMessage() {
  message_ = guidanceMessage(update_, expected_, hold_time_s_, &language_);
  // Speak a new kind of prompt only (not every second of the count-down).
  const QString key = QString::number(static_cast<int>(update_.state)) + message_.left(12);
  if (speech_enabled_ && speech_ && key != spoken_ && speech_->state() != QTextToSpeech::Error) {
    spoken_ = key;
    speech_->say(message_);
  }
  setAccessibleDescription(message_);
}

void PatientWindow::changeEvent(QEvent* e) {
  if (e->type() == QEvent::LanguageChange && language_.language().isEmpty()) {
    if (speech_) speech_->setLocale(QLocale(language_.effectiveLanguage()));
    retranslate();  // follows the operator's language
  }
  QWidget::changeEvent(e);
}

void PatientWindow::keyPressEvent(QKeyEvent* e) {
  if (e->key() == Qt::Key_Escape && isFullScreen())
    showNormal();
  else if (e->key() == Qt::Key_F11)
    isFullScreen() ? showNormal() : showFullScreen();
  else
    QWidget::keyPressEvent(e);
}

void PatientWindow::paintEvent(QPaintEvent*) {
  QPainter p(this);
  p.setRenderHint(QPainter::Antialiasing);
  p.fillRect(rect(), QColor(12, 12, 16));
  const int W = width(), H = height();
  const int text_h = std::max(48, H / 5);
  const QRectF view_box(W * 0.04, H * 0.04, W * 0.92, H - text_h - H * 0.06);
  const QColor accent = stateColor(state_);

  // Camera view, mirrored, letterboxed.
  if (!image_.isNull()) {
    const double s =
        std::min(view_box.width() / image_.width(), view_box.height() / image_.height());
    const QSizeF size(image_.width() * s, image_.height() * s);
    const QRectF target(view_box.center() - QPointF(size.width() / 2, size.height() / 2), size);
    p.save();
    p.translate(target.topLeft());
    p.scale(s, s);
    if (mirrored_) {
      p.translate(image_.width(), 0);
      p.scale(-1, 1);
    }
    p.drawImage(QPointF(0, 0), image_);
    const QRectF area = working_area_.isEmpty()
                            ? QRectF(image_.rect())
                                  .adjusted(image_.width() * 0.1, image_.height() * 0.08,
                                            -image_.width() * 0.1, -image_.height() * 0.08)
                            : working_area_;
    QPen frame(accent, 6.0 / s);
    p.setPen(frame);
    p.setBrush(Qt::NoBrush);
    p.drawRoundedRect(area, 12 / s, 12 / s);
    if (state_ == core::GuidanceState::NoHand || state_ == core::GuidanceState::PartlyOutside ||
        state_ == core::GuidanceState::WrongHand) {
      // Where the hand goes: an outline inside the working area (fingers away from the patient).
      QPainterPath hand = handOutline();
      QTransform t;
      const double side = std::min(area.width(), area.height()) * 0.85;
      t.translate(area.center().x() - side / 2, area.center().y() - side / 2);
      t.scale(side, side);
      const bool left = expected_ && *expected_ == core::Handedness::Left;
      if (left != mirrored_) {  // the outline is a right hand as seen from above
        t.translate(1, 0);
        t.scale(-1, 1);
      }
      QPen outline(QColor(255, 255, 255, 220), 4.0 / s, Qt::DashLine);
      p.setPen(outline);
      p.setBrush(QColor(255, 255, 255, 30));
      p.drawPath(t.map(hand));
    }
    p.restore();
  } else {
    p.setPen(QColor(160, 160, 160));
    QFont f = font();
    f.setPixelSize(std::max(14, H / 24));
    p.setFont(f);
    p.drawText(view_box, Qt::AlignCenter, text(QT_TR_NOOP("Waiting for the camera…")));
  }

  // Progress ring while holding still; full when stable.
  if (state_ == core::GuidanceState::HoldingStill || state_ == core::GuidanceState::Stable) {
    const double r = std::min(W, H) * 0.09;
    const QRectF ring(W - r * 2.6, H * 0.06, 2 * r, 2 * r);
    p.setPen(QPen(QColor(60, 60, 70), r * 0.25));
    p.drawEllipse(ring);
    p.setPen(QPen(accent, r * 0.25, Qt::SolidLine, Qt::RoundCap));
    p.drawArc(ring, 90 * 16, -static_cast<int>(360 * 16 * progress_));
  }

  // The message, large and high-contrast; smaller only where a long sentence needs it.
  const QRectF text_box = patientMessageBox(size());
  p.setFont(patientMessageFont(font(), message_, size()));
  p.fillRect(text_box, QColor(0, 0, 0));
  p.setPen(accent);
  p.drawText(text_box, Qt::AlignCenter | Qt::TextWordWrap, message_);
}

}  // namespace fj::ui
