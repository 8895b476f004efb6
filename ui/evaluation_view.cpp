#include "evaluation_view.h"

#include <QCheckBox>
#include <QEvent>
#include <QFileDialog>
#include <QFormLayout>
#include <QHBoxLayout>
#include <QLabel>
#include <QLineEdit>
#include <QMessageBox>
#include <QPointer>
#include <QProgressBar>
#include <QPushButton>
#include <QRegularExpression>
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
  auto* form = form_ = new QFormLayout;
  labels_ = pathRow(false, form);
  images_ = pathRow(true, form);
  background_ = pathRow(false, form);
  boxes_ = pathRow(false, form);
  subjects_ = pathRow(false, form);
  backgrounds_ = pathRow(true, form);
  // Extra splits of the results: per-image fields of the labels, e.g. who labelled each image.
  split_by_ = new QLineEdit(this);
  split_by_->setObjectName(QStringLiteral("splitBy"));
  split_by_label_ = new QLabel(this);
  form->addRow(split_by_label_, split_by_);
  verify_ = new QCheckBox(this);
  verify_->setChecked(true);
  form->addRow(QString(), verify_);
  layout->addLayout(form);

  auto* buttons = new QHBoxLayout;
  run_button_ = new QPushButton(this);
  cancel_button_ = new QPushButton(this);
  export_button_ = new QPushButton(this);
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
  auto* results = results_ = new QTabWidget(this);
  summary_ = new QTextBrowser(this);
  results->addTab(summary_, QString());
  charts_ = new QTabWidget(this);
  results->addTab(charts_, QString());
  layout->addWidget(results, 1);
  retranslate();

  connect(run_button_, &QPushButton::clicked, this, &EvaluationView::start);
  connect(cancel_button_, &QPushButton::clicked, this, &EvaluationView::cancel);
  connect(export_button_, &QPushButton::clicked, this, &EvaluationView::exportReport);
}

EvaluationView::~EvaluationView() {
  cancel_ = true;
  if (worker_.joinable()) worker_.join();
}

void EvaluationView::retranslate() {
  const std::pair<QLineEdit*, const char*> rows[] = {
      {labels_, QT_TR_NOOP("Labels (COCO JSON):")},
      {images_, QT_TR_NOOP("Images folder (optional):")},
      {background_, QT_TR_NOOP("Empty-table frame for all (optional):")},
      {boxes_, QT_TR_NOOP("Fingertip boxes (optional):")},
      {subjects_, QT_TR_NOOP("Subjects table (optional):")},
      {backgrounds_, QT_TR_NOOP("Per-subject empty tables (optional):")}};
  for (const auto& [edit, text] : rows) {
    if (auto* l = qobject_cast<QLabel*>(form_->labelForField(edit->parentWidget())))
      l->setText(tr(text));
    for (auto* b : edit->parentWidget()->findChildren<QPushButton*>()) b->setText(tr("Browse…"));
  }
  split_by_label_->setText(tr("Split by label fields (optional):"));
  split_by_->setPlaceholderText(tr("e.g. mcp_annotators, separated by commas"));
  split_by_->setToolTip(
      tr("Per-image fields of the labels file by which the results are also split, each split "
         "per kind of point (subject, hand and table are split anyway)"));
  verify_->setText(tr("Verification on"));
  run_button_->setText(tr("Run evaluation"));
  cancel_button_->setText(tr("Cancel"));
  export_button_->setText(tr("Save report…"));
  results_->setTabText(0, tr("Summary"));
  results_->setTabText(1, tr("Figures"));
}

void EvaluationView::changeEvent(QEvent* e) {
  if (e->type() == QEvent::LanguageChange) retranslate();
  QWidget::changeEvent(e);
}

QLineEdit* EvaluationView::pathRow(bool folder, QFormLayout* form) {
  auto* row = new QWidget(this);
  auto* h = new QHBoxLayout(row);
  h->setContentsMargins(0, 0, 0, 0);
  auto* edit = new QLineEdit(row);
  auto* browse = new QPushButton(row);
  h->addWidget(edit, 1);
  h->addWidget(browse);
  connect(browse, &QPushButton::clicked, this, [this, edit, folder, form, row] {
    auto* l = qobject_cast<QLabel*>(form->labelForField(row));
    const QString label = l ? l->text() : QString();
    const QString p = folder ? QFileDialog::getExistingDirectory(this, label, edit->text())
                             : QFileDialog::getOpenFileName(this, label, edit->text());
    if (!p.isEmpty()) edit->setText(p);
  });
  form->addRow(new QLabel(this), row);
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
  for (const QString& name :
       split_by_->text().split(QRegularExpression(QStringLiteral("[,\\s]+")), Qt::SkipEmptyParts))
    config.split_by.push_back(name.toStdString());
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
