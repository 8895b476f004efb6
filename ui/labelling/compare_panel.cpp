#include "labelling/compare_panel.h"

#include <QComboBox>
#include <QFileInfo>
#include <QGroupBox>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QLabel>
#include <QPushButton>
#include <QTableWidget>
#include <QVBoxLayout>
#include <cmath>

#include "labelling/skeleton_template.h"

namespace fj::ui::labelling {
namespace {

QColor errorColour(double fw) {
  if (!std::isfinite(fw)) return {};
  if (fw < 0.25) return QColor(0x2e, 0x7d, 0x32);
  if (fw < 0.5) return QColor(0xb2, 0x6a, 0x00);
  return QColor(0xc6, 0x28, 0x28);
}

QTableWidgetItem* cell(const QString& text, Qt::Alignment align = Qt::AlignRight) {
  auto* item = new QTableWidgetItem(text);
  item->setTextAlignment(align | Qt::AlignVCenter);
  item->setFlags(Qt::ItemIsEnabled | Qt::ItemIsSelectable);
  return item;
}

QString num(double v, int decimals) {
  return std::isfinite(v) ? QString::number(v, 'f', decimals) : QStringLiteral("–");
}

QTableWidget* makeTable(const QStringList& headers, QWidget* parent) {
  auto* t = new QTableWidget(0, static_cast<int>(headers.size()), parent);
  t->setHorizontalHeaderLabels(headers);
  t->verticalHeader()->setVisible(false);
  t->verticalHeader()->setDefaultSectionSize(t->fontMetrics().height() + 6);
  t->horizontalHeader()->setSectionResizeMode(QHeaderView::ResizeToContents);
  t->horizontalHeader()->setStretchLastSection(true);
  t->setSelectionBehavior(QAbstractItemView::SelectRows);
  t->setSelectionMode(QAbstractItemView::SingleSelection);
  t->setEditTriggers(QAbstractItemView::NoEditTriggers);
  t->setFocusPolicy(Qt::ClickFocus);
  t->setAlternatingRowColors(true);
  return t;
}

}  // namespace

ComparePanel::ComparePanel(QWidget* parent) : QWidget(parent) {
  source_ = new QComboBox(this);
  source_->addItem(tr("Detector result"));
  source_->addItem(tr("Second labels file"));
  file_ = new QLabel(this);
  file_->setWordWrap(true);
  choose_ = new QPushButton(tr("Choose File…"), this);
  status_ = new QLabel(this);
  status_->setWordWrap(true);
  image_table_ = makeTable({tr("Point"), tr("Error px"), tr("Error FW")}, this);
  report_title_ = new QLabel(this);
  report_title_->setWordWrap(true);
  report_table_ = makeTable(
      {tr("Point"), tr("n"), tr("Mean px"), tr("Max px"), tr("Mean FW"), tr("Max FW")}, this);
  compute_ = new QPushButton(tr("Compute Report"), this);
  compute_->setToolTip(
      tr("Per joint: mean and maximum disagreement over all images in both files"));
  save_ = new QPushButton(tr("Save as JSON…"), this);
  save_->setEnabled(false);

  auto* src_row = new QHBoxLayout;
  src_row->addWidget(new QLabel(tr("Compare with:"), this));
  src_row->addWidget(source_, 1);
  auto* file_row = new QHBoxLayout;
  file_row->addWidget(file_, 1);
  file_row->addWidget(choose_);

  auto* image_box = new QGroupBox(tr("This image"), this);
  auto* il = new QVBoxLayout(image_box);
  il->addWidget(status_);
  il->addWidget(image_table_, 1);

  auto* report_box = new QGroupBox(tr("Inter-annotator report (whole dataset)"), this);
  auto* rl = new QVBoxLayout(report_box);
  rl->addWidget(report_title_);
  rl->addWidget(report_table_, 1);
  auto* buttons = new QHBoxLayout;
  buttons->addWidget(compute_);
  buttons->addWidget(save_);
  buttons->addStretch(1);
  rl->addLayout(buttons);

  auto* layout = new QVBoxLayout(this);
  layout->addLayout(src_row);
  layout->addLayout(file_row);
  layout->addWidget(image_box, 3);
  layout->addWidget(report_box, 2);

  connect(source_, &QComboBox::currentIndexChanged, this, [this] {
    const bool file = source() == Source::LabelsFile;
    choose_->setVisible(file);
    file_->setVisible(file);
    compute_->setEnabled(file);
    emit sourceChanged();
  });
  connect(choose_, &QPushButton::clicked, this, &ComparePanel::chooseFileRequested);
  connect(compute_, &QPushButton::clicked, this, &ComparePanel::reportRequested);
  connect(save_, &QPushButton::clicked, this, &ComparePanel::saveReportRequested);
  connect(image_table_, &QTableWidget::cellClicked, this, [this](int row) {
    if (auto* item = image_table_->item(row, 0)) {
      const QVariant k = item->data(Qt::UserRole);
      if (k.isValid()) emit pointChosen(k.toInt());
    }
  });
  setOtherFile({});
  choose_->setVisible(false);
  file_->setVisible(false);
  compute_->setEnabled(false);
  setReport(std::nullopt, {});
}

ComparePanel::Source ComparePanel::source() const {
  return static_cast<Source>(source_->currentIndex());
}

void ComparePanel::setSource(Source source) {
  source_->setCurrentIndex(static_cast<int>(source));
}

void ComparePanel::setOtherFile(const QString& file) {
  file_->setText(file.isEmpty() ? tr("No second labels file chosen.")
                                : tr("B: %1").arg(QFileInfo(file).fileName()));
  file_->setToolTip(file);
}

void ComparePanel::setImageComparison(const std::optional<core::ImageComparison>& c,
                                      const QString& status) {
  status_->setText(status);
  image_table_->setRowCount(0);
  if (!c) return;
  int row = 0;
  for (int k = 0; k < core::kHandKeypointCount; ++k) {
    const auto& p = c->points[k];
    if (!p.in_a && !p.in_b) continue;
    image_table_->insertRow(row);
    auto* name = cell(pointDisplayName(k), Qt::AlignLeft);
    name->setData(Qt::UserRole, k);
    image_table_->setItem(row, 0, name);
    if (p.compared()) {
      image_table_->setItem(row, 1, cell(num(p.error_px, 1)));
      auto* fw = cell(num(p.error_fw, 2));
      fw->setForeground(errorColour(p.error_fw));
      image_table_->setItem(row, 2, fw);
    } else {
      image_table_->setItem(row, 1, cell(p.in_a ? tr("only here") : tr("only in B")));
      image_table_->setItem(row, 2, cell(QString()));
    }
    ++row;
  }
  if (c->comparedCount() > 0) {
    double sum_fw = 0;
    int n_fw = 0;
    for (const auto& p : c->points)
      if (p.compared() && std::isfinite(p.error_fw)) sum_fw += p.error_fw, ++n_fw;
    image_table_->insertRow(row);
    auto* name = cell(tr("mean"), Qt::AlignLeft);
    QFont f = name->font();
    f.setBold(true);
    name->setFont(f);
    image_table_->setItem(row, 0, name);
    auto* px = cell(num(c->meanErrorPx(), 1));
    px->setFont(f);
    image_table_->setItem(row, 1, px);
    const double mean_fw = n_fw ? sum_fw / n_fw : std::nan("");
    auto* fw = cell(num(mean_fw, 2));
    fw->setFont(f);
    fw->setForeground(errorColour(mean_fw));
    image_table_->setItem(row, 2, fw);
  }
}

void ComparePanel::setReport(const std::optional<core::LabelComparison>& report,
                             const QString& title) {
  report_table_->setRowCount(0);
  save_->setEnabled(report.has_value());
  if (!report) {
    report_title_->setText(tr("Choose a second labels file and compute the report."));
    return;
  }
  report_title_->setText(title);
  auto add = [&](const QString& name, const core::JointSummary& s, bool bold) {
    const int row = report_table_->rowCount();
    report_table_->insertRow(row);
    QList<QTableWidgetItem*> items = {cell(name, Qt::AlignLeft),
                                      cell(QString::number(s.n)),
                                      cell(s.n ? num(s.mean_px, 1) : QStringLiteral("–")),
                                      cell(s.n ? num(s.max_px, 1) : QStringLiteral("–")),
                                      cell(s.n_fw ? num(s.mean_fw, 3) : QStringLiteral("–")),
                                      cell(s.n_fw ? num(s.max_fw, 3) : QStringLiteral("–"))};
    if (s.n_fw) {
      items[4]->setForeground(errorColour(s.mean_fw));
      items[5]->setForeground(errorColour(s.max_fw));
    }
    for (int c = 0; c < items.size(); ++c) {
      if (bold) {
        QFont f = items[c]->font();
        f.setBold(true);
        items[c]->setFont(f);
      }
      report_table_->setItem(row, c, items[c]);
    }
  };
  for (int k = 0; k < core::kHandKeypointCount; ++k)  // joints compared on at least one image
    if (report->joints[k].n > 0) add(pointDisplayName(k), report->joints[k], false);
  add(tr("all"), report->overall, true);
}

}  // namespace fj::ui::labelling
