#include "labelling/label_document.h"

#include <QCollator>
#include <QDir>
#include <QFile>
#include <QFileInfo>
#include <QSaveFile>
#include <QTimer>
#include <QUndoCommand>
#include <QUndoStack>
#include <QWidget>
#include <algorithm>
#include <set>

#include "detector/errors.h"
#include "io/label_csv.h"
#include "labelling/labelling_prompts.h"

#ifndef FJ_VERSION
#define FJ_VERSION "dev"
#endif

namespace fj::ui::labelling {
namespace {

constexpr char kWriterPrefix[] = "FingerJoint";
constexpr int kSessionBackupsKept = 5;

const QStringList& imageFilters() {
  static const QStringList f = {"*.jpg", "*.jpeg", "*.png", "*.bmp", "*.tif", "*.tiff"};
  return f;
}

std::string toStd(const QString& s) {
  return s.toStdString();
}

QString fromStd(const std::string& s) {
  return QString::fromStdString(s);
}

bool readBytes(const QString& file, std::string* out, QString* error) {
  QFile f(file);
  if (!f.open(QIODevice::ReadOnly)) {
    if (error) *error = f.errorString();
    return false;
  }
  const QByteArray bytes = f.readAll();
  out->assign(bytes.constData(), static_cast<std::size_t>(bytes.size()));
  return true;
}

bool writeAtomically(const QString& file, const std::string& content, QString* error) {
  QSaveFile f(file);
  if (!f.open(QIODevice::WriteOnly)) {
    *error = f.errorString();
    return false;
  }
  if (f.write(content.data(), static_cast<qint64>(content.size())) !=
      static_cast<qint64>(content.size())) {
    *error = f.errorString();
    f.cancelWriting();
    return false;
  }
  if (!f.commit()) {
    *error = f.errorString();
    return false;
  }
  return true;
}

bool sameLabels(const core::ImageLabels& a, const core::ImageLabels& b) {
  core::CocoDataset x, y;
  x.images = {a};
  y.images = {b};
  return x.toJson() == y.toJson() && a.has_annotation == b.has_annotation;
}

bool sameSuggestions(const Suggestions& a, const Suggestions& b) {
  for (int k = 0; k < core::kHandKeypointCount; ++k) {
    if (a[k].has_value() != b[k].has_value()) return false;
    if (a[k] && (a[k]->pos != b[k]->pos)) return false;
  }
  return true;
}

}  // namespace

// One edit of one image: its whole state before and after. Small (a few KB), simple to undo,
// and it cannot get out of step with the data whatever the edit was.
class ImageEditCommand : public QUndoCommand {
 public:
  ImageEditCommand(LabelDocument* doc, int row, ImageState before, ImageState after,
                   const QString& text, int merge_id)
      : QUndoCommand(text),
        doc_(doc),
        row_(row),
        merge_id_(merge_id),
        before_(std::move(before)),
        after_(std::move(after)) {}

  void redo() override {
    doc_->applyState(row_, after_, pushed_);
    pushed_ = true;
  }
  void undo() override { doc_->applyState(row_, before_, true); }
  int id() const override { return merge_id_; }
  bool mergeWith(const QUndoCommand* other) override {
    const auto* o = dynamic_cast<const ImageEditCommand*>(other);
    if (!o || o->row_ != row_ || o->merge_id_ != merge_id_) return false;
    after_ = o->after_;
    return true;
  }

