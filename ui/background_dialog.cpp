#include "background_dialog.h"

#include <QDialogButtonBox>
#include <QLabel>
#include <QProgressBar>
#include <QPushButton>
#include <QVBoxLayout>

#include "pipeline.h"

namespace fj::ui {

BackgroundDialog::BackgroundDialog(Pipeline& pipeline, int countdown_s, int frames, QWidget* parent)
    : QDialog(parent), pipeline_(pipeline), left_s_(countdown_s), frames_(frames) {
  setWindowTitle(tr("Capture empty table"));
  auto* layout = new QVBoxLayout(this);
  label_ = new QLabel(this);
  label_->setWordWrap(true);
  QFont f = label_->font();
  f.setPointSizeF(f.pointSizeF() * 1.4);
  label_->setFont(f);
  bar_ = new QProgressBar(this);
  bar_->setRange(0, countdown_s);
  layout->addWidget(label_);
  layout->addWidget(bar_);
  auto* buttons = new QDialogButtonBox(QDialogButtonBox::Cancel, this);
  connect(buttons, &QDialogButtonBox::rejected, this, &QDialog::reject);
  layout->addWidget(buttons);
  connect(&timer_, &QTimer::timeout, this, &BackgroundDialog::tick);
  connect(&pipeline_, &Pipeline::backgroundCaptured, this,
          [this, buttons](bool ok, const QString& message) {
            ok_ = ok;
            result_ = message;
            label_->setText(message);
            bar_->setRange(0, 1);
            bar_->setValue(1);
            buttons->setStandardButtons(QDialogButtonBox::Close);
            connect(buttons, &QDialogButtonBox::rejected, this,
                    ok ? &QDialog::accept : &QDialog::reject);
          });
  tick();
  timer_.start(1000);
  resize(440, 160);
}

void BackgroundDialog::tick() {
  if (left_s_ > 0) {
    label_->setText(tr("Remove the hand and everything else from the table. Capturing in %n s…",
                       nullptr, left_s_));
    bar_->setValue(bar_->maximum() - left_s_);
    --left_s_;
    return;
  }
  timer_.stop();
  label_->setText(tr("Capturing the empty table — keep it clear…"));
  bar_->setRange(0, 0);  // busy
  pipeline_.captureBackground(frames_);
}

}  // namespace fj::ui
