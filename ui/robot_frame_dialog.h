// "Robot base frame": the stereo calibration's table_to_robot, the rigid transform from the table
// frame to the robot base frame (mm: X_robot = R X_table + t), entered in a 4x4 grid (the bottom
// row is fixed to 0 0 0 1) or loaded from the result of a hand-eye calibration (a calibration file
// or any OpenCV YAML/JSON file with a `table_to_robot` or `transform` 4x4 matrix, or a text file
// of 16 numbers in 4 rows: core::loadRigidTransform). Every edit is validated at once (a number in
// every cell, an orthonormal rotation with determinant +1); the message under the grid says what
// is wrong, or what the transform does, and OK is enabled only for a valid transform.
#pragma once

#include <Eigen/Core>
#include <QDialog>
#include <array>
#include <functional>
#include <optional>

class QLabel;
class QLineEdit;
class QPushButton;

namespace fj::ui {

class RobotFrameDialog : public QDialog {
  Q_OBJECT
 public:
  // Applies a valid transform on OK: returns an empty string (the dialog closes) or why it could
  // not be applied (shown in the dialog, which stays open with the values).
  using Apply = std::function<QString(const Eigen::Matrix4d&)>;

  // `current`: the transform shown first (and restored by Reset); `calibration_file`: where OK
  // stores it (named in the dialog).
  RobotFrameDialog(const Eigen::Matrix4d& current, const QString& calibration_file, Apply apply,
                   QWidget* parent = nullptr);

  // The editable cells: rows 0..2, columns 0..3 (rotation in columns 0..2, translation mm in 3).
  QLineEdit* cell(int row, int col) const { return cells_[row][col]; }
  // The grid's transform, or nothing when a cell is not a number or the transform is not rigid
  // (message() says why).
  std::optional<Eigen::Matrix4d> transform() const;
  void setTransform(const Eigen::Matrix4d& T);
  // The line under the grid: the problem, or the summary of a valid transform.
  QString message() const;

  // Reads a transform file into the grid; returns an empty string or the reason (also shown),
  // in which case the grid keeps its values.
  QString loadFile(const QString& path);
  // Replaces a nearly orthonormal rotation (values rounded when printed or typed) by the nearest
  // rotation; returns false (and says why) when the rotation is too far from one.
  bool useNearestRotation();

  void accept() override;

 private:
  struct Parsed {
    std::optional<Eigen::Matrix4d> transform;
    QString problem;         // empty when transform is set
    int row = -1, col = -1;  // the cell concerned, when there is one
  };
  Parsed parse() const;
  void validate();
  void showProblem(const QString& text);

  Eigen::Matrix4d current_;
  Apply apply_;
  std::array<std::array<QLineEdit*, 4>, 3> cells_{};
  QLabel* message_ = nullptr;
  QPushButton* ok_ = nullptr;
  QPushButton* nearest_ = nullptr;
};

}  // namespace fj::ui
