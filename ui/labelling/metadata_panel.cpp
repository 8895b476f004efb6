#include "labelling/metadata_panel.h"

#include <QCheckBox>
#include <QComboBox>
#include <QFormLayout>
#include <QHBoxLayout>
#include <QKeyEvent>
#include <QLabel>
#include <QLineEdit>
#include <QPlainTextEdit>
#include <QPushButton>
#include <QTimer>
#include <QVBoxLayout>

namespace fj::ui::labelling {

MetadataPanel::MetadataPanel(QWidget* parent) : QWidget(parent) {
  info_ = new QLabel(this);
  info_->setWordWrap(true);
  info_->setTextInteractionFlags(Qt::TextSelectableByMouse);
  subject_ = new QLineEdit(this);
  subject_->setPlaceholderText(tr("e.g. P017"));
  subject_->setToolTip(tr("The subject's code (pseudonymous): never a name"));
  hand_ = new QComboBox(this);
  hand_->addItem(tr("not set"), QString());
  hand_->addItem(tr("left"), QStringLiteral("left"));
  hand_->addItem(tr("right"), QStringLiteral("right"));
  table_ = new QComboBox(this);
  table_->setEditable(true);
  table_->addItems({QString(), QStringLiteral("white"), QStringLiteral("dark"),
                    QStringLiteral("light"), QStringLiteral("grey")});
  table_->setToolTip(tr("The table's colour as written in the labels file"));
  background_ = new QLineEdit(this);
  background_->setPlaceholderText(tr("none: the table is estimated from the image"));
  background_->setToolTip(
      tr("The empty-table frame of this session, relative to the images folder or the labels "
         "file's folder; the detector uses it for pre-filling"));
  browse_ = new QPushButton(tr("Choose…"), this);
  notes_ = new QPlainTextEdit(this);
  notes_->setPlaceholderText(tr("Anything the next reader should know (ring, bandage, blur…)"));
  notes_->setTabChangesFocus(true);
  notes_->setMaximumHeight(90);
  flagged_ = new QCheckBox(tr("Flagged for review"), this);
  width_ = new QLabel(this);
  measure_ = new QPushButton(tr("Measure (W)"), this);
  measure_->setToolTip(tr("Click both edges of the middle finger across its PIP joint"));
  clear_width_ = new QPushButton(tr("Clear"), this);
  copy_previous_ = new QPushButton(tr("Same as Previous Image"), this);
  copy_previous_->setToolTip(
      tr("Copy subject, hand, table and background from the image before this one"));
  notes_timer_ = new QTimer(this);
  notes_timer_->setSingleShot(true);
  notes_timer_->setInterval(800);

  auto* bg_row = new QHBoxLayout;
  bg_row->setContentsMargins(0, 0, 0, 0);
  bg_row->addWidget(background_, 1);
  bg_row->addWidget(browse_);
  auto* width_row = new QHBoxLayout;
  width_row->setContentsMargins(0, 0, 0, 0);
  width_row->addWidget(width_, 1);
  width_row->addWidget(measure_);
  width_row->addWidget(clear_width_);

  auto* form = new QFormLayout;
  form->setFieldGrowthPolicy(QFormLayout::AllNonFixedFieldsGrow);
  form->addRow(tr("Subject code:"), subject_);
  form->addRow(tr("Hand:"), hand_);
  form->addRow(tr("Table colour:"), table_);
  form->addRow(tr("Background frame:"), bg_row);
  form->addRow(tr("Finger width:"), width_row);
  form->addRow(tr("Notes:"), notes_);
  form->addRow(QString(), flagged_);

  auto* layout = new QVBoxLayout(this);
  layout->addWidget(info_);
  layout->addLayout(form);
  layout->addWidget(copy_previous_, 0, Qt::AlignLeft);
  layout->addStretch(1);

  for (QWidget* w : std::initializer_list<QWidget*>{subject_, hand_, table_, background_, notes_})
    w->installEventFilter(this);
  table_->lineEdit()->installEventFilter(this);

  connect(subject_, &QLineEdit::editingFinished, this, [this] {
    if (!updating_) emit subjectEdited(subject_->text().trimmed());
  });
  connect(hand_, &QComboBox::activated, this, [this] {
    if (!updating_) emit handEdited(hand_->currentData().toString());
  });
  connect(table_->lineEdit(), &QLineEdit::editingFinished, this, [this] {
    if (!updating_) emit tableEdited(table_->currentText().trimmed());
  });
  connect(table_, &QComboBox::activated, this, [this] {
    if (!updating_) emit tableEdited(table_->currentText().trimmed());
  });
  connect(background_, &QLineEdit::editingFinished, this, [this] {
    if (!updating_) emit backgroundEdited(background_->text().trimmed());
  });
  connect(notes_, &QPlainTextEdit::textChanged, this, [this] {
    if (!updating_) notes_timer_->start();
  });
  connect(notes_timer_, &QTimer::timeout, this, &MetadataPanel::commitPending);
  connect(flagged_, &QCheckBox::clicked, this, [this](bool on) {
    if (!updating_) emit flaggedEdited(on);
  });
  connect(browse_, &QPushButton::clicked, this, &MetadataPanel::browseBackgroundRequested);
  connect(measure_, &QPushButton::clicked, this, &MetadataPanel::measureWidthRequested);
  connect(clear_width_, &QPushButton::clicked, this, &MetadataPanel::clearWidthRequested);
  connect(copy_previous_, &QPushButton::clicked, this, &MetadataPanel::copyFromPreviousRequested);
}

void MetadataPanel::commitPending() {
  notes_timer_->stop();
  const QString text = notes_->toPlainText();
  if (text != shown_notes_) {
    shown_notes_ = text;
    emit notesEdited(text);
  }
}

void MetadataPanel::setLabels(const core::ImageLabels& labels, const QString& info, bool editable) {
  updating_ = true;
  notes_timer_->stop();
  info_->setText(info);
  auto str = [](const std::optional<std::string>& s) {
    return s ? QString::fromStdString(*s) : QString();
  };
  if (!subject_->hasFocus() || subject_->text() != str(labels.subject_id))
    subject_->setText(str(labels.subject_id));
  hand_->setCurrentIndex(std::max(0, hand_->findData(str(labels.hand))));
  table_->setEditText(str(labels.table));
  background_->setText(str(labels.background));
  const QString notes = str(labels.notes);
  if (notes_->toPlainText() != notes) notes_->setPlainText(notes);
  shown_notes_ = notes;
  flagged_->setChecked(labels.flagged);
  width_->setText(labels.finger_width_px ? tr("%1 px").arg(*labels.finger_width_px, 0, 'f', 1)
                                         : tr("not measured"));
  clear_width_->setEnabled(editable && labels.finger_width_px.has_value());
  for (QWidget* w : std::initializer_list<QWidget*>{subject_, hand_, table_, background_, browse_,
                                                    notes_, flagged_, measure_, copy_previous_})
    w->setEnabled(editable);
  updating_ = false;
}

bool MetadataPanel::eventFilter(QObject* watched, QEvent* event) {
  if (event->type() == QEvent::ShortcutOverride) {
    // Plain keys type into the field; Ctrl/Alt shortcuts (undo, save, ...) still work.
    auto* ke = static_cast<QKeyEvent*>(event);
    const auto mods = ke->modifiers() & (Qt::ControlModifier | Qt::AltModifier | Qt::MetaModifier);
    if (!mods && ke->key() != Qt::Key_Escape && ke->key() != Qt::Key_PageUp &&
        ke->key() != Qt::Key_PageDown && !(ke->key() >= Qt::Key_F1 && ke->key() <= Qt::Key_F12)) {
      event->accept();
      return true;
    }
  }
  if (event->type() == QEvent::KeyPress &&
      static_cast<QKeyEvent*>(event)->key() == Qt::Key_Escape) {
    if (watched == notes_) commitPending();
    emit editingDone();
    return true;
  }
  if (event->type() == QEvent::FocusOut && watched == notes_) commitPending();
  return QWidget::eventFilter(watched, event);
}

}  // namespace fj::ui::labelling
