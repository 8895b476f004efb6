// The patient's window: large, high-contrast guidance readable from a metre away, the camera view
// mirrored as the patient expects, the working area, an outline of where the hand goes, and a
// progress ring while holding still. Optional spoken prompts (Qt TextToSpeech), off by default.
#pragma once

#include <QFont>
#include <QImage>
#include <QRectF>
#include <QWidget>
#include <optional>

#include "detector/types.h"
#include "language.h"
#include "stability/stability_monitor.h"

class QTextToSpeech;

namespace fj::ui {

// The short sentence for a guidance state, in `language` (null: the application's language); uses
// the expected hand when known.
QString guidanceMessage(const core::StabilityUpdate& update,
                        std::optional<core::Handedness> expected, double hold_time_s,
                        const PatientLanguage* language = nullptr);

// Where the message goes in a patient window of this size (px), and the bold font it is drawn in:
// a third of the box height, smaller only as far as needed for the word-wrapped text to fit,
// but never below kSmallestMessagePx (where it may overflow).
inline constexpr int kSmallestMessagePx = 14;
QRectF patientMessageBox(QSize window);
QFont patientMessageFont(QFont base, const QString& text, QSize window);

class PatientWindow : public QWidget {
  Q_OBJECT
 public:
  explicit PatientWindow(QWidget* parent = nullptr);
  ~PatientWindow() override;

  void setFrame(const QImage& image, const core::StabilityUpdate& update);
  void setExpectedHand(std::optional<core::Handedness> hand);
  void setWorkingArea(const QRectF& area_px);
  void setHoldTime(double seconds) { hold_time_s_ = seconds; }
  void setMirrored(bool mirrored);
  void setSpeechEnabled(bool enabled);
  // The patient's language ("da", "de", "en"); empty follows the operator's (application) language.
  void setLanguage(const QString& code);
  QString language() const { return language_.language(); }
  bool speechEnabled() const { return speech_enabled_; }
  // Shows the window on screen `index` (full screen if asked); falls back to the primary screen.
  void showOnScreen(int index, bool full_screen);

  QString message() const { return message_; }
  core::GuidanceState state() const { return state_; }
  double progress() const { return progress_; }

 protected:
  void paintEvent(QPaintEvent*) override;
  void changeEvent(QEvent*) override;
  void keyPressEvent(QKeyEvent*) override;

 private:
  void refreshMessage();
  void retranslate();
  QString text(const char* source) const;  // in the patient's language (context PatientWindow)

  QImage image_;
  core::StabilityUpdate update_;
  core::GuidanceState state_ = core::GuidanceState::NoHand;
  std::optional<core::Handedness> expected_;
  QRectF working_area_;
  double hold_time_s_ = 2.0;
  double progress_ = 0.0;
  bool mirrored_ = true;
  QString message_;
  QString spoken_;
  bool speech_enabled_ = false;
  QTextToSpeech* speech_ = nullptr;
  PatientLanguage language_;
};

}  // namespace fj::ui
