// The stereo side of the live workflow (Qt, no widgets): the loaded stereo calibration (handed to
// the pipeline, which then triangulates stereo frames and holds the hand still in mm), the last
// stable 3D joint set and its scan targets, their export, and the robot interface.
#pragma once

#include <QObject>
#include <QString>
#include <memory>

#include "pipeline.h"
#include "robot/target_publisher.h"

namespace fj::ui {

class StereoController : public QObject {
  Q_OBJECT
 public:
  explicit StereoController(Pipeline& pipeline, QObject* parent = nullptr);

  // Loads and validates a calibration file (OpenCV YAML) and gives it to the pipeline. Returns an
  // empty string, or a sentence naming the file and what is wrong with it.
  QString loadCalibration(const QString& path);
  void clearCalibration();
  // Replaces the loaded calibration's table_to_robot (table mm -> robot base mm, e.g. from a new
  // hand-eye calibration) and saves the calibration file atomically, so that the next start loads
  // it too; the pipeline's targets, the published and the exported ones (the last stable set,
  // re-expressed) use it from now on. Returns an empty string, or why it was not applied (no
  // calibration, not a rigid transform, the file could not be written): then nothing changed.
  QString setTableToRobot(const Eigen::Matrix4d& table_to_robot);
  std::shared_ptr<const core::StereoCalibration> calibration() const { return calibration_; }
  QString calibrationPath() const { return calibration_path_; }

  // The robot interface: listens on `address`:`port` when on. Returns false (publishing stays
  // off) with publishError() when the server cannot start.
  bool setPublishing(bool on, const QString& address = QStringLiteral("127.0.0.1"),
                     quint16 port = TargetPublisher::kDefaultPort);
  bool publishing() const { return publisher_.isListening(); }
  QString publishError() const { return publisher_.errorString(); }
  TargetPublisher& publisher() { return publisher_; }

  // The last stable stereo joint set (joints averaged over the hold), or null.
  std::shared_ptr<const core::StereoResult> lastStable() const { return last_stable_; }
  // Writes lastStable()'s targets (robot base frame) atomically; empty string or the reason.
  QString exportTargets(const QString& path) const;

  // Every processed frame (connect ScanController::frameReady): records and publishes stable
  // stereo joint sets.
  void onFrame(const ProcessedFrame& frame);

 signals:
  void calibrationChanged(bool loaded);
  // setTableToRobot() applied a new robot base frame to the loaded calibration.
  void tableToRobotChanged();
  // A stable stereo joint set: how many targets are usable, and the message's sequence number (0
  // when not publishing).
  void stableTargets(int usable_targets, quint64 sequence);

 private:
  Pipeline& pipeline_;
  std::shared_ptr<const core::StereoCalibration> calibration_;
  QString calibration_path_;
  std::shared_ptr<const core::StereoResult> last_stable_;
  TargetPublisher publisher_;
};

}  // namespace fj::ui
