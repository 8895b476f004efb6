// The labelling canvas: one image with its points, skeleton, suggestions and comparison, zoom and
// pan, a magnifier at the cursor and the name of the next point beside it. It never changes
// labels itself: it asks for changes through signals, and the widget turns them into undoable
// edits. All positions in signals are image px (origin at the centre of the top-left pixel),
// rounded to 0.01 px.
#pragma once

#include <QIcon>
#include <QWidget>
#include <memory>
#include <optional>

#include "io/coco.h"
#include "io/label_compare.h"
#include "labelling/label_document.h"
#include "labelling/skeleton_template.h"

namespace fj::ui::labelling {

class LabelCanvas : public QWidget {
  Q_OBJECT

 public:
  enum class Mode { Place, MeasureWidth };
  enum class Marker { Visible, Estimated, Suggestion, Other };

  // The canvas's markers as icons, for legends (Other: a point of the compared labelling).
  static QIcon legendIcon(Marker marker, const QColor& colour);
  // Green below 0.25 FW, amber below 0.5 FW, red beyond; grey when unknown.
  static QColor errorColour(double fw);

  explicit LabelCanvas(QWidget* parent = nullptr);
  ~LabelCanvas() override;

  // A new image (the view fits it); `problem` is shown instead when the image could not be read.
  void setImage(const QImage& image, const QString& problem = {});
  bool hasImage() const;
  QSize imageSize() const;
  void setLabels(const core::ImageLabels& labels, const Suggestions& suggestions);
  void setCurrentPoint(int keypoint);  // -1: none (every point is placed)
  int currentPoint() const;
  void setPlacementVisibility(int visibility);  // given to the next placed point: 2 or 1
  void setPointSet(PointSet set);
  void setProgress(int decided, int total);
  // Another labelling of this image drawn with error lines (nullopt: none).
  void setComparison(const std::optional<core::ImageComparison>& comparison);
  void setMode(Mode mode);
  Mode mode() const;
  void setBrightnessContrast(int brightness, int contrast);  // display only, -100..100 each
  void setMagnifierEnabled(bool on);
  bool magnifierEnabled() const;
  void setShowNames(bool on);
  void setEmptyText(const QString& text);
  // A short message shown at the bottom of the canvas for a few seconds.
  void showMessage(const QString& text, int ms = 5000);

  // View: screen px per image px.
  double zoom() const;
  void zoomBy(double factor);
  void zoomIn() { zoomBy(1.25); }
  void zoomOut() { zoomBy(1.0 / 1.25); }
  void fitToWindow();
  void actualSize();
  // Mapping between widget positions and image px (for tests and tools).
  QPointF toWidget(const QPointF& image_px) const;
  QPointF toImage(const QPointF& widget_pos) const;

  QSize sizeHint() const override { return {800, 600}; }

 signals:
  void placeRequested(int keypoint, QPointF pos, int visibility);
  void moveRequested(int keypoint, QPointF pos);
  void nudgeRequested(int keypoint, QPointF pos);
  void suggestionMoved(int keypoint, QPointF pos);
  void suggestionAcceptRequested(int keypoint);
  void handMoveRequested(QPointF delta);
  void pointClicked(int keypoint);
  void widthMeasured(QPointF a, QPointF b);
  void measureCancelled();
  void contextMenuRequested(int keypoint, QPoint global_pos);
  void nothingToPlace();
  void viewChanged();
  void cursorMoved(QPointF image_px, bool over_image);

 protected:
  void paintEvent(QPaintEvent* event) override;
  void resizeEvent(QResizeEvent* event) override;
  void mousePressEvent(QMouseEvent* event) override;
  void mouseMoveEvent(QMouseEvent* event) override;
  void mouseReleaseEvent(QMouseEvent* event) override;
  void mouseDoubleClickEvent(QMouseEvent* event) override;
  void wheelEvent(QWheelEvent* event) override;
  void keyPressEvent(QKeyEvent* event) override;
  void leaveEvent(QEvent* event) override;
  void contextMenuEvent(QContextMenuEvent* event) override;

 private:
  struct Private;
  std::unique_ptr<Private> d;
};

}  // namespace fj::ui::labelling
