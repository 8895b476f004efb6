// The live pipeline: source -> detector -> stability monitor -> the GUI, off the GUI thread.
// A capture thread reads frames at the source's pace into a one-frame mailbox; a detection thread
// always takes the newest frame, so when detection is slower than the camera, frames are dropped,
// never queued without bound. Results reach the GUI thread as queued signals.
#pragma once

#include <QObject>
#include <atomic>
#include <condition_variable>
#include <memory>
#include <mutex>
#include <opencv2/core.hpp>
#include <thread>

#include "detector/detection_result.h"
#include "detector/detector_options.h"
#include "geometry/stereo_calibration.h"
#include "sources/frame_source.h"
#include "stability/stability_monitor.h"
#include "stereo/stereo_result.h"

namespace fj::ui {

struct ProcessedFrame {
  // BGR8, never modified after it is emitted (shared between threads). With a stereo calibration
  // and a stereo source: the rectified left and right images the detector saw.
  cv::Mat image;
  cv::Mat right;  // stereo right image, or empty
  double timestamp_s = 0.0;
  long long index = 0;
  core::DetectionResult result;     // in px of `image`; the stereo result's guidance detection
  core::StabilityUpdate stability;  // on 3D joints (mm) for stereo frames
  // Stereo frames with a calibration loaded: the 3D joints and targets (with the joints averaged
  // over the hold when stability.became_stable). Null otherwise.
  std::shared_ptr<const core::StereoResult> stereo;
  double camera_fps = 0.0;     // frames delivered by the source per second
  double detection_fps = 0.0;  // frames detected per second
  long long dropped = 0;       // frames the detector never saw so far
};

class Pipeline : public QObject {
  Q_OBJECT
 public:
  explicit Pipeline(QObject* parent = nullptr);
  ~Pipeline() override;

  // Replaces the source and starts it (stops the old one first). Thread-safe against the workers.
  void start(std::unique_ptr<core::FrameSource> source);
  void stop();
  bool running() const { return running_; }
  QString sourceDescription() const;
  // The source's index of the last frame it delivered (-1 before the first): frames up to it may
  // still come out of detection after the source has failed.
  long long lastReadIndex() const { return last_read_index_; }

  void setDetectorOptions(const core::DetectorOptions& options);  // applies from the next frame
  core::DetectorOptions detectorOptions() const;
  void setStabilityOptions(const core::StabilityOptions& options);
  core::StabilityOptions stabilityOptions() const;
  // With a calibration, stereo frames (Frame::right set) go through the stereo detector and the
  // stability monitor compares the joints' 3D table positions (tolerance_mm); null goes back to
  // detecting in the left image alone. Applies from the next frame.
  void setStereoCalibration(std::shared_ptr<const core::StereoCalibration> calibration);
  std::shared_ptr<const core::StereoCalibration> stereoCalibration() const;
  void setBackground(const cv::Mat& background);  // empty: estimate the table from each frame
  cv::Mat background() const;

  // Averages the next `frames` frames as the empty table; checks first that no hand is in view.
  // Answers with backgroundCaptured().
  void captureBackground(int frames);
  // Raw frames are written to `folder` (PNG, in a writer thread; dropped if the disk is too slow).
  void setRecordingFolder(const QString& folder);

 signals:
  void frameProcessed(const fj::ui::ProcessedFrame& frame);
  void sourceFailed(int code, const QString& message);  // code: core::SourceError::Code
  void sourceEnded();
  // A replayed file (an image of a folder) could not be read and was passed over; the replay goes
  // on with the next one.
  void frameSkipped(const QString& message);
  void backgroundCaptured(bool ok, const QString& message);
  void recordingFailed(const QString& message);

 private:
  void captureLoop();
  void detectLoop();
  void writerLoop();

  mutable std::mutex mutex_;
  std::condition_variable frame_ready_;
  std::unique_ptr<core::FrameSource> source_;
  std::thread capture_, detect_, writer_;
  std::atomic<bool> running_{false};
  std::atomic<bool> stopping_{false};
  std::atomic<long long> last_read_index_{-1};  // the source's index of the last frame read

  // Mailbox and shared state (guarded by mutex_).
  core::Frame latest_;
  bool has_latest_ = false;
  long long delivered_ = 0, processed_ = 0;
  core::DetectorOptions detector_options_;
  bool detector_options_changed_ = true;
  core::StabilityOptions stability_options_;
  bool stability_options_changed_ = true;
  cv::Mat background_;
  bool background_changed_ = true;
  std::shared_ptr<const core::StereoCalibration> stereo_calibration_;
  bool stereo_changed_ = false;
  int background_frames_wanted_ = 0;
  QString record_folder_;
  std::vector<std::pair<long long, cv::Mat>> write_queue_;
  std::condition_variable write_ready_;
};

}  // namespace fj::ui

Q_DECLARE_METATYPE(fj::ui::ProcessedFrame)
