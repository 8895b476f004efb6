// The GUI's evaluation view: runs `fingerjoint-cli eval`'s controller in a background thread with
// progress, then shows the summary and the same Qt Charts figures the CLI writes.
#pragma once

#include <QWidget>
#include <atomic>
#include <memory>
#include <thread>

#include "eval/runner.h"

class QCheckBox;
class QFormLayout;
class QLabel;
class QLineEdit;
class QProgressBar;
class QPushButton;
class QTabWidget;
class QTextBrowser;

namespace fj::ui {

class EvaluationView : public QWidget {
  Q_OBJECT
 public:
  explicit EvaluationView(QWidget* parent = nullptr);
  ~EvaluationView() override;

  void setLabelsFile(const QString& path);
  bool running() const { return running_; }
  const core::EvalRun* lastRun() const { return run_.get(); }

 public slots:
  void start();
  void cancel();
  void exportReport();

 signals:
  void finished(bool ok, const QString& message);

 protected:
  void changeEvent(QEvent*) override;

 private:
  void retranslate();
  void onProgress(int done, int total, const QString& file);
  void onFinished(std::shared_ptr<core::EvalRun> run, const QString& error);
  QLineEdit* pathRow(bool folder, QFormLayout* form);

  QLineEdit *labels_ = nullptr, *images_ = nullptr, *background_ = nullptr, *boxes_ = nullptr,
            *subjects_ = nullptr, *backgrounds_ = nullptr, *split_by_ = nullptr;
  QLabel* split_by_label_ = nullptr;
  QCheckBox* verify_ = nullptr;
  QPushButton *run_button_ = nullptr, *cancel_button_ = nullptr, *export_button_ = nullptr;
  QProgressBar* progress_ = nullptr;
  QLabel* status_ = nullptr;
  QTextBrowser* summary_ = nullptr;
  QTabWidget* charts_ = nullptr;
  QTabWidget* results_ = nullptr;
  QFormLayout* form_ = nullptr;
  std::thread worker_;
  std::atomic<bool> cancel_{false};
  bool running_ = false;
  std::shared_ptr<core::EvalRun> run_;
};

}  // namespace fj::ui
