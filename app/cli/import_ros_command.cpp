// fingerjoint-cli import-ros: a stereo calibration from the two ROS camera_info files of a
// rectified pair (as ROS's camera_calibration writes them), with the table and robot frames, the
// camera_info files having none, as OpenCV YAML for detect-stereo and the GUI.
#include <cstdio>
#include <ostream>
#include <string>

#include "commands.h"
#include "detector/errors.h"
#include "folders.h"
#include "stereo/calibration_io.h"

namespace fj::cli {

int runImportRos(const ImportRosArgs& args, std::ostream& out, std::ostream& err) {
  const char* me = "fingerjoint-cli import-ros: ";
  try {
    const Eigen::Matrix4d table_to_left = core::loadRigidTransform(args.table);
    const Eigen::Matrix4d table_to_robot =
        args.robot ? core::loadRigidTransform(*args.robot) : Eigen::Matrix4d::Identity();
    const core::StereoCalibration c =
        core::loadRosCameraInfoPair(args.left, args.right, table_to_left, table_to_robot);
    makeFolder(args.out.parent_path());
    c.save(args.out);
    char line[160];
    std::snprintf(line, sizeof(line), "%dx%d px, baseline %.3f mm, left fx %.2f px\n",
                  c.left.image_size.width, c.left.image_size.height, c.baselineMm(), c.left.fx);
    out << "stereo pair " << args.left.string() << " + " << args.right.string() << ": " << line;
    out << "wrote " << args.out.string() << "\n";
  } catch (const core::Error& e) {
    err << me << e.what() << "\n";
    return 2;
  }
  return 0;
}

}  // namespace fj::cli
