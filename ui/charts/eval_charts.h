// The evaluation's figures, drawn with Qt Charts and rendered with QPainter into images (no
// window, no OpenGL: works under the offscreen platform). In the style of Iversen et al.'s
// figures 8 (cumulative error distribution of d, w and h) and 9/10 (w and h histograms per joint
// with a failure column). Used by `fingerjoint-cli eval` and later by the GUI's evaluation view.
#pragma once

#include <QColor>
#include <QImage>
#include <QPointF>
#include <QSize>
#include <QString>
#include <filesystem>
#include <string>
#include <vector>

#include "eval/metrics.h"
#include "eval/runner.h"

namespace fj::ui {

// Makes sure a QApplication exists, as Qt Charts needs one. When there is none, one is created
// (and kept until the process ends); before that, the offscreen platform is selected if
// QT_QPA_PLATFORM is unset and neither DISPLAY nor WAYLAND_DISPLAY is set. Throws
// std::runtime_error when only a non-GUI QCoreApplication exists.
void ensureChartApplication();

struct Curve {
  QString name;
  std::vector<QPointF> points;  // x in the chart's unit, y as a share 0..1
  QColor colour;
  Qt::PenStyle style = Qt::SolidLine;
};

struct CumulativeChartSpec {
  QString title;
  QString x_label;  // with its unit, e.g. "error (px)"
  double x_max = 60.0;
  double x_tick = 10.0;
  std::vector<double> thresholds;  // vertical markers, e.g. {30} (the paper's failure limit)
  std::vector<QString> threshold_labels;
  std::vector<Curve> curves;
};
// y: share of points (%), 0..100.
QImage renderCumulativeChart(const CumulativeChartSpec& spec, QSize size = {1100, 700});

struct HistogramPanel {
  QString title;  // e.g. "index PIP (n = 46)"; an empty title leaves the cell blank
  core::SignedHistogram histogram;
};

struct HistogramGridSpec {
  QString title;
  QString caption;           // one line under the title explaining bars and the failure column
  QString x_label;           // e.g. "w error (px)"
  double label_step = 10.0;  // x labels every this many units
  int columns = 5;
  std::vector<HistogramPanel> panels;  // row-major
};
// One small chart per panel, all with the same y range (share of the joint's points, %); the
// failure column (|e| > limit) is drawn apart, in red, labelled "fail".
QImage renderHistogramGrid(const HistogramGridSpec& spec, QSize panel_size = {360, 270});

struct NamedChart {
  std::string file_name;  // e.g. "cumulative_fw.png"
  QImage image;
};
// The figures of an evaluation (the same the CLI writes and the GUI's evaluation view shows).
std::vector<NamedChart> renderEvaluationCharts(const core::EvalRun& run);

// Renders the figures of an evaluation into `dir` as PNG (written atomically) and returns their
// file names: cumulative_px.png, cumulative_fw.png, cumulative_by_kind_fw.png, hist_w_px.png,
// hist_h_px.png, hist_w_fw.png, hist_h_fw.png. Uses the accepted frames' detected points. Calls
// ensureChartApplication(). Throws core::Error(WriteFailed) naming the file.
std::vector<std::string> writeEvaluationCharts(const core::EvalRun& run,
                                               const std::filesystem::path& dir);

// Writes a QImage as PNG atomically. Throws core::Error(WriteFailed).
void savePng(const QImage& image, const std::filesystem::path& path);

}  // namespace fj::ui
