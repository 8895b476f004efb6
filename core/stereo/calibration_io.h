// Calibration files beyond the project's own YAML (geometry/stereo_calibration.h): the stereo pair
// as two ROS camera_info files, and the robot's hand-eye transform as a small matrix file.
#pragma once

#include <Eigen/Core>
#include <filesystem>
#include <string>
#include <utility>

#include "geometry/ros_camera_info.h"
#include "geometry/stereo_calibration.h"

namespace fj::core {

// The two camera_info of the pair with the rectification the stereo pipeline uses
// (StereoRectification: R1/R2 as rectification_matrix, P1/P2 as projection_matrix, their
// translation column in metres as ROS has it: P2(0,3) = -fx' * baseline in m).
std::pair<RosCameraInfo, RosCameraInfo> rectifiedRosCameraInfoPair(
    const StereoCalibration& calibration, const std::string& left_name = "left",
    const std::string& right_name = "right");

// Writes DIR/<left_name>.yaml and DIR/<right_name>.yaml (camera_name left_name / right_name) of
// rectifiedRosCameraInfoPair, atomically; creates DIR. Returns the two paths. Throws
// Error(WriteFailed).
std::pair<std::filesystem::path, std::filesystem::path> saveRosCameraInfoPair(
    const StereoCalibration& calibration, const std::filesystem::path& dir,
    const std::string& left_name = "left", const std::string& right_name = "right");

// The stereo calibration described by a pair of camera_info files: the intrinsics of each, and R
// and T recovered from the rectification (R1, R2) and projection (P1, P2) matrices:
// X_rect_left = R1 X_left, X_rect_right = R2 X_right = X_rect_left + (P2[0,3] / P2[0,0],
// P2[1,3] / P2[1,1], 0), so R = R2^T R1 and T = R2^T (P2[0,3] / P2[0,0], P2[1,3] / P2[1,1], 0),
// read in metres (ROS's unit) and returned in mm. camera_info has no table or robot frame: they
// come from the arguments. Throws Error(InvalidCalibration, subject, "<file>: key '...': why")
// when the two files do not describe one rectified stereo pair: different image sizes,
// rectification matrices that are not rotations, a left projection with a translation,
// projections that disagree in focal length or (for a horizontal pair) principal row, a right
// projection without a baseline or with one along both axes, a baseline outside 1 mm to 2 m (a
// file in mm reads 1000 times too long), a last row other than [0 0 1 0].
StereoCalibration stereoFromRosCameraInfo(const RosCameraInfo& left, const RosCameraInfo& right,
                                          const std::string& left_subject,
                                          const std::string& right_subject,
                                          const Eigen::Matrix4d& table_to_left,
                                          const Eigen::Matrix4d& table_to_robot);

// Reads both files (loadRosCameraInfo) and calls stereoFromRosCameraInfo.
StereoCalibration loadRosCameraInfoPair(const std::filesystem::path& left,
                                        const std::filesystem::path& right,
                                        const Eigen::Matrix4d& table_to_left,
                                        const Eigen::Matrix4d& table_to_robot);

// A 4x4 rigid transform (e.g. the robot's table_to_robot from a hand-eye calibration), mm. Accepted
// forms: 16 numbers row by row, separated by blanks, commas, semicolons, brackets or newlines
// ('#' starts a comment); or an OpenCV YAML/XML/JSON file with a 4x4 matrix under the key
// `table_to_robot` (so a calibration file also works) or `transform`, either an !!opencv-matrix or
// a list of four rows of four numbers (or of 16 numbers), so the JSON of detect-stereo and of the
// exported targets works too. Throws
// Error(FileNotFound / FileUnreadable) or Error(InvalidCalibration, path, why) for another count of
// numbers or a transform that is not rigid (checkRigidTransform).
Eigen::Matrix4d loadRigidTransform(const std::filesystem::path& path);
// The text form loadRigidTransform reads (four rows of four numbers).
std::string rigidTransformText(const Eigen::Matrix4d& T);

}  // namespace fj::core
