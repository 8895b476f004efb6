// The first hour: a wizard shown on the first start that chooses the camera or the demo, captures
// the empty table and waits for the first detection, with clear messages for what goes wrong.
#pragma once

#include <QWizard>

class QLabel;
class QRadioButton;
class QComboBox;

namespace fj::ui {

class MainWindow;

class FirstStartWizard : public QWizard {
  Q_OBJECT
 public:
  explicit FirstStartWizard(MainWindow& window, QWidget* parent = nullptr);
  // Camera devices present on this machine (/dev/video*), in order.
  static QStringList cameraDevices();

 private:
  void startChosenSource();

  MainWindow& window_;
  QRadioButton* demo_ = nullptr;
  QRadioButton* camera_ = nullptr;
  QComboBox* devices_ = nullptr;
  QLabel* source_status_ = nullptr;
  QLabel* table_status_ = nullptr;
  QLabel* hand_status_ = nullptr;
  bool table_ok_ = false;
  bool detected_ = false;
};

}  // namespace fj::ui
