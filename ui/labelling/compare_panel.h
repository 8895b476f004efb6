// The compare view's side panel: what the labels are compared with (the detector, or a second
// annotator's labels file), the per-joint errors of the image on screen, and the inter-annotator
// report over the whole dataset.
#pragma once

#include <QWidget>
#include <optional>

#include "io/label_compare.h"

class QComboBox;
class QLabel;
class QPushButton;
class QTableWidget;

namespace fj::ui::labelling {

class ComparePanel : public QWidget {
  Q_OBJECT

 public:
  enum class Source { Detector = 0, LabelsFile = 1 };

  explicit ComparePanel(QWidget* parent = nullptr);

  Source source() const;
  void setSource(Source source);
  void setOtherFile(const QString& file);  // shown; empty: none chosen
  void setImageComparison(const std::optional<core::ImageComparison>& comparison,
                          const QString& status);
  void setReport(const std::optional<core::LabelComparison>& report, const QString& title);

 signals:
  void sourceChanged();
  void chooseFileRequested();
  void reportRequested();
  void saveReportRequested();
  void pointChosen(int keypoint);

 private:
  QComboBox* source_;
  QLabel* file_;
  QPushButton* choose_;
  QLabel* status_;
  QTableWidget* image_table_;
  QLabel* report_title_;
  QTableWidget* report_table_;
  QPushButton* compute_;
  QPushButton* save_;
};

}  // namespace fj::ui::labelling