 private:
  LabelDocument* doc_;
  int row_;
  int merge_id_;
  ImageState before_, after_;
  bool pushed_ = false;
};

LabelDocument::LabelDocument(LabellingPrompts* prompts, QWidget* dialog_parent, QObject* parent)
    : QObject(parent),
      prompts_(prompts),
      dialog_parent_(dialog_parent),
      undo_(new QUndoStack(this)) {}

LabelDocument::~LabelDocument() {
  // A change made in the last event-loop turn is still written (quietly: no dialogs now).
  prompts_ = nullptr;
  if (save_pending_ && open_ && !labels_path_.isEmpty() && (!foreign_ || consent_)) {
    save_pending_ = false;
    const std::string content = serialise();
    if (content != disk_content_ && !diskChangedSinceRead()) writeTo(labels_path_, content);
  }
}

QWidget* LabelDocument::dialogParent() const {
  return dialog_parent_.data();
}

void LabelDocument::resetState() {
  undo_->clear();
  open_ = false;
  images_dir_.clear();
  root_dir_.clear();
  labels_path_.clear();
  dataset_ = {};
  entries_.clear();
  saved_ = true;
  save_status_.clear();
  save_pending_ = false;
  foreign_ = consent_ = declined_ = false;
  disk_content_.clear();
  disk_stamp_ = {};
  session_backup_for_.clear();
  last_error_.clear();
}

void LabelDocument::close() {
  resetState();
  emit opened();
  emit saveStatusChanged();
}

bool LabelDocument::open(const QString& path, const QString& labels) {
  const QFileInfo info(path);
  QString images, root, labels_file = labels;
  if (info.isFile() && info.suffix().compare("json", Qt::CaseInsensitive) == 0) {
    root = info.absolutePath();
    images = QDir(root).exists("images") ? QDir(root).filePath("images") : root;
    if (labels_file.isEmpty()) labels_file = info.absoluteFilePath();
  } else if (info.isDir()) {
    const QDir dir(info.absoluteFilePath());
    if (dir.exists("images") && !dir.entryList(imageFilters(), QDir::Files).size()) {
      root = dir.absolutePath();
      images = dir.filePath("images");
    } else {
      images = dir.absolutePath();
      QDir up(images);
      root = images;
      if (!dir.exists("labels.json") && up.cdUp() && up.exists("labels.json")) root = up.path();
    }
  } else {
    prompts_->error(dialogParent(), tr("Cannot Open"),
                    tr("%1 is neither a folder of images nor a labels file.").arg(path));
    return false;
  }
  QDir images_dir(images);
  if (!images_dir.exists() || !images_dir.isReadable()) {
    prompts_->error(dialogParent(), tr("Cannot Open"),
                    tr("The folder %1 cannot be read.").arg(images));
    return false;
  }
  QStringList files = images_dir.entryList(imageFilters(), QDir::Files | QDir::Readable);
  QCollator collator;
  collator.setNumericMode(true);
  std::sort(files.begin(), files.end(),
            [&](const QString& a, const QString& b) { return collator.compare(a, b) < 0; });

  resetState();
  images_dir_ = QDir::cleanPath(images_dir.absolutePath());
  root_dir_ = QDir::cleanPath(QDir(root).absolutePath());
  open_ = true;

  const QString candidate =
      labels_file.isEmpty() ? QDir(root_dir_).filePath("labels.json") : labels_file;
  if (QFileInfo::exists(candidate)) {
    std::string bytes;
    QString read_error;
    bool usable = readBytes(candidate, &bytes, &read_error);
    QString why = read_error;
    if (usable) {
      try {
        dataset_ = core::CocoDataset::fromJson(bytes, toStd(QFileInfo(candidate).fileName()));
      } catch (const core::Error& e) {
        usable = false;
        why = fromStd(e.what());
      }
    }
    if (!usable) {
      dataset_ = {};
      labels_path_.clear();
      rebuildEntries(files);
      prompts_->error(
          dialogParent(), tr("Labels File Not Used"),
          tr("The labels file\n%1\ncannot be used:\n\n%2\n\nIt has not been changed and will not "
             "be written to. The images are open without its labels; at the first change you "
             "choose a new file for your labels.")
              .arg(QDir::toNativeSeparators(candidate), why));
      setSaved(true, tr("Labels file refused (%1): changes go to a new file")
                         .arg(QFileInfo(candidate).fileName()));
      emit opened();
      return true;
    }
    labels_path_ = QFileInfo(candidate).absoluteFilePath();
    disk_content_ = bytes;
    disk_stamp_ = stampOf(labels_path_);
    const auto& top = dataset_.extra_top;
    const bool ours = top.contains("info") && top["info"].is_object() &&
                      top["info"].contains("written_by") && top["info"]["written_by"].is_string() &&
                      top["info"]["written_by"].get<std::string>().rfind(kWriterPrefix, 0) == 0;
    foreign_ = !ours;
    consent_ = ours;
    setSaved(true, tr("Labels: %1").arg(QDir::toNativeSeparators(labels_path_)));
  } else {
    labels_path_ = QFileInfo(candidate).absoluteFilePath();
    setSaved(true, tr("New labels file %1 (written at the first change)")
                       .arg(QDir::toNativeSeparators(labels_path_)));
  }
  rebuildEntries(files);
  emit opened();
  if (foreign_)
    emit message(tr("%1 was written by another tool: it is read as it is, and you are asked before "
                    "FingerJoint first saves into it (fields it does not know are kept)")
                     .arg(QFileInfo(labels_path_).fileName()));
  return true;
}

void LabelDocument::rebuildEntries(const QStringList& disk_files) {
  entries_.clear();
  std::set<std::string> listed;
  for (const QString& f : disk_files) {
    Entry e;
    e.file_name = f;
    entries_.push_back(e);
    listed.insert(toStd(f));
  }
  for (std::size_t i = 0; i < dataset_.images.size(); ++i) {
    const std::string& name = dataset_.images[i].file_name;
    auto it = std::find_if(entries_.begin(), entries_.end(),
                           [&](const Entry& e) { return toStd(e.file_name) == name; });
    if (it == entries_.end()) {
      Entry e;
      e.file_name = fromStd(name);
      e.on_disk = QFileInfo::exists(QDir(images_dir_).filePath(e.file_name));
      entries_.push_back(e);
      it = entries_.end() - 1;
    }
    it->dataset_index = static_cast<int>(i);
    it->width = dataset_.images[i].width;
    it->height = dataset_.images[i].height;
  }
}

bool LabelDocument::createLabelsFile(const QString& file) {
  if (!open_) return false;
  core::CocoDataset fresh;
  fresh.extra_top = nlohmann::ordered_json::object();
  fresh.extra_top["info"] = {{"description", "hand keypoints"}};
  for (const auto& im : dataset_.images) {
    core::ImageLabels copy;
    copy.id = im.id;
    copy.file_name = im.file_name;
    copy.width = im.width;
    copy.height = im.height;
    copy.subject_id = im.subject_id;
    copy.hand = im.hand;
    copy.table = im.table;
    copy.background = im.background;
    fresh.images.push_back(copy);
  }
  for (auto& e : entries_) e.suggestions = {};
  undo_->clear();
  dataset_ = std::move(fresh);
  // Rows keep their dataset indices: the images were copied one for one.
  labels_path_ = QFileInfo(file).absoluteFilePath();
  foreign_ = false;
  consent_ = true;
  declined_ = false;
  disk_content_.clear();
  disk_stamp_ = stampOf(labels_path_);
  if (disk_stamp_.exists) readBytes(labels_path_, &disk_content_, nullptr);
  emit opened();
  return writeTo(labels_path_, serialise());
}

QString LabelDocument::fileName(int row) const {
  return row >= 0 && row < rowCount() ? entries_[row].file_name : QString();
}

bool LabelDocument::onDisk(int row) const {
  return row >= 0 && row < rowCount() && entries_[row].on_disk;
}

QString LabelDocument::imagePath(int row) const {
  return QDir(images_dir_).filePath(fileName(row));
}

QString LabelDocument::backgroundPath(int row, QString* problem) const {
  if (problem) problem->clear();
  if (row < 0 || row >= rowCount() || entries_[row].dataset_index < 0) return {};
  const auto& bg = dataset_.images[entries_[row].dataset_index].background;
  if (!bg || bg->empty()) return {};
  const QString name = fromStd(*bg);
  if (QFileInfo(name).isAbsolute()) {
    if (QFileInfo::exists(name)) return name;
  } else {
    for (const QString& base : {images_dir_, root_dir_, QFileInfo(labels_path_).absolutePath()}) {
      if (base.isEmpty()) continue;
      const QString p = QDir(base).filePath(name);
      if (QFileInfo::exists(p)) return p;
    }
  }
  if (problem) *problem = tr("the background frame %1 was not found").arg(name);
  return {};
}

ImageState LabelDocument::state(int row) const {
  ImageState s;
  if (row < 0 || row >= rowCount()) return s;
  const Entry& e = entries_[row];
  if (e.dataset_index >= 0) {
    s.labels = dataset_.images[e.dataset_index];
  } else {
    s.labels.file_name = toStd(e.file_name);
    s.labels.width = e.width;
    s.labels.height = e.height;
  }
  s.suggestions = e.suggestions;
  return s;
}

ImageStatus LabelDocument::status(int row) const {
  if (row < 0 || row >= rowCount() || entries_[row].dataset_index < 0)
    return ImageStatus::NotStarted;
  return statusOf(dataset_.images[entries_[row].dataset_index], point_set_);
}

bool LabelDocument::flagged(int row) const {
  return row >= 0 && row < rowCount() && entries_[row].dataset_index >= 0 &&
         dataset_.images[entries_[row].dataset_index].flagged;
}

int LabelDocument::decided(int row) const {
  if (row < 0 || row >= rowCount() || entries_[row].dataset_index < 0) return 0;
  return decidedCount(dataset_.images[entries_[row].dataset_index], point_set_);
}

int LabelDocument::rowOf(const QString& file_name) const {
  for (int i = 0; i < rowCount(); ++i)
    if (entries_[i].file_name == file_name) return i;
  return -1;
}

void LabelDocument::setImageSize(int row, int width, int height) {
  if (row < 0 || row >= rowCount()) return;
  entries_[row].width = width;
  entries_[row].height = height;
}

void LabelDocument::setPointSet(PointSet set) {
  point_set_ = set;
}

void LabelDocument::edit(int row, const ImageState& after, const QString& text, int merge_id) {
  if (!open_ || row < 0 || row >= rowCount()) return;
  ImageState before = state(row);
  if (sameLabels(before.labels, after.labels) &&
      sameSuggestions(before.suggestions, after.suggestions))
    return;
  undo_->push(new ImageEditCommand(this, row, std::move(before), after, text, merge_id));
}

void LabelDocument::applyState(int row, const ImageState& s, bool navigate) {
  Entry& e = entries_[row];
  if (e.dataset_index < 0) {
    core::ImageLabels lab = s.labels;
    long long id = 0;
    for (const auto& im : dataset_.images) id = std::max(id, im.id);
    lab.id = id + 1;
    lab.file_name = toStd(e.file_name);
    if (lab.width <= 0) lab.width = std::max(1, e.width);
    if (lab.height <= 0) lab.height = std::max(1, e.height);
    dataset_.images.push_back(lab);
    e.dataset_index = static_cast<int>(dataset_.images.size()) - 1;
  } else {
    core::ImageLabels& lab = dataset_.images[e.dataset_index];
    const long long id = lab.id;
    const int w = lab.width, h = lab.height;
    lab = s.labels;
    lab.id = id;  // ids and sizes are the file's, not the edit's
    lab.width = w;
    lab.height = h;
    lab.file_name = toStd(e.file_name);
  }
  e.suggestions = s.suggestions;
  emit imageChanged(row);
  if (navigate) emit navigateTo(row);
  scheduleSave();
}

void LabelDocument::scheduleSave() {
  if (save_pending_) return;
  save_pending_ = true;
  QTimer::singleShot(0, this, [this] {
    if (!save_pending_) return;
    save_pending_ = false;
    save(false);
  });
}

std::string LabelDocument::serialise() {
  auto& top = dataset_.extra_top;
  if (!top.contains("info")) top["info"] = nlohmann::ordered_json::object();
  if (top["info"].is_object())
    top["info"]["written_by"] = std::string(kWriterPrefix) + " labelling " + FJ_VERSION;
  return dataset_.toJson();
}

LabelDocument::DiskStamp LabelDocument::stampOf(const QString& file) const {
  DiskStamp s;
  const QFileInfo fi(file);
  s.exists = fi.exists();
  if (s.exists) {
    s.size = fi.size();
    s.modified = fi.lastModified();
  }
  return s;
}

bool LabelDocument::diskChangedSinceRead() const {
  if (labels_path_.isEmpty()) return false;
  const DiskStamp now = stampOf(labels_path_);
  if (!now.exists) return false;  // deleted meanwhile: writing it again loses nothing
  if (disk_stamp_.exists && now.size == disk_stamp_.size && now.modified == disk_stamp_.modified)
    return false;
  std::string bytes;
  if (!readBytes(labels_path_, &bytes, nullptr)) return true;
  return bytes != disk_content_;
}

void LabelDocument::setSaved(bool saved, const QString& status) {
  saved_ = saved;
  save_status_ = status;
  emit saveStatusChanged();
}

QString LabelDocument::suggestedNewLabelsFile() const {
  const QDir dir(root_dir_.isEmpty() ? QDir::homePath() : root_dir_);
  QString name = "labels.json";
  for (int i = 2; dir.exists(name); ++i) name = QStringLiteral("labels-%1.json").arg(i);
  return dir.filePath(name);
}

bool LabelDocument::save(bool interactive) {
  save_pending_ = false;
  if (!open_) return true;
  const QString filter = tr("COCO keypoints (*.json)");
  if (labels_path_.isEmpty()) {
    if (declined_ && !interactive) {
      setSaved(false, tr("Not saved: choose a labels file with Save As (Ctrl+Shift+S)"));
      return false;
    }
    const QString file = prompts_->saveFile(dialogParent(), tr("Save the Labels to a New File"),
                                            suggestedNewLabelsFile(), filter);
    if (file.isEmpty()) {
      declined_ = true;
      setSaved(false, tr("Not saved: choose a labels file with Save As (Ctrl+Shift+S)"));
      return false;
    }
    return saveAs(file);
  }
  const std::string content = serialise();
  const bool changed_on_disk = diskChangedSinceRead();
  if (content == disk_content_ && !changed_on_disk && stampOf(labels_path_).exists) {
    setSaved(true, tr("Saved to %1").arg(QDir::toNativeSeparators(labels_path_)));
    return true;
  }
  QString question;
  if (foreign_ && !consent_)
    question = tr("%1 was not written by FingerJoint. Saving rewrites it in FingerJoint's layout: "
                  "fields FingerJoint does not know are kept, and the original is kept as a "
                  "backup beside it.\n\nSave your changes into this file?")
                   .arg(QDir::toNativeSeparators(labels_path_));
  else if (changed_on_disk)
    question = tr("%1 has changed on disk since it was opened (another program or annotator?). "
                  "Saving replaces those changes with yours; the other version is kept as a "
                  "backup beside it.\n\nSave your changes into this file?")
                   .arg(QDir::toNativeSeparators(labels_path_));
  if (!question.isEmpty()) {
    if (declined_ && !interactive) {
      setSaved(false, tr("Not saved: use Save (Ctrl+S) or Save As (Ctrl+Shift+S)"));
      return false;
    }
    switch (prompts_->askOverwrite(dialogParent(), tr("Save Labels"), question)) {
      case LabellingPrompts::Choice::Proceed:
        consent_ = true;
        break;
      case LabellingPrompts::Choice::SaveElsewhere: {
        const QString file = prompts_->saveFile(dialogParent(), tr("Save the Labels to a New File"),
                                                suggestedNewLabelsFile(), filter);
        if (!file.isEmpty()) return saveAs(file);
        [[fallthrough]];
      }
      case LabellingPrompts::Choice::Cancel:
        declined_ = true;
        setSaved(false, tr("Not saved: use Save (Ctrl+S) or Save As (Ctrl+Shift+S)"));
        return false;
    }
  }
  return writeTo(labels_path_, content);
}

bool LabelDocument::saveAs(const QString& file) {
  if (!open_) return false;
  const QString path = QFileInfo(file).absoluteFilePath();
  if (path != labels_path_) {
    labels_path_ = path;
    foreign_ = false;  // the user chose this file for FingerJoint's labels
    consent_ = true;
    disk_content_.clear();
    disk_stamp_ = stampOf(path);
    if (disk_stamp_.exists) readBytes(path, &disk_content_, nullptr);
  }
  consent_ = true;
  return writeTo(labels_path_, serialise());
}

bool LabelDocument::writeBackups(const QString& file) {
  std::string previous;
  QString error;
  if (!readBytes(file, &previous, &error)) {
    last_error_ = toStd(error);
    return false;
  }
  const QFileInfo fi(file);
  if (session_backup_for_ != file) {
    const QString stamped =
        QStringLiteral("%1.%2.bak")
            .arg(fi.absoluteFilePath(), QDateTime::currentDateTime().toString("yyyyMMdd-HHmmss"));
    if (!writeAtomically(stamped, previous, &error)) {
      last_error_ = toStd(error);
      return false;
    }
    session_backup_for_ = file;
    QDir dir = fi.absoluteDir();
    QStringList olds = dir.entryList({fi.fileName() + ".*-*.bak"}, QDir::Files, QDir::Name);
    while (olds.size() > kSessionBackupsKept) dir.remove(olds.takeFirst());
  }
  if (!writeAtomically(fi.absoluteFilePath() + ".bak", previous, &error)) {
    last_error_ = toStd(error);
    return false;
  }
  return true;
}

bool LabelDocument::writeTo(const QString& file, const std::string& content) {
  QString error;
  bool ok = true;
  if (QFileInfo::exists(file) && !writeBackups(file)) {
    ok = false;
    error = tr("the backup could not be written (%1)").arg(fromStd(last_error_));
  }
  if (ok) ok = writeAtomically(file, content, &error);
  if (!ok) {
    const std::string key = toStd(file + error);
    if (key != last_error_ && prompts_) {  // tell once per problem, not at every change
      last_error_ = key;
      prompts_->error(dialogParent(), tr("Labels Not Saved"),
                      tr("The labels could not be saved to\n%1\n\n%2\n\nYour changes are kept in "
                         "memory. Use Save As (Ctrl+Shift+S) to save them elsewhere.")
                          .arg(QDir::toNativeSeparators(file), error));
    }
    setSaved(false, tr("Not saved: %1").arg(error));
    return false;
  }
  last_error_.clear();
  disk_content_ = content;
  disk_stamp_ = stampOf(file);
  declined_ = false;
  setSaved(true, tr("Saved to %1").arg(QDir::toNativeSeparators(file)));
  return true;
}

bool LabelDocument::maybeClose() {
  if (save_pending_) save(false);
  if (!open_ || saved_) return true;
  switch (prompts_->askUnsaved(dialogParent(),
                               tr("Your latest labels are not saved (%1).").arg(save_status_))) {
    case LabellingPrompts::Choice::Proceed:
      return true;
    case LabellingPrompts::Choice::SaveElsewhere: {
      const QString file =
          prompts_->saveFile(dialogParent(), tr("Save the Labels to a New File"),
                             suggestedNewLabelsFile(), tr("COCO keypoints (*.json)"));
      return !file.isEmpty() && saveAs(file);
    }
    case LabellingPrompts::Choice::Cancel:
      break;
  }
  return false;
}

bool LabelDocument::exportCoco(const QString& file) {
  QString error;
  if (!writeAtomically(file, serialise(), &error)) {
    prompts_->error(dialogParent(), tr("Export Failed"),
                    tr("%1 could not be written: %2").arg(QDir::toNativeSeparators(file), error));
    return false;
  }
  emit message(tr("Exported COCO keypoints to %1").arg(QDir::toNativeSeparators(file)));
  return true;
}

bool LabelDocument::exportCsv(const QString& file) {
  QString error;
  if (!writeAtomically(file, core::labelsToCsv(dataset_), &error)) {
    prompts_->error(dialogParent(), tr("Export Failed"),
                    tr("%1 could not be written: %2").arg(QDir::toNativeSeparators(file), error));
    return false;
  }
  emit message(tr("Exported CSV to %1").arg(QDir::toNativeSeparators(file)));
  return true;
}

int LabelDocument::importCoco(const QString& file) {
  if (!open_) return -1;
  core::CocoDataset other;
  try {
    std::string bytes;
    QString error;
    if (!readBytes(file, &bytes, &error))
      throw core::Error(core::ErrorCode::FileUnreadable, toStd(file), toStd(error));
    other = core::CocoDataset::fromJson(bytes, toStd(QFileInfo(file).fileName()));
  } catch (const core::Error& e) {
    prompts_->error(
        dialogParent(), tr("Import Failed"),
        tr("%1 cannot be imported:\n\n%2").arg(QDir::toNativeSeparators(file), fromStd(e.what())));
    return -1;
  }
  std::vector<std::pair<int, const core::ImageLabels*>> matches;
  int replaced = 0, missing = 0;
  for (const auto& im : other.images) {
    if (im.labelledCount() == 0 && im.absentCount() == 0) continue;
    const int row = rowOf(fromStd(im.file_name));
    if (row < 0) {
      ++missing;
      continue;
    }
    if (state(row).labels.labelledCount() > 0) ++replaced;
    matches.emplace_back(row, &im);
  }
  if (matches.empty()) {
    prompts_->error(
        dialogParent(), tr("Nothing to Import"),
        tr("%1 has no labels for the images of this folder.").arg(QDir::toNativeSeparators(file)));
    return 0;
  }
  QString text = tr("Import the labels of %n image(s) from %1?", "", int(matches.size()))
                     .arg(QFileInfo(file).fileName());
  if (replaced > 0)
    text +=
        "\n\n" + tr("%n of them already have labels here, which will be replaced.", "", replaced);
  if (missing > 0)
    text += "\n\n" + tr("%n labelled image(s) of the file are not in this folder and are skipped.",
                        "", missing);
  text += "\n\n" + tr("The import can be undone (Ctrl+Z).");
  if (!prompts_->confirm(dialogParent(), tr("Import COCO Keypoints"), text)) return -1;

  undo_->beginMacro(tr("Import labels from %1").arg(QFileInfo(file).fileName()));
  for (const auto& [row, im] : matches) {
    ImageState s = state(row);
    core::ImageLabels& lab = s.labels;
    lab.keypoints = im->keypoints;
    lab.absent = im->absent;
    lab.has_annotation = true;
    if (im->subject_id) lab.subject_id = im->subject_id;
    if (im->hand) lab.hand = im->hand;
    if (im->table) lab.table = im->table;
    if (im->background) lab.background = im->background;
    if (im->finger_width_px) lab.finger_width_px = im->finger_width_px;
    if (im->finger_width_line) lab.finger_width_line = im->finger_width_line;
    if (im->notes) lab.notes = im->notes;
    lab.flagged = lab.flagged || im->flagged;
    if (std::any_of(im->gaps.begin(), im->gaps.end(), [](const auto& g) { return g.labelled(); }))
      lab.gaps = im->gaps;
    if (!im->fingertip_boxes.empty()) lab.fingertip_boxes = im->fingertip_boxes;
    for (auto it = im->extra_image.begin(); it != im->extra_image.end(); ++it)
      lab.extra_image[it.key()] = it.value();
    for (auto it = im->extra_annotation.begin(); it != im->extra_annotation.end(); ++it)
      lab.extra_annotation[it.key()] = it.value();
    s.suggestions = {};
    edit(row, s, tr("Import labels"));
  }
  undo_->endMacro();
  emit message(tr("Imported the labels of %n image(s)", "", int(matches.size())));
  return static_cast<int>(matches.size());
}

}  // namespace fj::ui::labelling
