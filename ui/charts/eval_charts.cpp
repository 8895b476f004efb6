#include "charts/eval_charts.h"

#include <QApplication>
#include <QBuffer>
#include <QFont>
#include <QGraphicsScene>
#include <QPainter>
#include <QtCharts/QAreaSeries>
#include <QtCharts/QCategoryAxis>
#include <QtCharts/QChart>
#include <QtCharts/QLegend>
#include <QtCharts/QLineSeries>
#include <QtCharts/QValueAxis>
#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "detector/atomic_file.h"
#include "detector/errors.h"

namespace fj::ui {
namespace {

// Okabe & Ito's palette, as in the overlays.
const QColor kBlue(0, 114, 178);
const QColor kOrange(230, 159, 0);
const QColor kGreen(0, 158, 115);
const QColor kVermillion(213, 94, 0);
const QColor kPurple(204, 121, 167);
const QColor kSky(86, 180, 233);
const QColor kGrey(90, 90, 90);

QFont font(int point_size, bool bold = false) {
  QFont f(QStringLiteral("DejaVu Sans"));
  f.setPointSize(point_size);
  f.setBold(bold);
  return f;
}

void styleAxis(QAbstractAxis* axis, const QString& title) {
  axis->setTitleText(title);
  axis->setTitleFont(font(11));
  axis->setLabelsFont(font(10));
  axis->setLabelsColor(Qt::black);
  axis->setGridLineColor(QColor(220, 220, 220));
  axis->setLinePenColor(Qt::black);
}

QChart* newChart(const QString& title, int title_points) {
  auto* chart = new QChart();
  chart->setAnimationOptions(QChart::NoAnimation);
  chart->setBackgroundRoundness(0);
  chart->setBackgroundBrush(Qt::white);
  chart->setTitle(title);
  chart->setTitleFont(font(title_points, true));
  chart->setTitleBrush(Qt::black);
  chart->setMargins(QMargins(6, 6, 10, 6));
  return chart;
}

// Lays out and paints `chart` (taking ownership) into `painter` at `target`.
void paintChart(QChart* chart, QPainter& painter, const QRectF& target) {
  QGraphicsScene scene;
  scene.addItem(chart);  // the scene owns and deletes the chart
  chart->setGeometry(QRectF(QPointF(0, 0), target.size()));
  scene.setSceneRect(QRectF(QPointF(0, 0), target.size()));
  QApplication::processEvents();  // lets the chart finish its deferred layout
  scene.render(&painter, target, scene.sceneRect());
}

QImage blankImage(QSize size) {
  QImage img(size, QImage::Format_RGB32);
  img.fill(Qt::white);
  return img;
}

QString jointTitle(const core::PointSlot& s) {
  if (s.is_gap) {
    QString name = QString::fromUtf8(s.name.data(), static_cast<int>(s.name.size())).mid(4);
    return QStringLiteral("gap ") + name.replace('_', '-');
  }
  const auto finger = core::toString(s.finger);
  QString kind =
      QString::fromUtf8(s.kind_name.data(), static_cast<int>(s.kind_name.size())).toUpper();
  if (s.finger == core::Finger::Thumb && s.kind == core::JointKind::Pip)
    kind = QStringLiteral("IP");
  return QString::fromUtf8(finger.data(), static_cast<int>(finger.size())) + ' ' + kind;
}

std::vector<QPointF> toQ(const std::vector<cv::Point2d>& pts) {
  std::vector<QPointF> out;
  for (const auto& p : pts) out.emplace_back(p.x, p.y);
  return out;
}

struct PointErrors {
  std::vector<double> d_px, w_px, h_px, d_fw, w_fw, h_fw;
};

// Detected points of accepted labelled frames, per slot (index kPointSlotCount: all).
std::vector<PointErrors> collect(const core::EvalRun& run) {
  std::vector<PointErrors> e(core::kPointSlotCount + 1);
  for (const core::ImageEval& im : run.images) {
    if (!im.in_labels || !im.evaluated() || !im.accepted) continue;
    for (const core::ScoredPoint& p : im.points) {
      if (!p.detected) continue;
      for (PointErrors* t : {&e[p.slot], &e[core::kPointSlotCount]}) {
        t->d_px.push_back(p.error.d_px);
        t->w_px.push_back(p.error.w_px);
        t->h_px.push_back(p.error.h_px);
        t->d_fw.push_back(p.error.d_fw);
        t->w_fw.push_back(p.error.w_fw);
        t->h_fw.push_back(p.error.h_fw);
      }
    }
  }
  return e;
}

QtMessageHandler previous_handler = nullptr;

// Qt warns once that XDG_RUNTIME_DIR is unset (normal for a headless batch run); nothing to act on.
void filterMessages(QtMsgType type, const QMessageLogContext& context, const QString& message) {
  if (message.startsWith(QStringLiteral("QStandardPaths: XDG_RUNTIME_DIR not set"))) return;
  if (previous_handler) previous_handler(type, context, message);
}

}  // namespace

void ensureChartApplication() {
  if (QCoreApplication::instance()) {
    if (!qobject_cast<QApplication*>(QCoreApplication::instance()))
      throw std::runtime_error("Qt Charts needs a QApplication, but a non-GUI application exists");
    return;
  }
  if (!qEnvironmentVariableIsSet("QT_QPA_PLATFORM") && !qEnvironmentVariableIsSet("DISPLAY") &&
      !qEnvironmentVariableIsSet("WAYLAND_DISPLAY"))
    qputenv("QT_QPA_PLATFORM", "offscreen");
  static int argc = 1;
  static char arg0[] = "fingerjoint-charts";
  static char* argv[] = {arg0, nullptr};
  // Deliberately never destroyed: it must outlive every chart, up to the end of the process.
  previous_handler = qInstallMessageHandler(filterMessages);
  static QApplication* app = new QApplication(argc, argv);
  (void)app;
}

void savePng(const QImage& image, const std::filesystem::path& path) {
  QByteArray bytes;
  QBuffer buffer(&bytes);
  buffer.open(QIODevice::WriteOnly);
  if (!image.save(&buffer, "PNG"))
    throw core::Error(core::ErrorCode::WriteFailed, path.string(),
                      "cannot encode the chart as PNG");
  core::writeFileAtomically(
      path, std::string_view(bytes.constData(), static_cast<std::size_t>(bytes.size())));
}

QImage renderCumulativeChart(const CumulativeChartSpec& spec, QSize size) {
  ensureChartApplication();
  QChart* chart = newChart(spec.title, 14);
  auto* x = new QValueAxis();
  x->setRange(0, spec.x_max);
  x->setTickType(QValueAxis::TicksDynamic);
  x->setTickAnchor(0);
  x->setTickInterval(spec.x_tick);
  x->setLabelFormat(spec.x_tick < 1 ? "%.2g" : "%.0f");
  styleAxis(x, spec.x_label);
  auto* y = new QValueAxis();
  y->setRange(0, 100);
  y->setTickCount(11);
  y->setLabelFormat("%.0f");
  styleAxis(y, QStringLiteral("share of points within the error (%)"));
  chart->addAxis(x, Qt::AlignBottom);
  chart->addAxis(y, Qt::AlignLeft);
  for (const Curve& c : spec.curves) {
    auto* s = new QLineSeries();
    for (const QPointF& p : c.points) s->append(p.x(), 100.0 * p.y());
    s->setName(c.name);
    s->setPen(QPen(c.colour, 2.5, c.style));
    chart->addSeries(s);
    s->attachAxis(x);
    s->attachAxis(y);
  }
  for (std::size_t i = 0; i < spec.thresholds.size(); ++i) {
    auto* line = new QLineSeries();
    line->append(spec.thresholds[i], 0);
    line->append(spec.thresholds[i], 100);
    line->setName(i < spec.threshold_labels.size() ? spec.threshold_labels[i] : QString());
    line->setPen(QPen(i == 0 ? QColor(Qt::black) : kGrey, i == 0 ? 1.5 : 1.0,
                      i == 0 ? Qt::DashLine : Qt::DotLine));
    chart->addSeries(line);
    line->attachAxis(x);
    line->attachAxis(y);
  }
  chart->legend()->setAlignment(Qt::AlignBottom);
  chart->legend()->setFont(font(11));
  chart->legend()->setLabelColor(Qt::black);
  QImage img = blankImage(size);
  QPainter painter(&img);
  painter.setRenderHint(QPainter::Antialiasing);
  painter.setRenderHint(QPainter::TextAntialiasing);
  paintChart(chart, painter, QRectF(QPointF(0, 0), size));
  return img;
}

QImage renderHistogramGrid(const HistogramGridSpec& spec, QSize panel) {
  ensureChartApplication();
  const int columns = std::max(1, spec.columns);
  const int rows = std::max(1, static_cast<int>((spec.panels.size() + columns - 1) / columns));
  const int header = 78;
  QImage img = blankImage(QSize(columns * panel.width(), header + rows * panel.height()));
  QPainter painter(&img);
  painter.setRenderHint(QPainter::Antialiasing);
  painter.setRenderHint(QPainter::TextAntialiasing);
  painter.setPen(Qt::black);
  painter.setFont(font(15, true));
  painter.drawText(QRectF(0, 6, img.width(), 32), Qt::AlignHCenter | Qt::AlignVCenter, spec.title);
  painter.setFont(font(11));
  painter.drawText(QRectF(0, 40, img.width(), 28), Qt::AlignHCenter | Qt::AlignVCenter,
                   spec.caption);

  // One y range for all panels so that they compare.
  double top = 0.0;
  for (const auto& p : spec.panels) {
    for (double v : p.histogram.shares) top = std::max(top, v);
    top = std::max(top, p.histogram.failure);
  }
  // Percent, rounded up to a multiple of a round tick step (at most six ticks).
  top = std::max(1e-9, 100.0 * top);
  double tick = 10.0;
  for (double t : {10.0, 20.0, 25.0}) {
    tick = t;
    if (std::ceil(top / t) <= 5) break;
  }
  top = std::max(tick, std::ceil(top / tick) * tick);

  for (std::size_t i = 0; i < spec.panels.size(); ++i) {
    const HistogramPanel& p = spec.panels[i];
    if (p.title.isEmpty()) continue;
    const core::SignedHistogram& h = p.histogram;
    QChart* chart = newChart(p.title, 11);
    chart->legend()->hide();
    const double step = h.step, lim = h.limit;
    const double fail_lo = lim + 1.0 * step, fail_hi = lim + 2.0 * step;  // apart from the bins

    auto* x = new QCategoryAxis();
    x->setLabelsPosition(QCategoryAxis::AxisLabelsPositionOnValue);
    x->setStartValue(-lim);
    const double ls = spec.label_step > 0 ? spec.label_step : 2 * step;
    for (double v = -lim; v <= lim + 1e-9; v += ls) {
      const double r = std::abs(v) < 1e-9 ? 0.0 : v;
      x->append(QString::number(r, 'g', 3), r);
    }
    x->append(QStringLiteral("fail"), 0.5 * (fail_lo + fail_hi));
    x->setRange(-lim, fail_hi + 0.2 * step);
    styleAxis(x, spec.x_label);
    x->setTitleFont(font(9));
    x->setLabelsFont(font(9));
    auto* y = new QValueAxis();
    y->setRange(0, top);
    y->setTickType(QValueAxis::TicksDynamic);
    y->setTickAnchor(0);
    y->setTickInterval(tick);
    y->setLabelFormat("%.0f");
    styleAxis(y, QStringLiteral("share (%)"));
    y->setTitleFont(font(9));
    y->setLabelsFont(font(9));
    chart->addAxis(x, Qt::AlignBottom);
    chart->addAxis(y, Qt::AlignLeft);

    // The bins as one stepped area, the failure column as another.
    auto* upper = new QLineSeries();
    for (std::size_t b = 0; b < h.shares.size(); ++b) {
      const double x0 = -lim + static_cast<double>(b) * step;
      upper->append(x0, 100.0 * h.shares[b]);
      upper->append(x0 + step, 100.0 * h.shares[b]);
    }
    auto* bins = new QAreaSeries(upper);
    bins->setColor(kBlue);
    bins->setBorderColor(QColor(0, 60, 110));
    bins->setPen(QPen(QColor(0, 60, 110), 1.0));
    chart->addSeries(bins);
    bins->attachAxis(x);
    bins->attachAxis(y);
    auto* fail_line = new QLineSeries();
    fail_line->append(fail_lo, 100.0 * h.failure);
    fail_line->append(fail_hi, 100.0 * h.failure);
    auto* fail = new QAreaSeries(fail_line);
    fail->setColor(kVermillion);
    fail->setPen(QPen(QColor(140, 50, 0), 1.0));
    chart->addSeries(fail);
    fail->attachAxis(x);
    fail->attachAxis(y);
    auto* zero = new QLineSeries();
    zero->append(0, 0);
    zero->append(0, top);
    zero->setPen(QPen(kGrey, 1.0, Qt::DotLine));
    chart->addSeries(zero);
    zero->attachAxis(x);
    zero->attachAxis(y);

    const int r = static_cast<int>(i) / columns, c = static_cast<int>(i) % columns;
    paintChart(
        chart, painter,
        QRectF(c * panel.width(), header + r * panel.height(), panel.width(), panel.height()));
  }
  return img;
}

std::vector<NamedChart> renderEvaluationCharts(const core::EvalRun& run) {
  ensureChartApplication();
  const std::vector<PointErrors> e = collect(run);
  const PointErrors& all = e[core::kPointSlotCount];
  const QString n_all = QStringLiteral(" (%1 points, %2 accepted frames)")
                            .arg(all.d_px.size())
                            .arg(run.summary.accepted);
  std::vector<NamedChart> charts;
  auto save = [&](const QImage& img, const std::string& name) { charts.push_back({name, img}); };

  {  // Figure 8: cumulative distributions of d, |w|, |h|.
    CumulativeChartSpec s;
    s.title = QStringLiteral("Cumulative error distribution") + n_all;
    s.x_label = QStringLiteral("error (px)");
    s.x_max = 60;
    s.x_tick = 5;
    s.thresholds = {30};
    s.threshold_labels = {QStringLiteral("30 px (paper's failure limit)")};
    s.curves = {
        {QStringLiteral("d (distance)"), toQ(core::cumulativeCurve(all.d_px, 60, 0.25)), kBlue},
        {QStringLiteral("|w| (along the finger)"), toQ(core::cumulativeCurve(all.w_px, 60, 0.25)),
         kOrange},
        {QStringLiteral("|h| (across the finger)"), toQ(core::cumulativeCurve(all.h_px, 60, 0.25)),
         kGreen}};
    save(renderCumulativeChart(s), "cumulative_px.png");
    s.x_label = QStringLiteral("error (finger widths, FW)");
    s.x_max = 1.0;
    s.x_tick = 0.1;
    s.thresholds = {0.5, 0.25};
    s.threshold_labels = {QStringLiteral("0.5 FW (failure)"), QStringLiteral("0.25 FW")};
    s.curves = {
        {QStringLiteral("d (distance)"), toQ(core::cumulativeCurve(all.d_fw, 1.0, 0.005)), kBlue},
        {QStringLiteral("|w| (along the finger)"), toQ(core::cumulativeCurve(all.w_fw, 1.0, 0.005)),
         kOrange},
        {QStringLiteral("|h| (across the finger)"),
         toQ(core::cumulativeCurve(all.h_fw, 1.0, 0.005)), kGreen}};
    save(renderCumulativeChart(s), "cumulative_fw.png");
  }
  {  // d per kind of point.
    CumulativeChartSpec s;
    s.title = QStringLiteral("Cumulative distance error d by kind of point");
    s.x_label = QStringLiteral("d (finger widths, FW)");
    s.x_max = 1.0;
    s.x_tick = 0.1;
    s.thresholds = {0.5, 0.25};
    s.threshold_labels = {QStringLiteral("0.5 FW (failure)"), QStringLiteral("0.25 FW")};
    const std::vector<std::pair<std::string_view, QColor>> kinds = {
        {"mcp", kBlue}, {"pip", kOrange}, {"dip", kSky}, {"tip", kGreen}, {"gap", kPurple}};
    for (const auto& [kind, colour] : kinds) {
      std::vector<double> v;
      for (int slot = 0; slot < core::kPointSlotCount; ++slot)
        if (core::pointSlots()[slot].kind_name == kind)
          v.insert(v.end(), e[slot].d_fw.begin(), e[slot].d_fw.end());
      if (v.empty()) continue;
      QString label = QString::fromUtf8(kind.data(), static_cast<int>(kind.size())).toUpper();
      if (kind == "pip") label = QStringLiteral("PIP and thumb IP");
      if (kind == "tip") label = QStringLiteral("tips");
      if (kind == "gap") label = QStringLiteral("gaps");
      s.curves.push_back({label + QStringLiteral(" (n = %1)").arg(v.size()),
                          toQ(core::cumulativeCurve(v, 1.0, 0.005)), colour});
    }
    save(renderCumulativeChart(s), "cumulative_by_kind_fw.png");
  }

  // Figures 9 and 10: w and h histograms per joint, rows MCP, PIP, DIP, tip, gaps.
  struct Variant {
    const char* file;
    bool w;
    bool fw;
  };
  for (const Variant& v :
       {Variant{"hist_w_px.png", true, false}, Variant{"hist_h_px.png", false, false},
        Variant{"hist_w_fw.png", true, true}, Variant{"hist_h_fw.png", false, true}}) {
    HistogramGridSpec g;
    const QString what = v.w ? QStringLiteral("w (along the finger, + towards the tip)")
                             : QStringLiteral("h (across the finger)");
    g.title = QStringLiteral("Error ") + what + QStringLiteral(" per joint");
    const double limit = v.fw ? 0.5 : 30.0, step = v.fw ? 0.1 : 5.0;
    g.label_step = v.fw ? 0.25 : 10.0;
    g.caption = v.fw ? QStringLiteral(
                           "Share of the joint's detected points per 0.1 FW bin; red: |error| > "
                           "0.5 FW (failure)")
                     : QStringLiteral(
                           "Share of the joint's detected points per 5 px bin; red: |error| > 30 "
                           "px (failure)");
    g.x_label = (v.w ? QStringLiteral("w") : QStringLiteral("h")) +
                (v.fw ? QStringLiteral(" (FW)") : QStringLiteral(" (px)"));
    g.columns = 5;
    for (std::string_view kind : core::pointKinds()) {
      std::vector<HistogramPanel> row;
      bool any = false;
      for (int slot = 0; slot < core::kPointSlotCount; ++slot) {
        const core::PointSlot& s = core::pointSlots()[slot];
        if (s.kind_name != kind) continue;
        const std::vector<double>& values =
            v.w ? (v.fw ? e[slot].w_fw : e[slot].w_px) : (v.fw ? e[slot].h_fw : e[slot].h_px);
        HistogramPanel p;
        p.histogram = core::signedHistogram(values, limit, step);
        p.title = jointTitle(s) + QStringLiteral(" (n = %1)").arg(p.histogram.n);
        any = any || p.histogram.n > 0;
        row.push_back(p);
      }
      if (!any) continue;
      // Long fingers have no thumb DIP: keep the finger columns aligned.
      if (kind == "dip") row.insert(row.begin(), HistogramPanel{});
      while (static_cast<int>(row.size()) < g.columns) row.push_back(HistogramPanel{});
      g.panels.insert(g.panels.end(), row.begin(), row.end());
    }
    if (g.panels.empty()) {
      HistogramPanel p;
      p.title = QStringLiteral("no detected points");
      p.histogram = core::signedHistogram({}, limit, step);
      g.panels.push_back(p);
      g.columns = 1;
    }
    save(renderHistogramGrid(g), v.file);
  }
  return charts;
}

std::vector<std::string> writeEvaluationCharts(const core::EvalRun& run,
                                               const std::filesystem::path& dir) {
  std::vector<std::string> files;
  for (const NamedChart& c : renderEvaluationCharts(run)) {
    savePng(c.image, dir / c.file_name);
    files.push_back(c.file_name);
  }
  return files;
}

}  // namespace fj::ui
