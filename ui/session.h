// A scan session: anonymous patient code, the hand(s) to scan, camera and detector settings, the
// empty-table frame and the recorded stable joint sets. Saved as one folder (session.json,
// background.png, stable/NNN.png), every file written atomically (QSaveFile).
#pragma once

#include <QDateTime>
#include <QImage>
#include <QString>
#include <QStringList>
#include <QVector>
#include <stdexcept>

#include "detector/detection_result.h"

namespace fj::ui {

class SessionError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct JointRecord {
  QString finger;       // thumb..little
  QString joint;        // tip, dip, pip, mcp
  double x = 0, y = 0;  // image px
  double confidence = 0;
};

struct StableJointSet {
  QDateTime time;
  QString hand;  // left / right
  double finger_width_px = 0;
  QVector<JointRecord> joints;
  QImage frame;        // the camera frame the set was detected in
  QString frame_file;  // relative to the session folder once saved
};

class Session {
 public:
  QString patient_code;  // anonymous code, never a name
  QStringList hands;     // "left", "right" in scan order
  QString camera;        // source description
  QString detector_options_yaml;
  QImage background;  // the empty-table frame (may be null)
  QVector<StableJointSet> stable_sets;
  QDateTime created = QDateTime::currentDateTimeUtc();
  QString notes;

  // True when `code` is an acceptable anonymous code (1-32 of A-Z a-z 0-9 _ -).
  static bool validPatientCode(const QString& code);
  // Records the joints of a detection with joints.
  void addStableSet(const core::DetectionResult& result, const QImage& frame);

  // Writes the folder (created if needed). Throws SessionError naming the file that failed; files
  // already in place are never left half-written.
  void save(const QString& folder) const;
  // Reads a folder written by save(). Throws SessionError naming the file and field.
  static Session load(const QString& folder);
};

}  // namespace fj::ui
