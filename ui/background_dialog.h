// "Capture empty table": a count-down for the operator to clear the table, then the pipeline
// averages several frames and checks that nothing lies in view.
#pragma once

#include <QDialog>
#include <QTimer>

class QLabel;
class QProgressBar;

namespace fj::ui {

class Pipeline;

class BackgroundDialog : public QDialog {
  Q_OBJECT
 public:
  BackgroundDialog(Pipeline& pipeline, int countdown_s, int frames, QWidget* parent = nullptr);
  bool succeeded() const { return ok_; }
  QString resultMessage() const { return result_; }

 private:
  void tick();

  Pipeline& pipeline_;
  QTimer timer_;
  int left_s_;
  int frames_;
  bool ok_ = false;
  QString result_;
  QLabel* label_ = nullptr;
  QProgressBar* bar_ = nullptr;
};

}  // namespace fj::ui
