// Per-image metadata: subject code, hand side, table colour, background frame, notes, flag, and
// the finger width. Edits are reported as signals (the widget makes them undoable); while a field
// has the focus, plain keys type into it instead of triggering the labelling shortcuts.
#pragma once

#include <QWidget>

#include "io/coco.h"

class QCheckBox;
class QComboBox;
class QLabel;
class QLineEdit;
class QPlainTextEdit;
class QPushButton;
class QTimer;

namespace fj::ui::labelling {

class MetadataPanel : public QWidget {
  Q_OBJECT

 public:
  explicit MetadataPanel(QWidget* parent = nullptr);

  // Shows an image's fields (no signals are emitted). `info`: file, size.
  void setLabels(const core::ImageLabels& labels, const QString& info, bool editable);
  // Sends a pending notes edit now (before the image changes).
  void commitPending();

 signals:
  void subjectEdited(const QString& text);
  void handEdited(const QString& hand);  // "", "left" or "right"
  void tableEdited(const QString& text);
  void backgroundEdited(const QString& text);
  void notesEdited(const QString& text);
  void flaggedEdited(bool flagged);
  void measureWidthRequested();
  void clearWidthRequested();
  void browseBackgroundRequested();
  void copyFromPreviousRequested();
  void editingDone();  // Escape in a field: the keys go back to the canvas

 protected:
  bool eventFilter(QObject* watched, QEvent* event) override;

 private:
  QLabel* info_;
  QLineEdit* subject_;
  QComboBox* hand_;
  QComboBox* table_;
  QLineEdit* background_;
  QPushButton* browse_;
  QPlainTextEdit* notes_;
  QCheckBox* flagged_;
  QLabel* width_;
  QPushButton* measure_;
  QPushButton* clear_width_;
  QPushButton* copy_previous_;
  QTimer* notes_timer_;
  bool updating_ = false;
  QString shown_notes_;
};

}  // namespace fj::ui::labelling
