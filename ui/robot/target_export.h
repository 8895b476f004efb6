// Export of the scan targets of one joint set to a JSON file (core's targetsDocument: format
// "fingerjoint_scan_targets", robot base frame, mm), written atomically.
#pragma once

#include <Eigen/Core>
#include <QString>

#include "stereo/scan_target.h"
#include "stereo/stereo_result.h"

namespace fj::ui {

// Writes the file through QSaveFile (the old file stays intact if anything fails). Returns an
// empty string on success, else a translated sentence naming the file and the reason.
QString exportTargets(const QString& path, const core::StereoResult& result,
                      const Eigen::Matrix4d& table_to_robot,
                      const core::TargetOptions& options = {});

}  // namespace fj::ui
