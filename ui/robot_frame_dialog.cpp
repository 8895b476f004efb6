#include "robot_frame_dialog.h"

#include <Eigen/Geometry>
#include <QDialogButtonBox>
#include <QFileDialog>
#include <QFileInfo>
#include <QGridLayout>
#include <QHBoxLayout>
#include <QLabel>
#include <QLineEdit>
#include <QLocale>
#include <QPushButton>
#include <QVBoxLayout>
#include <cmath>
#include <numbers>

#include "detector/errors.h"
#include "geometry/stereo_calibration.h"
#include "stereo/calibration_io.h"

namespace fj::ui {
namespace {

// A cell's number: '.' or ',' as the decimal separator, no thousands separators (which would make
// "1.000" mean 1000 in one locale and 1 in another).
std::optional<double> number(QString text) {
  text = text.trimmed().replace(QLatin1Char(','), QLatin1Char('.'));
  QLocale c = QLocale::c();
  c.setNumberOptions(QLocale::RejectGroupSeparator);
  bool ok = false;
  const double v = c.toDouble(text, &ok);
  if (!ok || !std::isfinite(v)) return std::nullopt;
  return v;
}

QString shown(double v) {
  return QString::number(v, 'g', 12);
}

}  // namespace

RobotFrameDialog::RobotFrameDialog(const Eigen::Matrix4d& current, const QString& calibration_file,
                                   Apply apply, QWidget* parent)
    : QDialog(parent), current_(current), apply_(std::move(apply)) {
  setWindowTitle(tr("Robot base frame"));
  auto* intro = new QLabel(
      tr("The rigid transform from the table frame to the robot base frame, as a hand-eye "
         "calibration gives it: X_robot = R · X_table + t (rotation R in the first three "
         "columns, translation t in mm in the last). OK stores it in the stereo calibration "
         "%1.")
          .arg(QFileInfo(calibration_file).fileName()),
      this);
  intro->setWordWrap(true);
  intro->setToolTip(calibration_file);

  auto* grid = new QGridLayout;
  const QStringList heads = {tr("R · x"), tr("R · y"), tr("R · z"), tr("t (mm)")};
  for (int c = 0; c < 4; ++c) {
    auto* head = new QLabel(heads[c], this);
    head->setAlignment(Qt::AlignCenter);
    grid->addWidget(head, 0, c);
  }
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 4; ++c) {
      auto* e = new QLineEdit(this);
      e->setObjectName(QStringLiteral("cell_%1_%2").arg(r).arg(c));
      e->setAlignment(Qt::AlignRight);
      e->setMinimumWidth(110);
      e->setAccessibleName(tr("Row %1, column %2").arg(r + 1).arg(c + 1));
      connect(e, &QLineEdit::textEdited, this, &RobotFrameDialog::validate);
      cells_[r][c] = e;
      grid->addWidget(e, r + 1, c);
    }
  for (int c = 0; c < 4; ++c) {
    auto* fixed = new QLabel(c == 3 ? QStringLiteral("1") : QStringLiteral("0"), this);
    fixed->setAlignment(Qt::AlignRight | Qt::AlignVCenter);
    fixed->setEnabled(false);
    fixed->setToolTip(tr("The bottom row of a rigid transform is always 0 0 0 1."));
    grid->addWidget(fixed, 4, c);
  }

  message_ = new QLabel(this);
  message_->setObjectName(QStringLiteral("message"));
  message_->setWordWrap(true);
  message_->setTextInteractionFlags(Qt::TextSelectableByMouse);
  message_->setMinimumHeight(3 * fontMetrics().height());
  message_->setAlignment(Qt::AlignTop | Qt::AlignLeft);

  auto* load = new QPushButton(tr("Load from file…"), this);
  load->setToolTip(
      tr("A stereo calibration or another OpenCV YAML/JSON file with a 4x4 table_to_robot or "
         "transform matrix, or a text file of 16 numbers in 4 rows."));
  connect(load, &QPushButton::clicked, this, [this] {
    const QString path = QFileDialog::getOpenFileName(
        this, tr("Load robot base frame"), QString(),
        tr("Transforms (*.yaml *.yml *.json *.xml *.txt);;All files (*)"));
    if (!path.isEmpty()) loadFile(path);
  });
  nearest_ = new QPushButton(tr("Nearest rotation"), this);
  nearest_->setToolTip(
      tr("Replaces a rotation whose values were rounded by the nearest exact rotation."));
  connect(nearest_, &QPushButton::clicked, this, &RobotFrameDialog::useNearestRotation);

  auto* buttons = new QDialogButtonBox(
      QDialogButtonBox::Ok | QDialogButtonBox::Cancel | QDialogButtonBox::Reset, this);
  ok_ = buttons->button(QDialogButtonBox::Ok);
  buttons->button(QDialogButtonBox::Reset)->setToolTip(tr("Back to the calibration's transform."));
  connect(buttons->button(QDialogButtonBox::Reset), &QPushButton::clicked, this,
          [this] { setTransform(current_); });
  connect(buttons, &QDialogButtonBox::accepted, this, &RobotFrameDialog::accept);
  connect(buttons, &QDialogButtonBox::rejected, this, &RobotFrameDialog::reject);
  auto* tools = new QHBoxLayout;
  tools->addWidget(load);
  tools->addWidget(nearest_);
  tools->addStretch(1);

  auto* layout = new QVBoxLayout(this);
  layout->addWidget(intro);
  layout->addLayout(grid);
  layout->addLayout(tools);
  layout->addWidget(message_);
  layout->addWidget(buttons);
  setTransform(current);
}

