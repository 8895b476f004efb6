// The list of the 21 points of the image on screen: colour, name, keys, state; a click selects.
#pragma once

#include <QTreeWidget>

#include "io/coco.h"
#include "labelling/label_document.h"

namespace fj::ui::labelling {

class PointList : public QTreeWidget {
  Q_OBJECT

 public:
  explicit PointList(QWidget* parent = nullptr);

  void setPointSet(PointSet set);
  void setState(const core::ImageLabels& labels, const Suggestions& suggestions);
  void setCurrentPoint(int keypoint);

 signals:
  void pointChosen(int keypoint);

 private:
  void rebuild();
  PointSet set_ = PointSet::Project15;
  bool updating_ = false;
};

}  // namespace fj::ui::labelling
