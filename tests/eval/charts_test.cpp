// The Qt Charts figures, rendered under the offscreen platform (no display, no OpenGL).
#include "charts/eval_charts.h"

#include <gtest/gtest.h>

#include <QImage>
#include <QtGlobal>

#include "constructed.h"
#include "test_util.h"

namespace fj::ui {
namespace {

class ChartsTest : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    qputenv("QT_QPA_PLATFORM", "offscreen");
    ensureChartApplication();
  }
};

struct PixelCounts {
  int non_white = 0;
  int near_colour = 0;
};

PixelCounts count(const QImage& img, QColor colour) {
  PixelCounts c;
  for (int y = 0; y < img.height(); ++y)
    for (int x = 0; x < img.width(); ++x) {
      const QColor p = img.pixelColor(x, y);
      if (p.red() < 245 || p.green() < 245 || p.blue() < 245) ++c.non_white;
      if (std::abs(p.red() - colour.red()) < 30 && std::abs(p.green() - colour.green()) < 30 &&
          std::abs(p.blue() - colour.blue()) < 30)
        ++c.near_colour;
    }
  return c;
}

TEST_F(ChartsTest, CumulativeChartIsDrawn) {
  CumulativeChartSpec s;
  s.title = "test";
  s.x_label = "error (px)";
  s.thresholds = {30};
  s.threshold_labels = {"30 px"};
  std::vector<QPointF> pts;
  for (int i = 0; i <= 60; ++i) pts.emplace_back(i, std::min(1.0, i / 40.0));
  s.curves = {{"d", pts, QColor(0, 114, 178)}};
  const QImage img = renderCumulativeChart(s, QSize(800, 500));
  ASSERT_EQ(img.size(), QSize(800, 500));
  const PixelCounts c = count(img, QColor(0, 114, 178));
  EXPECT_GT(c.non_white, 5000);   // axes, labels, grid, curve
  EXPECT_GT(c.near_colour, 300);  // the curve itself
}

TEST_F(ChartsTest, HistogramGridHasTheFailureColumn) {
  HistogramGridSpec g;
  g.title = "w per joint";
  g.x_label = "w (px)";
  g.columns = 2;
  HistogramPanel p;
  p.title = "index PIP (n = 4)";
  p.histogram = core::signedHistogram({-3, 2, 4, 45}, 30, 5);
  g.panels = {p, HistogramPanel{}};
  const QImage img = renderHistogramGrid(g, QSize(360, 270));
  EXPECT_EQ(img.width(), 720);
  const PixelCounts bars = count(img, QColor(0, 114, 178));
  const PixelCounts fail = count(img, QColor(213, 94, 0));
  EXPECT_GT(bars.near_colour, 500);
  EXPECT_GT(fail.near_colour, 200);
  // The empty cell stays white.
  bool blank = true;
  for (int y = 100; y < img.height(); y += 7)
    for (int x = 380; x < 720; x += 7)
      if (img.pixelColor(x, y) != QColor(Qt::white)) blank = false;
  EXPECT_TRUE(blank);
}

TEST_F(ChartsTest, EvaluationFiguresWritten) {
  test::TempFolder tmp;
  core::EvalRun run;
  const core::ImageLabels lab = core::truthLabels("a.png");
  run.images.push_back(core::scored("a.png", core::detection({2, 5}), &lab));
  run.images.push_back(core::scored("b.png", core::detection({-1, 40}), &lab));
  run.summary = core::summarise(run.images, {});
  const std::vector<std::string> files = writeEvaluationCharts(run, tmp.path());
  ASSERT_EQ(files.size(), 7u);
  for (const std::string& f : files) {
    QImage img;
    ASSERT_TRUE(img.load(QString::fromStdString((tmp / f).string()))) << f;
    EXPECT_GT(img.width(), 500) << f;
    // Blue: curve d or the bars; in the by-kind figure the identical curves hide under the last
    // one drawn (gaps, purple).
    const PixelCounts blue = count(img, QColor(0, 114, 178)),
                      purple = count(img, QColor(204, 121, 167));
    EXPECT_GT(blue.non_white, 5000) << f;
    EXPECT_GT(blue.near_colour + purple.near_colour, 200) << f;
  }
}

TEST_F(ChartsTest, NoDetectionsStillGivesFigures) {
  test::TempFolder tmp;
  core::EvalRun run;
  run.summary = core::summarise(run.images, {});
  EXPECT_EQ(writeEvaluationCharts(run, tmp.path()).size(), 7u);
}

}  // namespace
}  // namespace fj::ui