void RobotFrameDialog::setTransform(const Eigen::Matrix4d& T) {
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 4; ++c) cells_[r][c]->setText(shown(T(r, c)));
  validate();
}

RobotFrameDialog::Parsed RobotFrameDialog::parse() const {
  Parsed p;
  Eigen::Matrix4d T = Eigen::Matrix4d::Identity();
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 4; ++c) {
      const QString text = cells_[r][c]->text().trimmed();
      const auto v = number(text);
      if (!v) {
        p.row = r;
        p.col = c;
        p.problem =
            text.isEmpty()
                ? tr("Row %1, column %2 is empty.").arg(r + 1).arg(c + 1)
                : tr("Row %1, column %2: “%3” is not a number.").arg(r + 1).arg(c + 1).arg(text);
        return p;
      }
      T(r, c) = *v;
    }
  const core::RigidTransformIssue issue = core::rigidTransformIssue(T);
  switch (issue.kind) {
    case core::RigidTransformIssue::Kind::None:
      p.transform = T;
      break;
    case core::RigidTransformIssue::Kind::NotOrthonormal:
      p.problem = tr("The rotation (the first three columns) is not orthonormal: R^T·R differs "
                     "from the identity by up to %1 (at most %2 is allowed). Its columns must be "
                     "unit vectors at right angles; if the values were rounded, “Nearest "
                     "rotation” corrects them.")
                      .arg(issue.value, 0, 'g', 3)
                      .arg(core::kRigidRotationTolerance, 0, 'g', 1);
      break;
    case core::RigidTransformIssue::Kind::Reflection:
      p.problem = tr("The rotation has determinant %1: it mirrors the frame (a left-handed "
                     "frame), which no robot pose does. Check the signs of its columns.")
                      .arg(issue.value, 0, 'f', 4);
      break;
    case core::RigidTransformIssue::Kind::NonFinite:
    case core::RigidTransformIssue::Kind::BottomRow:
      // The cells hold finite numbers and the bottom row is fixed: cannot happen here.
      p.problem = tr("The transform is not rigid.");
      break;
  }
  return p;
}

std::optional<Eigen::Matrix4d> RobotFrameDialog::transform() const {
  return parse().transform;
}

QString RobotFrameDialog::message() const {
  return message_->text();
}

void RobotFrameDialog::showProblem(const QString& text) {
  message_->setStyleSheet(QStringLiteral("color: #d55e00;"));  // vermillion (Okabe-Ito)
  message_->setText(text);
}

void RobotFrameDialog::validate() {
  const Parsed p = parse();
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 4; ++c)
      cells_[r][c]->setStyleSheet(r == p.row && c == p.col ? QStringLiteral("background: #fbe0cc;")
                                                           : QString());
  ok_->setEnabled(p.transform.has_value());
  nearest_->setEnabled(!p.transform && p.row < 0);
  if (!p.transform) {
    showProblem(p.problem);
    return;
  }
  const Eigen::Matrix4d& T = *p.transform;
  const Eigen::AngleAxisd rotation(Eigen::Matrix3d(T.topLeftCorner<3, 3>()));
  // Where the robot base sits in the table frame: a plausibility check for the user.
  const Eigen::Vector3d origin = -(T.topLeftCorner<3, 3>().transpose() * T.topRightCorner<3, 1>());
  const double degrees = rotation.angle() * 180.0 / std::numbers::pi;
  const QString turn = degrees < 0.05 ? tr("no rotation")
                                      : tr("a rotation of %1° about (%2, %3, %4)")
                                            .arg(degrees, 0, 'f', 1)
                                            .arg(rotation.axis().x(), 0, 'f', 3)
                                            .arg(rotation.axis().y(), 0, 'f', 3)
                                            .arg(rotation.axis().z(), 0, 'f', 3);
  message_->setStyleSheet(QString());
  message_->setText(tr("A rigid transform: %1. The robot base's origin lies at (%2, %3, %4) mm "
                       "in the table frame.")
                        .arg(turn)
                        .arg(origin.x(), 0, 'f', 1)
                        .arg(origin.y(), 0, 'f', 1)
                        .arg(origin.z(), 0, 'f', 1));
}

QString RobotFrameDialog::loadFile(const QString& path) {
  try {
    setTransform(core::loadRigidTransform(path.toStdString()));
    return {};
  } catch (const core::Error& e) {
    const QString why = tr("The file was not loaded (the values above are unchanged): %1")
                            .arg(QString::fromStdString(e.what()));
    showProblem(why);
    return why;
  }
}

bool RobotFrameDialog::useNearestRotation() {
  const Parsed p = parse();
  if (p.transform) return true;
  if (p.row >= 0) return false;  // a cell is not a number: the message says which
  Eigen::Matrix4d T = Eigen::Matrix4d::Identity();
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 4; ++c) T(r, c) = *number(cells_[r][c]->text());
  const auto nearest = core::nearestRigidTransform(T);
  if (!nearest) {
    showProblem(
        tr("The rotation is too far from a rotation to be corrected (a wrong sign, "
           "a swapped or scaled column?): check the values."));
    return false;
  }
  setTransform(*nearest);
  return true;
}

void RobotFrameDialog::accept() {
  const Parsed p = parse();
  if (!p.transform) {
    showProblem(p.problem);
    return;
  }
  const QString error = apply_(*p.transform);
  if (!error.isEmpty()) {
    showProblem(error);
    return;
  }
  QDialog::accept();
}

}  // namespace fj::ui
