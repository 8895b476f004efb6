#include "labelling/labelling_prompts.h"

#include <QCoreApplication>
#include <QFileDialog>
#include <QMessageBox>
#include <QPushButton>

namespace fj::ui {

namespace {
QString tr(const char* text) {
  return QCoreApplication::translate("fj::ui::LabellingPrompts", text);
}
}  // namespace

LabellingPrompts::~LabellingPrompts() = default;

void LabellingPrompts::error(QWidget* parent, const QString& title, const QString& text) {
  QMessageBox::warning(parent, title, text);
}

LabellingPrompts::Choice LabellingPrompts::askOverwrite(QWidget* parent, const QString& title,
                                                        const QString& text) {
  QMessageBox box(QMessageBox::Question, title, text, QMessageBox::NoButton, parent);
  QPushButton* overwrite = box.addButton(tr("Save Into It"), QMessageBox::AcceptRole);
  QPushButton* elsewhere = box.addButton(tr("Save As New File…"), QMessageBox::ActionRole);
  box.addButton(QMessageBox::Cancel);
  box.setDefaultButton(elsewhere);
  box.exec();
  if (box.clickedButton() == overwrite) return Choice::Proceed;
  if (box.clickedButton() == elsewhere) return Choice::SaveElsewhere;
  return Choice::Cancel;
}

LabellingPrompts::Choice LabellingPrompts::askUnsaved(QWidget* parent, const QString& text) {
  QMessageBox box(QMessageBox::Warning, tr("Unsaved Labels"), text, QMessageBox::NoButton, parent);
  QPushButton* save = box.addButton(tr("Save As…"), QMessageBox::AcceptRole);
  QPushButton* discard = box.addButton(tr("Discard Changes"), QMessageBox::DestructiveRole);
  box.addButton(QMessageBox::Cancel);
  box.setDefaultButton(save);
  box.exec();
  if (box.clickedButton() == save) return Choice::SaveElsewhere;
  if (box.clickedButton() == discard) return Choice::Proceed;
  return Choice::Cancel;
}

bool LabellingPrompts::confirm(QWidget* parent, const QString& title, const QString& text) {
  return QMessageBox::question(parent, title, text) == QMessageBox::Yes;
}

QString LabellingPrompts::saveFile(QWidget* parent, const QString& title, const QString& suggested,
                                   const QString& filter) {
  return QFileDialog::getSaveFileName(parent, title, suggested, filter);
}

QString LabellingPrompts::openFile(QWidget* parent, const QString& title, const QString& dir,
                                   const QString& filter) {
  return QFileDialog::getOpenFileName(parent, title, dir, filter);
}

QString LabellingPrompts::folder(QWidget* parent, const QString& title, const QString& dir) {
  return QFileDialog::getExistingDirectory(parent, title, dir);
}

}  // namespace fj::ui
