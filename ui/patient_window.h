// The patient's window: large, high-contrast guidance readable from a metre away, the camera view
// mirrored as the patient expects, the working area, an outline of where the hand goes, and a
// progress ring while holding still. Optional spoken prompts (Qt TextToSpeech), off by default.
#pragma once

#include <QImage>
#include <QWidget>
#include <optional>

#include "detector/types.h"
#include "stability/stability_monitor.h"

class QTextToSpeech;

namespace fj::ui {

// The short sentence for a guidance state (translated; uses the expected hand when known).
QString guidanceMessage(const core::StabilityUpdate& update,
                        std::optional<core::Handedness> expected, double hold_time_s);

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
};

}  // namespace fj::ui
