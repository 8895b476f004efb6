#include "labelling/labelling_actions.h"

#include <QAction>
#include <QCoreApplication>
#include <QKeySequence>

namespace fj::ui::labelling {
namespace {

QString tr(const char* text) {
  return QCoreApplication::translate("fj::ui::labelling::LabellingActions", text);
}

QAction* make(QObject* parent, const char* name, const QString& text,
              const QList<QKeySequence>& keys, const QString& tip, bool checkable = false) {
  auto* a = new QAction(text, parent);
  a->setObjectName(QStringLiteral("labelling.") + QLatin1String(name));
  a->setShortcuts(keys);
  a->setShortcutContext(Qt::WidgetWithChildrenShortcut);
  a->setCheckable(checkable);
  if (!tip.isEmpty()) {
    a->setStatusTip(tip);
    a->setToolTip(keys.isEmpty() ? tip
                                 : QStringLiteral("%1 (%2)").arg(
                                       tip, keys.first().toString(QKeySequence::NativeText)));
  }
  return a;
}

}  // namespace

LabellingActions::LabellingActions(QObject* p) {
  using K = QKeySequence;
  open_folder = make(p, "open_folder", tr("&Open Image Folder…"), {K::Open},
                     tr("Open a folder of hand images and its labels file"));
  open_labels = make(p, "open_labels", tr("Open &Labels File…"), {K(tr("Ctrl+Shift+O"))},
                     tr("Open a labels file (COCO keypoints) and the images beside it"));
  new_labels = make(p, "new_labels", tr("&New Labels File…"), {K::New},
                    tr("Start an empty labels file for these images (a second annotator's pass)"));
  save = make(p, "save", tr("&Save Now"), {K::Save},
              tr("Labels are saved after every change; this saves at once and asks what autosave "
                 "would not"));
  save_as = make(p, "save_as", tr("Save Labels &As…"), {K(tr("Ctrl+Shift+S"))},
                 tr("Save the labels to another file and keep saving there"));
  import_coco = make(p, "import_coco", tr("&Import COCO Keypoints…"), {},
                     tr("Merge the labels of another COCO keypoints file into these images"));
  export_coco = make(p, "export_coco", tr("&Export COCO Keypoints…"), {},
                     tr("Write a copy of the labels as COCO keypoints JSON"));
  export_csv = make(p, "export_csv", tr("Export &CSV…"), {},
                    tr("One row per image and point, for spreadsheets"));

  prefill = make(p, "prefill", tr("&Pre-fill from Detector"), {K(Qt::Key_F)},
                 tr("Run the detector on this image and show its points as suggestions"));
  accept_suggestion = make(p, "accept_suggestion", tr("&Accept Suggestion"), {K(Qt::Key_A)},
                           tr("Accept the suggestion of the current point"));
  accept_all =
      make(p, "accept_all", tr("Accept A&ll Suggestions"), {K(Qt::Key_Return), K(Qt::Key_Enter)},
           tr("Accept every suggestion of the points still to place"));
  clear_suggestions =
      make(p, "clear_suggestions", tr("&Clear Suggestions"), {K(Qt::SHIFT | Qt::Key_Delete)},
           tr("Remove the detector's suggestions"));
  auto_prefill = make(p, "auto_prefill", tr("Pre-fill New Images A&utomatically"), {},
                      tr("Run the detector whenever an image without labels is shown"), true);
  measure_width = make(p, "measure_width", tr("Measure Finger &Width"), {K(Qt::Key_W)},
                       tr("Click both edges of the middle finger across its PIP joint"));
  flag = make(p, "flag", tr("&Flag for Review"), {K(Qt::SHIFT | Qt::Key_F)},
              tr("Mark this image for a second look"), true);
  copy_previous = make(p, "copy_previous", tr("Same &Metadata as Previous Image"), {},
                       tr("Copy subject, hand, table and background from the previous image"));

  next_point = make(p, "next_point", tr("&Next Point"), {K(Qt::Key_BracketRight)},
                    tr("Select the next point in the guided order"));
  prev_point = make(p, "prev_point", tr("&Previous Point"), {K(Qt::Key_BracketLeft)},
                    tr("Select the previous point in the guided order"));
  const char* finger_names[] = {
      QT_TRANSLATE_NOOP("fj::ui::labelling::LabellingActions", "&Thumb"),
      QT_TRANSLATE_NOOP("fj::ui::labelling::LabellingActions", "&Index Finger"),
      QT_TRANSLATE_NOOP("fj::ui::labelling::LabellingActions", "&Middle Finger"),
      QT_TRANSLATE_NOOP("fj::ui::labelling::LabellingActions", "&Ring Finger"),
      QT_TRANSLATE_NOOP("fj::ui::labelling::LabellingActions", "&Little Finger")};
  const char* finger_ids[] = {"finger_thumb", "finger_index", "finger_middle", "finger_ring",
                              "finger_little"};
  for (int f = 0; f < 5; ++f)
    finger[f] = make(p, finger_ids[f], tr(finger_names[f]), {K(Qt::Key_1 + f)},
                     tr("Select this finger's point (same joint as now)"));
  joint_mcp = make(p, "joint_mcp", tr("MCP Joint"), {K(Qt::Key_M)}, tr("Select the finger's MCP"));
  joint_pip = make(p, "joint_pip", tr("PIP Joint (Thumb: IP)"), {K(Qt::Key_P)},
                   tr("Select the finger's PIP, the thumb's IP"));
  joint_dip = make(p, "joint_dip", tr("DIP Joint"), {K(Qt::Key_D)}, tr("Select the finger's DIP"));
  joint_tip = make(p, "joint_tip", tr("Fingertip"), {K(Qt::Key_T)}, tr("Select the fingertip"));
  wrist = make(p, "wrist", tr("Wrist"), {K(Qt::Key_0)}, tr("Select the wrist point"));
  thumb_cmc =
      make(p, "thumb_cmc", tr("Thumb CMC"), {K(Qt::Key_C)}, tr("Select the thumb's CMC joint"));
  mark_visible = make(p, "mark_visible", tr("Mark &Visible"), {K(Qt::Key_V)},
                      tr("The current point is clearly visible (COCO visibility 2)"));
  mark_estimated = make(p, "mark_estimated", tr("Mark &Occluded / Estimated"), {K(Qt::Key_O)},
                        tr("The current point is hidden or estimated (ring, sleeve, blur: COCO "
                           "visibility 1); before placing, the next click places it so"));
  mark_absent = make(p, "mark_absent", tr("Mark A&bsent"), {K(Qt::Key_X)},
                     tr("The current point is not in the image (decided, not forgotten)"));
  delete_point =
      make(p, "delete_point", tr("&Delete Point"), {K(Qt::Key_Delete), K(Qt::Key_Backspace)},
           tr("Remove the current point so that it can be placed again"));

  prev_image = make(p, "prev_image", tr("&Previous Image"), {K(Qt::Key_PageUp)},
                    tr("The image before this one in the list"));
  next_image = make(p, "next_image", tr("&Next Image"), {K(Qt::Key_PageDown)},
                    tr("The image after this one in the list"));
  next_unfinished = make(p, "next_unfinished", tr("Next &Unfinished Image"), {K(Qt::Key_N)},
                         tr("The next image that is not done"));
  prev_unfinished = make(p, "prev_unfinished", tr("P&revious Unfinished Image"),
                         {K(Qt::SHIFT | Qt::Key_N)}, tr("The previous image that is not done"));
  find = make(p, "find", tr("&Find Image…"), {K::Find},
              tr("Filter the list by file name, subject code or notes"));

  zoom_in = make(p, "zoom_in", tr("Zoom &In"), {K::ZoomIn, K(Qt::Key_Plus), K(Qt::Key_Equal)},
                 tr("Zoom in at the cursor"));
  zoom_out = make(p, "zoom_out", tr("Zoom &Out"), {K::ZoomOut, K(Qt::Key_Minus)}, tr("Zoom out"));
  fit = make(p, "fit", tr("&Fit to Window"), {K(tr("Ctrl+0"))}, tr("Show the whole image"));
  actual_size = make(p, "actual_size", tr("&Actual Size (1:1)"), {K(tr("Ctrl+1"))},
                     tr("One image pixel per screen pixel"));
  magnifier = make(p, "magnifier", tr("&Magnifier"), {K(Qt::Key_Z)},
                   tr("A magnified view with the pixel grid beside the cursor"), true);
  names = make(p, "names", tr("Point &Names"), {K(Qt::Key_L)},
               tr("Show the names of the points beside them"), true);
  compare = make(p, "compare", tr("&Compare View"), {K(tr("Ctrl+K"))},
                 tr("Compare the labels with the detector or a second labels file"), true);
  reset_display = make(p, "reset_display", tr("&Reset Brightness and Contrast"), {},
                       tr("Show the image as it is"));
  help = make(p, "help", tr("&Keyboard Help"), {K::HelpContents, K(Qt::Key_Question)},
              tr("Show all keys over the image"), true);
}

QList<QAction*> LabellingActions::fileActions() const {
  return {open_folder, open_labels, new_labels,  nullptr,     save,
          save_as,     nullptr,     import_coco, export_coco, export_csv};
}

QList<QAction*> LabellingActions::editActions() const {
  return {undo,
          redo,
          nullptr,
          prefill,
          accept_suggestion,
          accept_all,
          clear_suggestions,
          auto_prefill,
          nullptr,
          measure_width,
          flag,
          copy_previous};
}

QList<QAction*> LabellingActions::pointActions() const {
  return {next_point, prev_point,   nullptr,        finger[0],   finger[1],   finger[2], finger[3],
          finger[4],  joint_mcp,    joint_pip,      joint_dip,   joint_tip,   thumb_cmc, wrist,
          nullptr,    mark_visible, mark_estimated, mark_absent, delete_point};
}

QList<QAction*> LabellingActions::goActions() const {
  return {prev_image, next_image, next_unfinished, prev_unfinished, nullptr, find};
}

QList<QAction*> LabellingActions::viewActions() const {
  return {zoom_in, zoom_out, fit,     actual_size,   nullptr, magnifier, names,
          nullptr, compare,  nullptr, reset_display, nullptr, help};
}

QList<QAction*> LabellingActions::all() const {
  QList<QAction*> out;
  for (const auto& group :
       {fileActions(), editActions(), pointActions(), goActions(), viewActions()})
    for (QAction* a : group)
      if (a) out.append(a);
  return out;
}

}  // namespace fj::ui::labelling
