#include "pipeline.h"

#include <QDir>
#include <chrono>

#include "detector/background.h"
#include "detector/detector.h"
#include "detector/errors.h"
#include "detector/image_io.h"
#include "stereo/stereo_detector.h"

namespace fj::ui {
namespace {

using Clock = std::chrono::steady_clock;

// Exponential moving average of a rate from the time between events.
class RateMeter {
 public:
  double tick() {
    const auto now = Clock::now();
    if (has_last_) {
      const double dt = std::chrono::duration<double>(now - last_).count();
      if (dt > 0) rate_ = rate_ <= 0 ? 1.0 / dt : 0.9 * rate_ + 0.1 / dt;
    }
    last_ = now;
    has_last_ = true;
    return rate_;
  }

 private:
  Clock::time_point last_;
  bool has_last_ = false;
  double rate_ = 0.0;
};

constexpr std::size_t kMaxQueuedWrites = 32;

}  // namespace

Pipeline::Pipeline(QObject* parent) : QObject(parent) {
  qRegisterMetaType<fj::ui::ProcessedFrame>("fj::ui::ProcessedFrame");
}

Pipeline::~Pipeline() {
  stop();
}

void Pipeline::start(std::unique_ptr<core::FrameSource> source) {
  stop();
  {
    std::lock_guard lock(mutex_);
    source_ = std::move(source);
    has_latest_ = false;
    delivered_ = processed_ = 0;
    stability_options_changed_ = true;  // a new source starts a new hold
    // The detection thread's detectors are new: give them the current options, background and
    // stereo calibration.
    detector_options_changed_ = background_changed_ = stereo_changed_ = true;
  }
  stopping_ = false;
  running_ = true;
  last_read_index_ = -1;
  capture_ = std::thread([this] { captureLoop(); });
  detect_ = std::thread([this] { detectLoop(); });
  writer_ = std::thread([this] { writerLoop(); });
}

void Pipeline::stop() {
  stopping_ = true;
  frame_ready_.notify_all();
  write_ready_.notify_all();
  if (capture_.joinable()) capture_.join();
  if (detect_.joinable()) detect_.join();
  if (writer_.joinable()) writer_.join();
  std::lock_guard lock(mutex_);
  if (source_) source_->close();
  running_ = false;
}

QString Pipeline::sourceDescription() const {
  std::lock_guard lock(mutex_);
  return source_ ? QString::fromStdString(source_->describe()) : QString();
}

void Pipeline::setDetectorOptions(const core::DetectorOptions& options) {
  options.check();
  std::lock_guard lock(mutex_);
  detector_options_ = options;
  detector_options_changed_ = true;
}

core::DetectorOptions Pipeline::detectorOptions() const {
  std::lock_guard lock(mutex_);
  return detector_options_;
}

void Pipeline::setStabilityOptions(const core::StabilityOptions& options) {
  options.check();
  std::lock_guard lock(mutex_);
  stability_options_ = options;
  stability_options_changed_ = true;
}

core::StabilityOptions Pipeline::stabilityOptions() const {
  std::lock_guard lock(mutex_);
  return stability_options_;
}

void Pipeline::setBackground(const cv::Mat& background) {
  std::lock_guard lock(mutex_);
  background_ = background.clone();
  background_changed_ = true;
}

void Pipeline::setStereoCalibration(std::shared_ptr<const core::StereoCalibration> calibration) {
  if (calibration) calibration->check("stereo calibration");
  std::lock_guard lock(mutex_);
  stereo_calibration_ = std::move(calibration);
  stereo_changed_ = true;
  stability_options_changed_ = true;  // px and mm holds do not mix
}

std::shared_ptr<const core::StereoCalibration> Pipeline::stereoCalibration() const {
  std::lock_guard lock(mutex_);
  return stereo_calibration_;
}

cv::Mat Pipeline::background() const {
  std::lock_guard lock(mutex_);
  return background_.clone();
}

void Pipeline::captureBackground(int frames) {
  std::lock_guard lock(mutex_);
  background_frames_wanted_ = std::max(1, frames);
}

void Pipeline::setRecordingFolder(const QString& folder) {
  if (!folder.isEmpty() && !QDir().mkpath(folder)) {
    emit recordingFailed(tr("Cannot create the recording folder %1.").arg(folder));
    return;
  }
  std::lock_guard lock(mutex_);
  record_folder_ = folder;
}

void Pipeline::captureLoop() {
  core::FrameSource* source = nullptr;
  {
    std::lock_guard lock(mutex_);
    source = source_.get();
  }
  if (!source) return;
  try {
    source->open();
  } catch (const core::SourceError& e) {
    emit sourceFailed(static_cast<int>(e.code()), QString::fromStdString(e.what()));
    return;
  }
  const bool live = source->isLive();
  const double fps = source->nominalFps() > 0 ? source->nominalFps() : 15.0;
  const auto start = Clock::now();
  long long n = 0;
  int skipped_in_a_row = 0;
  core::BackgroundAccumulator accumulator;
  while (!stopping_) {
    core::Frame f;
    try {
      if (!source->read(f)) {
        emit sourceEnded();
        break;
      }
      skipped_in_a_row = 0;
    } catch (const core::SourceError& e) {
      // One unreadable file of a replay is passed over (the source has moved on to the next);
      // a run of them, or any failure of a live source, ends the source.
      if (!live && e.code() == core::SourceError::Code::ReadFailed && ++skipped_in_a_row < 5) {
        emit frameSkipped(QString::fromStdString(e.what()));
        std::this_thread::sleep_for(std::chrono::duration<double>(1.0 / fps));
        continue;
      }
      emit sourceFailed(static_cast<int>(e.code()), QString::fromStdString(e.what()));
      break;
    } catch (const core::Error& e) {
      emit sourceFailed(static_cast<int>(core::SourceError::Code::ReadFailed),
                        QString::fromStdString(e.what()));
      break;
    }
    last_read_index_ = f.index;
    if (!live) {  // files replay at their nominal rate
      const auto due = start + std::chrono::duration_cast<Clock::duration>(
                                   std::chrono::duration<double>(n / fps));
      while (!stopping_ && Clock::now() < due)
        std::this_thread::sleep_for(std::chrono::milliseconds(2));
      f.timestamp_s = static_cast<double>(n) / fps;
    }
    ++n;
    bool finish_background = false;
    {
      std::lock_guard lock(mutex_);
      if (background_frames_wanted_ > 0) {
        try {
          accumulator.add(f.image);
        } catch (const core::Error&) {
          accumulator.reset();
          accumulator.add(f.image);
        }
        finish_background = accumulator.count() >= background_frames_wanted_;
      }
      latest_ = f;
      has_latest_ = true;
      ++delivered_;
      if (!record_folder_.isEmpty() && write_queue_.size() < kMaxQueuedWrites)
        write_queue_.emplace_back(f.index, f.image);
    }
    frame_ready_.notify_one();
    write_ready_.notify_one();
    if (finish_background) {
      // The empty table must be empty: no object found against a table estimated from the border,
      // and nothing moved while the frames were averaged.
      const cv::Mat mean = accumulator.mean();
      const double noise = accumulator.noiseSigma();
      accumulator.reset();
      core::DetectorOptions options;
      {
        std::lock_guard lock(mutex_);
        background_frames_wanted_ = 0;
        options = detector_options_;
      }
      core::Detector check(options);
      const core::DetectionResult r = check.detect(mean);
      if (r.status != core::Status::NoHand) {
        emit backgroundCaptured(
            false,
            tr("Something is lying in the view (a hand?). Clear the table and capture again."));
      } else if (noise > 12.0) {
        emit backgroundCaptured(false, tr("The view changed while the empty table was captured. "
                                          "Keep the table clear and still, then capture again."));
      } else {
        {
          std::lock_guard lock(mutex_);
          background_ = mean;
          background_changed_ = true;
        }
        emit backgroundCaptured(
            true, tr("Empty table captured (noise %1 grey levels).").arg(noise, 0, 'f', 1));
      }
    }
  }
}

void Pipeline::detectLoop() {
  core::Detector detector;
  std::unique_ptr<core::StereoDetector> stereo;
  core::StabilityMonitor monitor;
  RateMeter camera_rate, detect_rate;
  long long last_delivered = 0;
  double camera_fps = 0.0;
  while (true) {
    core::Frame f;
    long long delivered = 0, processed = 0;
    {
      std::unique_lock lock(mutex_);
      frame_ready_.wait(lock, [&] { return has_latest_ || stopping_; });
      if (stopping_) return;
      f = std::move(latest_);
      has_latest_ = false;
      delivered = delivered_;
      processed = ++processed_;
      try {
        if (detector_options_changed_) detector.setOptions(detector_options_);
        if (stability_options_changed_) monitor.setOptions(stability_options_);
      } catch (const core::Error&) {
        // Options were validated when set; keep the previous ones.
      }
      try {
        if (stereo_changed_) {
          stereo.reset();
          if (stereo_calibration_) {
            core::StereoOptions so;
            so.detector = detector_options_;
            stereo = std::make_unique<core::StereoDetector>(*stereo_calibration_, so);
          }
        } else if (stereo && detector_options_changed_) {
          core::StereoOptions so = stereo->options();
          so.detector = detector_options_;
          stereo->setOptions(so);
        }
      } catch (const core::Error&) {
        // The calibration and the options were validated when set; should they still fail, the
        // frames are detected in the left image alone.
      }
      stereo_changed_ = false;
      detector_options_changed_ = stability_options_changed_ = false;
      if (background_changed_) {
        try {
          detector.setBackground(background_);
        } catch (const core::Error&) {
          detector.setBackground(cv::Mat());
        }
        background_changed_ = false;
      }
    }
    for (long long i = last_delivered; i < delivered; ++i) camera_fps = camera_rate.tick();
    last_delivered = delivered;
    ProcessedFrame out;
    if (stereo && !f.right.empty()) {
      // The empty-table frame of the mono pipeline is one camera's; the stereo detectors estimate
      // the table from each frame.
      auto r = std::make_shared<core::StereoResult>(stereo->detect(f.image, f.right));
      const core::JointSet joints = r->jointSet();
      out.result = r->guidanceResult();
      out.stability = monitor.update(out.result, f.timestamp_s, &joints);
      if (out.stability.became_stable) stereo->applyStableJoints(*r, out.stability.stable_joints);
      const cv::Mat left = r->left_image.empty() ? f.image : r->left_image;
      const cv::Mat right = r->right_image.empty() ? f.right : r->right_image;
      // The view shows the image whose detection guides the patient.
      const bool right_guides = &r->guidanceResult() == &r->right;
      out.image = right_guides ? right : left;
      out.right = right_guides ? left : right;
      out.stereo = std::move(r);
    } else {
      out.result = detector.detect(f.image);
      if (out.result.status == core::Status::Error &&
          out.result.hasReason(core::Reason::BackgroundSizeMismatch)) {
        // The camera changed its resolution: the stored empty table no longer applies.
        detector.setBackground(cv::Mat());
        out.result = detector.detect(f.image);
      }
      out.stability = monitor.update(out.result, f.timestamp_s);
      out.image = f.image;
      out.right = f.right;
    }
    out.timestamp_s = f.timestamp_s;
    out.index = f.index;
    out.camera_fps = camera_fps;
    out.detection_fps = detect_rate.tick();
    out.dropped = delivered - processed;
    emit frameProcessed(out);
  }
}

void Pipeline::writerLoop() {
  while (true) {
    std::pair<long long, cv::Mat> item;
    QString folder;
    {
      std::unique_lock lock(mutex_);
      write_ready_.wait(lock, [&] { return !write_queue_.empty() || stopping_; });
      if (write_queue_.empty()) return;
      item = std::move(write_queue_.front());
      write_queue_.erase(write_queue_.begin());
      folder = record_folder_;
    }
    if (folder.isEmpty()) continue;
    const QString name = QStringLiteral("frame_%1.png").arg(item.first, 6, 10, QLatin1Char('0'));
    try {
      core::saveImage((QDir(folder).filePath(name)).toStdString(), item.second);
    } catch (const core::Error& e) {
      {
        std::lock_guard lock(mutex_);
        record_folder_.clear();
        write_queue_.clear();
      }
      emit recordingFailed(tr("Recording stopped: %1").arg(QString::fromStdString(e.what())));
    }
  }
}

}  // namespace fj::ui
