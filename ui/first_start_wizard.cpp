#include "first_start_wizard.h"

#include <QComboBox>
#include <QDir>
#include <QLabel>
#include <QPushButton>
#include <QRadioButton>
#include <QVBoxLayout>

#include "background_dialog.h"
#include "detection_panel.h"
#include "live_view.h"
#include "main_window.h"

namespace fj::ui {
namespace {

QLabel* wrapped(const QString& text, QWidget* parent) {
  auto* l = new QLabel(text, parent);
  l->setWordWrap(true);
  return l;
}

}  // namespace

QStringList FirstStartWizard::cameraDevices() {
  QStringList out;
  for (const QString& name :
       QDir(QStringLiteral("/dev")).entryList({QStringLiteral("video*")}, QDir::System, QDir::Name))
    out << QStringLiteral("/dev/") + name;
  return out;
}

FirstStartWizard::FirstStartWizard(MainWindow& window, QWidget* parent)
    : QWizard(parent), window_(window) {
  setWindowTitle(tr("Welcome to FingerJoint"));
  setOption(QWizard::NoBackButtonOnStartPage);

  // 1. The source.
  auto* p1 = new QWizardPage(this);
  p1->setTitle(tr("Where do the images come from?"));
  auto* l1 = new QVBoxLayout(p1);
  l1->addWidget(wrapped(tr("FingerJoint watches a camera looking down at the table. Without a "
                           "camera, the demo plays a "
                           "synthetic hand so that you can try everything."),
                        p1));
  demo_ = new QRadioButton(tr("Demo (no camera needed)"), p1);
  camera_ = new QRadioButton(tr("Camera:"), p1);
  devices_ = new QComboBox(p1);
  const QStringList cams = cameraDevices();
  devices_->addItems(cams);
  l1->addWidget(demo_);
  l1->addWidget(camera_);
  l1->addWidget(devices_);
  source_status_ = wrapped(QString(), p1);
  l1->addWidget(source_status_);
  if (cams.isEmpty()) {
    camera_->setEnabled(false);
    devices_->setEnabled(false);
    source_status_->setText(
        tr("No camera was found on this computer (no /dev/video* device). Connect one and start "
           "FingerJoint again, or use the demo."));
    demo_->setChecked(true);
  } else {
    camera_->setChecked(true);
  }
  addPage(p1);

  // 2. The empty table.
  auto* p2 = new QWizardPage(this);
  p2->setTitle(tr("Capture the empty table"));
  auto* l2 = new QVBoxLayout(p2);
  l2->addWidget(wrapped(
      tr("The detector compares every frame with a picture of the empty table. Remove hands and "
         "objects from the table, then capture it. It is kept for this camera and its settings."),
      p2));
  auto* capture = new QPushButton(tr("Capture empty table…"), p2);
  table_status_ = wrapped(QString(), p2);
  l2->addWidget(capture);
  l2->addWidget(table_status_);
  connect(capture, &QPushButton::clicked, this, [this] {
    BackgroundDialog d(window_.controller().pipeline(), 3, 15, this);
    d.exec();
    table_ok_ = d.succeeded();
    table_status_->setText(d.resultMessage());
  });
  addPage(p2);

  // 3. The first detection.
  auto* p3 = new QWizardPage(this);
  p3->setTitle(tr("Place a hand"));
  auto* l3 = new QVBoxLayout(p3);
  l3->addWidget(wrapped(tr("Place a hand palm down in the working area, fingers a little apart. "
                           "The state below follows "
                           "what the detector sees."),
                        p3));
  hand_status_ = wrapped(tr("Waiting for the first frame…"), p3);
  QFont f = hand_status_->font();
  f.setPointSizeF(f.pointSizeF() * 1.3);
  hand_status_->setFont(f);
  l3->addWidget(hand_status_);
  addPage(p3);

  connect(this, &QWizard::currentIdChanged, this, [this](int id) {
    if (id == 1) startChosenSource();
  });
  connect(&window_.controller(), &ScanController::frameReady, this,
          [this](const QImage&, const ProcessedFrame& frame) {
            if (currentId() != 2) return;
            const auto& r = frame.result;
            QString text;
            if (r.status == core::Status::Detected) {
              detected_ = true;
              text = tr("Detected: a %1 hand with all five fingers. You are ready.")
                         .arg(r.hand == core::Handedness::Left ? tr("left") : tr("right"));
            } else if (r.status == core::Status::NoHand) {
              text = tr("No hand in view yet.");
            } else if (!r.reasons.empty()) {
              text = reasonText(r.reasons.front());
            }
            const auto expected = window_.detectionPanel()->expectedHand();
            if (expected && r.hand != core::Handedness::Unknown && r.hand != *expected)
              text = *expected == core::Handedness::Left
                         ? tr("That is the right hand; this scan is for the left hand.")
                         : tr("That is the left hand; this scan is for the right hand.");
            hand_status_->setText(text);
          });
  connect(&window_.controller(), &ScanController::sourceProblem, this, [this](const QString& m) {
    if (m.isEmpty()) return;
    source_status_->setText(m);
    table_status_->setText(m);
    hand_status_->setText(m);
  });
  resize(560, 380);
}

void FirstStartWizard::startChosenSource() {
  if (demo_->isChecked()) {
    window_.startDemo();
    return;
  }
  core::CameraSettings cs;
  cs.device = devices_->currentText().toStdString();
  window_.controller().startSource([cs] { return core::makeCameraSource(cs); },
                                   QStringLiteral("camera"));
}

}  // namespace fj::ui
