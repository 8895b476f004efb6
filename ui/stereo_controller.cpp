#include "stereo_controller.h"

#include "detector/errors.h"
#include "robot/target_export.h"
#include "stereo/scan_target.h"

namespace fj::ui {

StereoController::StereoController(Pipeline& pipeline, QObject* parent)
    : QObject(parent), pipeline_(pipeline) {}

QString StereoController::loadCalibration(const QString& path) {
  try {
    auto calibration = std::make_shared<const core::StereoCalibration>(
        core::StereoCalibration::load(path.toStdString()));
    pipeline_.setStereoCalibration(calibration);
    calibration_ = std::move(calibration);
    calibration_path_ = path;
    last_stable_.reset();
    emit calibrationChanged(true);
    return {};
  } catch (const core::Error& e) {
    return tr("The stereo calibration could not be loaded: %1")
        .arg(QString::fromStdString(e.what()));
  }
}

void StereoController::clearCalibration() {
  pipeline_.setStereoCalibration(nullptr);
  calibration_.reset();
  calibration_path_.clear();
  last_stable_.reset();
  emit calibrationChanged(false);
}

QString StereoController::setTableToRobot(const Eigen::Matrix4d& table_to_robot) {
  if (!calibration_)
    return tr("Load a stereo calibration first: the robot base frame is stored in it.");
  core::StereoCalibration updated = *calibration_;
  updated.table_to_robot = table_to_robot;
  try {
    updated.check(calibration_path_.toStdString());
    updated.save(calibration_path_.toStdString());
  } catch (const core::Error& e) {
    return tr("The robot base frame was not applied: %1").arg(QString::fromStdString(e.what()));
  }
  auto calibration = std::make_shared<const core::StereoCalibration>(std::move(updated));
  pipeline_.setStereoCalibration(calibration);
  calibration_ = std::move(calibration);
  if (last_stable_) {
    auto restated = std::make_shared<core::StereoResult>(*last_stable_);
    core::setTableToRobot(*restated, table_to_robot);
    last_stable_ = std::move(restated);
  }
  emit tableToRobotChanged();
  return {};
}

bool StereoController::setPublishing(bool on, const QString& address, quint16 port) {
  if (!on) {
    publisher_.stop();
    return true;
  }
  return publisher_.start(QHostAddress(address), port);
}

QString StereoController::exportTargets(const QString& path) const {
  if (!last_stable_ || !calibration_)
    return tr(
        "There are no scan targets to export yet: load a stereo calibration, start a stereo "
        "source and hold the hand still until it is stable.");
  return fj::ui::exportTargets(path, *last_stable_, calibration_->table_to_robot);
}

void StereoController::onFrame(const ProcessedFrame& frame) {
  if (!frame.stereo || !frame.stability.became_stable || !calibration_) return;
  // A frame detected before a new robot base frame reached the pipeline carries the old one.
  auto stable = std::make_shared<core::StereoResult>(*frame.stereo);
  core::setTableToRobot(*stable, calibration_->table_to_robot);
  last_stable_ = std::move(stable);
  const std::uint64_t sequence =
      publisher_.publish(*last_stable_, calibration_->table_to_robot, frame.index);
  emit stableTargets(last_stable_->usableTargetCount(), sequence);
}

}  // namespace fj::ui
