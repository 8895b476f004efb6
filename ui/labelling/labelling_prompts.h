// Every question the labelling tool asks the user, behind one interface: the default shows Qt
// dialogs; tests (or an application with its own dialogs) install another. Nothing in the tool
// opens a dialog except through this class, so no test can hang on a modal box.
#pragma once

#include <QString>
#include <QStringList>

class QWidget;

namespace fj::ui {

class LabellingPrompts {
 public:
  virtual ~LabellingPrompts();

  enum class Choice { Proceed, SaveElsewhere, Cancel };

  // A problem the user must read (a refused labels file, a failed write).
  virtual void error(QWidget* parent, const QString& title, const QString& text);
  // Saving into a labels file another tool wrote, or one that changed on disk since it was read:
  // Proceed overwrites it (a backup is kept), SaveElsewhere asks for a new file.
  virtual Choice askOverwrite(QWidget* parent, const QString& title, const QString& text);
  // Closing or opening another dataset while changes are not on disk: Proceed discards them,
  // SaveElsewhere saves them to a new file first.
  virtual Choice askUnsaved(QWidget* parent, const QString& text);
  // Yes / no (import that replaces labels, ...).
  virtual bool confirm(QWidget* parent, const QString& title, const QString& text);
  // File and folder choosers; an empty string when cancelled. `filter` as for QFileDialog.
  virtual QString saveFile(QWidget* parent, const QString& title, const QString& suggested,
                           const QString& filter);
  virtual QString openFile(QWidget* parent, const QString& title, const QString& dir,
                           const QString& filter);
  virtual QString folder(QWidget* parent, const QString& title, const QString& dir);
};

}  // namespace fj::ui
