// The operator's camera view with switchable detection layers, zoom and pan.
#pragma once

#include <QImage>
#include <QWidget>

#include "detector/detection_result.h"
#include "detector/overlay.h"

namespace fj::ui {

// The detector's overlay layers (as the CLI draws them) and the working area, which only the
// live view knows.
struct Layers : core::OverlayLayers {
  bool working_area = true;
};

class LiveView : public QWidget {
  Q_OBJECT
 public:
  explicit LiveView(QWidget* parent = nullptr);

  void setFrame(const QImage& image, const core::DetectionResult& result);
  void setLayers(const Layers& layers);
  const Layers& layers() const { return layers_; }
  void setWorkingArea(const QRectF& area_px);  // image px; empty: none
  void setMessage(const QString& message);     // shown over the view (e.g. a camera failure)
  const QImage& image() const { return image_; }
  const core::DetectionResult& result() const { return result_; }

  double zoom() const { return zoom_; }
  // Maps between widget and image px with the current zoom and pan.
  QPointF toImage(QPointF widget) const;
  QPointF toWidget(QPointF image) const;

 public slots:
  void zoomIn();
  void zoomOut();
  void zoomToFit();
  void zoomOneToOne();

 protected:
  void paintEvent(QPaintEvent*) override;
  void wheelEvent(QWheelEvent*) override;
  void mousePressEvent(QMouseEvent*) override;
  void mouseMoveEvent(QMouseEvent*) override;
  void mouseReleaseEvent(QMouseEvent*) override;
  void mouseDoubleClickEvent(QMouseEvent*) override;
  void resizeEvent(QResizeEvent*) override;

 private:
  void zoomAt(double factor, QPointF widget_pos);
  void paintLayers(QPainter& p) const;

  QImage image_;
  core::DetectionResult result_;
  Layers layers_;
  QRectF working_area_;
  QString message_;
  bool fit_ = true;    // follow the widget size until the user zooms
  double zoom_ = 1.0;  // widget px per image px
  QPointF offset_;     // widget position of image px (-0.5, -0.5)
  QPoint drag_from_;
  bool dragging_ = false;
};

// Human sentence for a detector reason (translated).
QString reasonText(core::Reason reason);

}  // namespace fj::ui
