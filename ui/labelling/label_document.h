// The labelling tool's document: the images of one folder, their labels file (COCO keypoints, via
// io/coco.h), every edit as an undo command, and the rules that keep the annotators' work safe:
//   - each change is saved at once (coalesced within one event-loop turn) with QSaveFile;
//   - before each save the previous file is copied to <file>.bak, and the file as it was when the
//     session first wrote to it to <file>.<yyyyMMdd-HHmmss>.bak (the newest five are kept);
//   - a damaged labels file is refused with the reason and never written to; the changes then go
//     to a new file the user chooses at the first change;
//   - a file another tool wrote, or one that changed on disk since it was read, is only
//     overwritten after asking;
//   - fields the format module does not know are kept (io/coco.h keeps them).
#pragma once

#include <QDateTime>
#include <QObject>
#include <QPointer>
#include <QString>
#include <array>
#include <optional>
#include <vector>

#include "io/coco.h"
#include "labelling/label_edits.h"
#include "labelling/skeleton_template.h"

class QUndoStack;
class QWidget;

namespace fj::ui {
class LabellingPrompts;
}

namespace fj::ui::labelling {

class LabelDocument : public QObject {
  Q_OBJECT

 public:
  LabelDocument(LabellingPrompts* prompts, QWidget* dialog_parent, QObject* parent = nullptr);
  ~LabelDocument() override;

  void setPrompts(LabellingPrompts* prompts) { prompts_ = prompts; }

  // --- Opening
  // `path` is a dataset folder (with an images/ subfolder), an images folder, or a labels .json
  // file (its images in images/ beside it, else in its own folder). `labels` names the labels file
  // to use instead of the one found beside the images (labels.json in the dataset folder, or in
  // the images folder's parent). Returns false, after telling the user, when the images folder
  // cannot be read. A labels file that cannot be used is reported and left alone; the images then
  // open without labels.
  bool open(const QString& path, const QString& labels = {});
  // Starts an empty labels file for the open images (a second annotator's pass): subject, hand,
  // table and background of each labelled image are copied, points, widths, notes and flags are
  // not. Writes it at once. Returns false when it could not be written.
  bool createLabelsFile(const QString& file);
  void close();

  bool isOpen() const { return open_; }
  QString imagesDir() const { return images_dir_; }
  QString rootDir() const { return root_dir_; }
  QString labelsPath() const { return labels_path_; }  // empty while no file is chosen
  const core::CocoDataset& dataset() const { return dataset_; }

  // --- Images (rows in folder order, then images the labels list that are not in the folder)
  int rowCount() const { return static_cast<int>(entries_.size()); }
  QString fileName(int row) const;  // relative to the images folder, as in the labels file
  bool onDisk(int row) const;
  QString imagePath(int row) const;
  // The empty-table frame named by the image's metadata, resolved against the images folder, then
  // the labels file's folder; empty when none is named. `problem` says when it is named but
  // missing.
  QString backgroundPath(int row, QString* problem = nullptr) const;
  ImageState state(int row) const;
  ImageStatus status(int row) const;
  bool flagged(int row) const;
  int decided(int row) const;  // points of the point set labelled or absent
  int rowOf(const QString& file_name) const;
  // The pixel size of a row's image, needed before its first edit (the labels file records it).
  void setImageSize(int row, int width, int height);

  PointSet pointSet() const { return point_set_; }
  void setPointSet(PointSet set);

  // --- Editing
  QUndoStack* undoStack() const { return undo_; }
  // One undoable edit of one image. Commands with the same merge_id (>= 0) on the same image
  // merge into one (a nudge with the arrow keys, typing in a field).
  void edit(int row, const ImageState& after, const QString& text, int merge_id = -1);

  // --- Saving
  // Writes the labels now if anything changed. `interactive`: asked for by the user (Ctrl+S);
  // autosaves do not repeat a question the user has already declined. Returns true when
  // everything is on disk.
  bool save(bool interactive = false);
  bool saveAs(const QString& file);  // from now on the labels go to `file`
  bool isSaved() const { return saved_; }
  QString saveStatusText() const { return save_status_; }
  // True when nothing would be lost by closing: saved, or the user chose to discard or saved to
  // a new file when asked.
  bool maybeClose();
  QString suggestedNewLabelsFile() const;

  // --- Import and export
  bool exportCoco(const QString& file);
  bool exportCsv(const QString& file);
  // Merges the labels of another COCO file into this dataset (images matched by file name), as
  // one undoable step, after confirmation. Returns the number of images imported, -1 on error or
  // when cancelled.
  int importCoco(const QString& file);

 signals:
  void opened();
  void imageChanged(int row);
  // An undo or redo changed an image that may not be the one on screen.
  void navigateTo(int row);
  void saveStatusChanged();
  void message(const QString& text);

 private:
  friend class ImageEditCommand;
  struct Entry {
    QString file_name;
    int dataset_index = -1;  // into dataset_.images; -1 until the image's first edit
    bool on_disk = true;
    int width = 0, height = 0;  // known from the image once loaded
    Suggestions suggestions{};
  };
  struct DiskStamp {
    bool exists = false;
    qint64 size = -1;
    QDateTime modified;
  };

  void applyState(int row, const ImageState& state, bool navigate);
  void scheduleSave();
  void rebuildEntries(const QStringList& disk_files);
  std::string serialise();
  bool writeTo(const QString& file, const std::string& content);
  bool writeBackups(const QString& file);
  bool diskChangedSinceRead() const;
  void setSaved(bool saved, const QString& status);
  void resetState();
  DiskStamp stampOf(const QString& file) const;
  QWidget* dialogParent() const;

  LabellingPrompts* prompts_;
  QPointer<QWidget> dialog_parent_;
  QUndoStack* undo_;
  bool open_ = false;
  QString images_dir_, root_dir_, labels_path_;
  core::CocoDataset dataset_;
  std::vector<Entry> entries_;
  PointSet point_set_ = PointSet::Project15;

  // Saving state.
  bool saved_ = true;
  QString save_status_;
  bool save_pending_ = false;
  bool foreign_ = false;      // the file was not written by FingerJoint
  bool consent_ = false;      // the user agreed to write into it (or it is ours)
  bool declined_ = false;     // the user declined a question of the autosave; ask again on Ctrl+S
  std::string disk_content_;  // the file's bytes as last read or written by us
  DiskStamp disk_stamp_;
  QString session_backup_for_;  // the file whose session backup has been written
  std::string last_error_;
};

}  // namespace fj::ui::labelling
