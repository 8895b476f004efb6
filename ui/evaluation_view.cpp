#include "evaluation_view.h"

#include <QCheckBox>
#include <QFileDialog>
#include <QFormLayout>
#include <QHBoxLayout>
#include <QLabel>
#include <QLineEdit>
#include <QMessageBox>
#include <QPointer>
#include <QProgressBar>
#include <QPushButton>
#include <QScrollArea>
#include <QTabWidget>
#include <QTextBrowser>
#include <QVBoxLayout>

#include "charts/eval_charts.h"
#include "detector/errors.h"
#include "eval/report.h"

namespace fj::ui {
namespace {

struct Cancelled {};

std::optional<std::filesystem::path> optionalPath(const QLineEdit* e) {
  const QString t = e->text().trimmed();
  return t.isEmpty() ? std::nullopt : std::optional<std::filesystem::path>(t.toStdString());
}

}  // namespace

EvaluationView::EvaluationView(QWidget* parent) : QWidget(parent) {
  auto* layout = new QVBoxLayout(this);
  auto* form = new QFormLayout;
  labels_ = pathRow(tr("Labels (COCO JSON):"), false, form);
  images_ = pathRow(tr("Images folder (optional):"), true, form);
  background_ = pathRow(tr("Empty-table frame for all (optional):"), false, form);
  boxes_ = pathRow(tr("Fingertip boxes (optional):"), false, form);
  subjects_ = pathRow(tr("Subjects table (optional):"), false, form);
  backgrounds_ = pathRow(tr("Per-subject empty tables (optional):"), true, form);
  verify_ = new QCheckBox(tr("Verification on"), this);
  verify_->setChecked(true);
  form->addRow(QString(), verify_);
  layout->addLayout(form);

  auto* buttons = new QHBoxLayout;
  run_button_ = new QPushButton(tr("Run evaluation"), this);
  cancel_button_ = new QPushButton(tr("Cancel"), this);
  export_button_ = new QPushButton(tr("Save report…"), this);
  cancel_button_->setEnabled(false);
  export_button_->setEnabled(false);
  buttons->addWidget(run_button_);
  buttons->addWidget(cancel_button_);
  buttons->addWidget(export_button_);
  buttons->addStretch(1);
  layout->addLayout(buttons);
  progress_ = new QProgressBar(this);
  status_ = new QLabel(this);
  status_->setWordWrap(true);
  layout->addWidget(progress_);
  layout->addWidget(status_);
  auto* results = new QTabWidget(this);
  summary_ = new QTextBrowser(this);
  results->addTab(summary_, tr("Summary"));
  charts_ = new QTabWidget(this);
  results->addTab(charts_, tr("Figures"));
  layout->addWidget(results, 1);

  connect(run_button_, &QPushButton::clicked, this, &EvaluationView::start);
  connect(cancel_button_, &QPushButton::clicked, this, &EvaluationView::cancel);
  connect(export_button_, &QPushButton::clicked, this, &EvaluationView::exportReport);
}

EvaluationView::~EvaluationView() {
  cancel_ = true;
  if (worker_.joinable()) worker_.join();
}

QLineEdit* EvaluationView::pathRow(const QString& label, bool folder, QFormLayout* form) {
  auto* row = new QWidget(this);
  auto* h = new QHBoxLayout(row);
  h->setContentsMargins(0, 0, 0, 0);
  auto* edit = new QLineEdit(row);
  auto* browse = new QPushButton(tr("Browse…"), row);
  h->addWidget(edit, 1);
  h->addWidget(browse);
  connect(browse, &QPushButton::clicked, this, [this, edit, folder, label] {
    const QString p = folder ? QFileDialog::getExistingDirectory(this, label, edit->text())
                             : QFileDialog::getOpenFileName(this, label, edit->text());
    if (!p.isEmpty()) edit->setText(p);
  });
  form->addRow(label, row);
  return edit;
}

void EvaluationView::setLabelsFile(const QString& path) {
  labels_->setText(path);
}

void EvaluationView::start() {
  if (running_) return;
  if (labels_->text().trimmed().isEmpty()) {
    status_->setText(tr("Choose a labels file first."));
    return;
  }
  core::EvalConfig config;
  config.labels = labels_->text().trimmed().toStdString();
  config.images_dir = optionalPath(images_);
  config.background = optionalPath(background_);
  config.boxes = optionalPath(boxes_);
  config.subjects = optionalPath(subjects_);
  config.backgrounds_dir = optionalPath(backgrounds_);
  config.verify = verify_->isChecked();
  if (worker_.joinable()) worker_.join();
  cancel_ = false;
  running_ = true;
  run_button_->setEnabled(false);
  cancel_button_->setEnabled(true);
  export_button_->setEnabled(false);
  progress_->setRange(0, 0);
  status_->setText(tr("Loading…"));
  QPointer<EvaluationView> self(this);
  worker_ = std::thread([this, self, config] {
    std::shared_ptr<core::EvalRun> run;
    QString error;
    try {
      run = std::make_shared<core::EvalRun>(
          core::runEvaluation(config, [this, self](int done, int total, const std::string& file) {
            if (cancel_) throw Cancelled{};
            const QString f = QString::fromStdString(file);
            QMetaObject::invokeMethod(
                self,
                [self, done, total, f] {
                  if (self) self->onProgress(done, total, f);
                },
                Qt::QueuedConnection);
          }));
    } catch (const Cancelled&) {
      error = tr("Cancelled.");
    } catch (const core::Error& e) {
      error = QString::fromStdString(e.what());
    } catch (const std::exception& e) {
      error = tr("The evaluation failed: %1").arg(QString::fromLocal8Bit(e.what()));
    }
    QMetaObject::invokeMethod(
        self,
        [self, run, error] {
          if (self) self->onFinished(run, error);
        },
        Qt::QueuedConnection);
  });
}

void EvaluationView::cancel() {
  cancel_ = true;
}

void EvaluationView::onProgress(int done, int total, const QString& file) {
  progress_->setRange(0, total);
  progress_->setValue(done);
  status_->setText(tr("%1 of %2: %3").arg(done).arg(total).arg(file));
}

void EvaluationView::onFinished(std::shared_ptr<core::EvalRun> run, const QString& error) {
  running_ = false;
  run_button_->setEnabled(true);
  cancel_button_->setEnabled(false);
  progress_->setRange(0, 1);
  progress_->setValue(1);
  if (!run) {
    status_->setText(error);
    emit finished(false, error);
    return;
  }
  run_ = run;
  export_button_->setEnabled(true);
  const auto& s = run->summary;
  status_->setText(tr("%1 images evaluated, %2 accepted.").arg(run->images.size()).arg(s.accepted));
  summary_->setMarkdown(QString::fromStdString(core::reportMarkdown(*run, {})));
  while (charts_->count() > 0) delete charts_->widget(0);
  for (const NamedChart& c : renderEvaluationCharts(*run)) {
    auto* label = new QLabel;
    label->setPixmap(QPixmap::fromImage(c.image));
    auto* scroll = new QScrollArea;
    scroll->setWidget(label);
    charts_->addTab(scroll, QString::fromStdString(c.file_name).remove(QStringLiteral(".png")));
  }
  emit finished(true, status_->text());
}

void EvaluationView::exportReport() {
  if (!run_) return;
  const QString dir = QFileDialog::getExistingDirectory(this, tr("Save the report into folder"));
  if (dir.isEmpty()) return;
  try {
    const std::filesystem::path d = dir.toStdString();
    core::ReportFiles files;
    files.plots = writeEvaluationCharts(*run_, d);
    core::writeReport(*run_, files, d);
    status_->setText(tr("Report saved to %1").arg(dir));
  } catch (const core::Error& e) {
    QMessageBox::warning(this, tr("Save report"), QString::fromStdString(e.what()));
  }
}

}  // namespace fj::ui
