#include "labelling/labelling_widget.h"

#include <QAction>
#include <QComboBox>
#include <QDir>
#include <QFileInfo>
#include <QGridLayout>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QKeyEvent>
#include <QLabel>
#include <QLineEdit>
#include <QMenu>
#include <QSaveFile>
#include <QSettings>
#include <QSlider>
#include <QSplitter>
#include <QStyle>
#include <QTabWidget>
#include <QToolBar>
#include <QToolButton>
#include <QTreeView>
#include <QUndoStack>
#include <QVBoxLayout>
#include <cmath>
#include <functional>

#include "detector/errors.h"
#include "detector/image_io.h"
#include "io/label_compare.h"
#include "labelling/compare_controller.h"
#include "labelling/compare_panel.h"
#include "labelling/detector_runner.h"
#include "labelling/help_overlay.h"
#include "labelling/image_convert.h"
#include "labelling/image_list_model.h"
#include "labelling/label_canvas.h"
#include "labelling/label_document.h"
#include "labelling/label_edits.h"
#include "labelling/labelling_actions.h"
#include "labelling/labelling_prompts.h"
#include "settings_keys.h"
#include "labelling/metadata_panel.h"
#include "labelling/point_list.h"
#include "labelling/skeleton_template.h"

namespace fj::ui {

using namespace labelling;

namespace {

constexpr int kNudgeMerge = 1000;  // + keypoint: arrow-key nudges of one point merge
constexpr int kNotesMerge = 2000;

std::optional<std::string> fromQ(const QString& s) {
  if (s.trimmed().isEmpty()) return std::nullopt;
  return s.trimmed().toStdString();
}

QString reasonText(core::Reason r) {
  switch (r) {
    case core::Reason::NoForeground:
      return LabellingWidget::tr("nothing differs from the table");
    case core::Reason::HandTooSmall:
      return LabellingWidget::tr("the hand is too small");
    case core::Reason::HandTouchesBorder:
      return LabellingWidget::tr("the hand leaves the image");
    case core::Reason::WristNotFound:
      return LabellingWidget::tr("no wrist side found");
    case core::Reason::TooFewFingertips:
      return LabellingWidget::tr("fewer than five fingertips");
    case core::Reason::ThumbNotFound:
      return LabellingWidget::tr("no thumb found");
    case core::Reason::GapNotFound:
      return LabellingWidget::tr("a gap between fingers not found");
    case core::Reason::JointOutsideHand:
      return LabellingWidget::tr("a joint outside the hand");
    case core::Reason::JointDistanceImplausible:
      return LabellingWidget::tr("implausible joint distances");
    case core::Reason::FingersCross:
      return LabellingWidget::tr("fingers cross");
    case core::Reason::McpsOverlap:
      return LabellingWidget::tr("MCP joints overlap");
    case core::Reason::FingerLengthImplausible:
      return LabellingWidget::tr("implausible finger lengths");
    case core::Reason::FingerWidthImplausible:
      return LabellingWidget::tr("implausible finger widths");
    case core::Reason::FingerSpreadImplausible:
      return LabellingWidget::tr("implausible finger or thumb spread");
    case core::Reason::WrongHand:
      return LabellingWidget::tr("the other hand");
    case core::Reason::BackgroundSizeMismatch:
      return LabellingWidget::tr("the background frame has another size");
    case core::Reason::ImageUnreadable:
      return LabellingWidget::tr("the image cannot be read");
    case core::Reason::ImageUnsupported:
      return LabellingWidget::tr("the image format is not supported");
  }
  return {};
}

QString reasonsText(const core::DetectionResult& r) {
  QStringList parts;
  for (core::Reason reason : r.reasons) parts << reasonText(reason);
  return parts.join(QStringLiteral(", "));
}

}  // namespace

class LabellingWidget::Private : public QObject {
 public:
  LabellingWidget* q;
  std::unique_ptr<LabellingPrompts> prompts;
  LabelDocument* doc;
  LabellingActions actions;
  DetectorRunner* runner;
  QToolBar* toolbar;
  QList<QMenu*> menus;

  // Left: images.
  ImageListModel* model;
  ImageFilterModel* filter;
  QTreeView* list;
  QComboBox* filter_box;
  QLineEdit* search;
  QLabel* progress;
  // Centre.
  LabelCanvas* canvas;
  HelpOverlay* help;
  QLabel* info;
  QLabel* save_label;
  // Right.
  QTabWidget* tabs;
  QComboBox* point_set_box;
  PointList* points;
  MetadataPanel* metadata;
  ComparePanel* compare;
  CompareController* comparer;
  QSlider* brightness;
  QSlider* contrast;
  QSplitter* splitter;

  int row = -1;
  cv::Mat image;  // BGR8 of the image on screen
  bool image_ok = false;
  int placement_visibility = 2;
  QHash<QString, int> prefill_jobs;  // file name -> job id (pre-fill requested)
  QHash<QString, int> compare_jobs;  // file name -> job id (detector comparison requested)
  QHash<QString, core::DetectionResult> detections;  // cache per file name
  QPointF cursor_px;
  bool cursor_inside = false;
  bool loading = false;

  explicit Private(LabellingWidget* widget)
      : q(widget), prompts(std::make_unique<LabellingPrompts>()), actions(widget) {}

  static QString tr(const char* text, const char* disambiguation = nullptr, int n = -1) {
    return LabellingWidget::tr(text, disambiguation, n);
  }

  bool eventFilter(QObject* watched, QEvent* event) override {
    if (watched == help && event->type() == QEvent::Hide) actions.help->setChecked(false);
    if (watched == search) {
      // Plain keys type into the search field instead of triggering the labelling keys.
      if (event->type() == QEvent::ShortcutOverride) {
        auto* ke = static_cast<QKeyEvent*>(event);
        if (!(ke->modifiers() & (Qt::ControlModifier | Qt::AltModifier)) &&
            ke->key() != Qt::Key_Escape && ke->key() != Qt::Key_PageUp &&
            ke->key() != Qt::Key_PageDown && ke->key() != Qt::Key_F1) {
          event->accept();
          return true;
        }
      }
      if (event->type() == QEvent::KeyPress) {
        const int key = static_cast<QKeyEvent*>(event)->key();
        if (key == Qt::Key_Escape || key == Qt::Key_Return || key == Qt::Key_Enter) {
          canvas->setFocus();
          return true;
        }
      }
    }
    return QObject::eventFilter(watched, event);
  }

  // ---- building
  void build();
  void buildMenus();
  void connectActions();
  void loadSettings();
  void saveSettings() const;
  QList<HelpOverlay::Section> helpSections() const;

  // ---- state
  ImageState state() const { return doc->state(row); }
  bool editable() const { return doc->isOpen() && row >= 0 && image_ok; }
  PointSet pointSet() const { return doc->pointSet(); }
  int nextUndecided(int after) const;
  int firstUndecided() const { return nextUndecided(-1); }
  std::vector<int> cycleOrder() const;
  void setCurrent(int k);
  void refresh();
  void updateActionStates();
  void refreshInfo();
  void refreshTitle();
  void showRow(int r);
  int proxyRow(int source_row) const;
  void selectInList(int source_row);
  // A message for the host's status bar and, briefly, over the canvas.
  void say(const QString& text) {
    canvas->showMessage(text);
    emit q->statusMessage(text);
  }
  // Status bar only (frequent, low-value messages).
  void hint(const QString& text) { emit q->statusMessage(text); }

  // ---- edits
  void edit(const std::function<void(ImageState&)>& change, const QString& text, int merge = -1);
  void place(int k, QPointF pos, int visibility);
  void move(int k, QPointF pos, bool nudge);
  void acceptSuggestion(int k, std::optional<QPointF> at);
  void acceptAll();
  void clearSuggestions();
  void deletePoint();
  void markVisibility(int v);
  void markAbsent();
  void moveHand(QPointF delta);
  void setWidth(QPointF a, QPointF b);
  void copyPrevious();

  // ---- commands
  void navigate(int step, bool unfinished_only);
  void jumpFinger(int finger);
  void jumpJoint(core::JointKind kind);
  void cyclePoint(int step);
  void prefill();
  void onDetection(int job, const QString& tag, const core::DetectionResult& r,
                   const QString& problem);
  void applySuggestions(int row_of, const core::DetectionResult& r, const QString& problem);
  void updateComparison();
  void startCompareDetection();
  void openFolderDialog();
  void openLabelsDialog();
  void newLabelsDialog();
  void saveAsDialog();
  void importDialog();
  void exportCocoDialog();
  void exportCsvDialog();
  void browseBackground();
  void contextMenu(int k, QPoint global);
  void toggleHelp(bool on);
};

// ------------------------------------------------------------------------------------ building

void LabellingWidget::Private::build() {
  doc = new LabelDocument(prompts.get(), q, q);
  runner = new DetectorRunner(q);
  actions.undo = doc->undoStack()->createUndoAction(q, tr("&Undo"));
  actions.undo->setShortcuts(QKeySequence::Undo);
  actions.undo->setObjectName("labelling.undo");
  actions.redo = doc->undoStack()->createRedoAction(q, tr("&Redo"));
  actions.redo->setShortcuts({QKeySequence(tr("Ctrl+Shift+Z")), QKeySequence(tr("Ctrl+Y"))});
  // The undo actions' texts name the command; the key help shows these instead.
  actions.undo->setProperty("helpText", tr("Undo"));
  actions.redo->setProperty("helpText", tr("Redo"));
  actions.redo->setObjectName("labelling.redo");
  for (QAction* a : {actions.undo, actions.redo})
    a->setShortcutContext(Qt::WidgetWithChildrenShortcut);

  // Toolbar.
  toolbar = new QToolBar(tr("Labelling"), q);
  toolbar->setObjectName("labelling.toolbar");
  toolbar->setToolButtonStyle(Qt::ToolButtonTextBesideIcon);
  toolbar->setIconSize(QSize(18, 18));
  QStyle* st = q->style();
  actions.open_folder->setIcon(st->standardIcon(QStyle::SP_DirOpenIcon));
  actions.save->setIcon(st->standardIcon(QStyle::SP_DialogSaveButton));
  actions.undo->setIcon(st->standardIcon(QStyle::SP_ArrowBack));
  actions.redo->setIcon(st->standardIcon(QStyle::SP_ArrowForward));
  actions.prev_image->setIcon(st->standardIcon(QStyle::SP_MediaSeekBackward));
  actions.next_unfinished->setIcon(st->standardIcon(QStyle::SP_MediaSkipForward));
  // Short texts for the toolbar; menus show the full ones.
  actions.open_folder->setIconText(tr("Open"));
  actions.undo->setIconText(tr("Undo"));
  actions.redo->setIconText(tr("Redo"));
  actions.prefill->setIconText(tr("Pre-fill"));
  actions.accept_all->setIconText(tr("Accept All"));
  actions.clear_suggestions->setIconText(tr("Clear"));
  actions.measure_width->setIconText(tr("Finger Width"));
  actions.flag->setIconText(tr("Flag"));
  actions.next_unfinished->setIconText(tr("Next Unfinished"));
  actions.fit->setIconText(tr("Fit"));
  actions.actual_size->setIconText(tr("1:1"));
  actions.magnifier->setIconText(tr("Magnifier"));
  actions.compare->setIconText(tr("Compare"));
  actions.help->setIconText(tr("Keys (F1)"));
  toolbar->addAction(actions.open_folder);
  toolbar->addSeparator();
  toolbar->addAction(actions.undo);
  toolbar->addAction(actions.redo);
  toolbar->addSeparator();
  toolbar->addAction(actions.prefill);
  toolbar->addAction(actions.accept_all);
  toolbar->addAction(actions.clear_suggestions);
  toolbar->addSeparator();
  toolbar->addAction(actions.measure_width);
  toolbar->addAction(actions.flag);
  toolbar->addSeparator();
  toolbar->addAction(actions.next_unfinished);
  toolbar->addSeparator();
  toolbar->addAction(actions.fit);
  toolbar->addAction(actions.actual_size);
  toolbar->addAction(actions.magnifier);
  toolbar->addAction(actions.compare);
  auto* display = new QWidget(toolbar);
  auto* dl = new QHBoxLayout(display);
  dl->setContentsMargins(6, 0, 6, 0);
  brightness = new QSlider(Qt::Horizontal, display);
  contrast = new QSlider(Qt::Horizontal, display);
  for (QSlider* sl : {brightness, contrast}) {
    sl->setRange(-100, 100);
    sl->setFixedWidth(80);
    sl->setFocusPolicy(Qt::NoFocus);
  }
  brightness->setToolTip(tr("Brightness of the display (the image file is not changed)"));
  contrast->setToolTip(tr("Contrast of the display (the image file is not changed)"));
  auto* reset = new QToolButton(display);
  reset->setDefaultAction(actions.reset_display);
  reset->setText(tr("Reset"));
  reset->setToolButtonStyle(Qt::ToolButtonTextOnly);
  reset->setAutoRaise(true);
  reset->setFocusPolicy(Qt::NoFocus);
  dl->addWidget(new QLabel(tr("Brightness"), display));
  dl->addWidget(brightness);
  dl->addSpacing(4);
  dl->addWidget(new QLabel(tr("Contrast"), display));
  dl->addWidget(contrast);
  dl->addWidget(reset);
  toolbar->addSeparator();
  toolbar->addWidget(display);
  auto* spacer = new QWidget(toolbar);
  spacer->setSizePolicy(QSizePolicy::Expanding, QSizePolicy::Preferred);
  toolbar->addWidget(spacer);
  toolbar->addAction(actions.help);

  // Left: the images.
  model = new ImageListModel(doc, q);
  filter = new ImageFilterModel(doc, q);
  filter->setSourceModel(model);
  list = new QTreeView(q);
  list->setObjectName("labelling.imageList");
  list->setModel(filter);
  list->setRootIsDecorated(false);
  list->setUniformRowHeights(true);
  list->setAllColumnsShowFocus(true);
  list->setSelectionMode(QAbstractItemView::SingleSelection);
  list->setFocusPolicy(Qt::ClickFocus);
  list->header()->setStretchLastSection(false);
  list->header()->setSectionResizeMode(ImageListModel::NameColumn, QHeaderView::Stretch);
  list->header()->setSectionResizeMode(ImageListModel::PointsColumn, QHeaderView::ResizeToContents);
  filter_box = new QComboBox(q);
  filter_box->setObjectName("labelling.filter");
  filter_box->addItem(tr("All images"), int(ImageFilterModel::Filter::All));
  filter_box->addItem(tr("Unfinished"), int(ImageFilterModel::Filter::Unfinished));
  filter_box->addItem(tr("Not started"), int(ImageFilterModel::Filter::NotStarted));
  filter_box->addItem(tr("Partly labelled"), int(ImageFilterModel::Filter::Partial));
  filter_box->addItem(tr("Done"), int(ImageFilterModel::Filter::Done));
  filter_box->addItem(tr("Flagged"), int(ImageFilterModel::Filter::Flagged));
  filter_box->setFocusPolicy(Qt::ClickFocus);
  search = new QLineEdit(q);
  search->setObjectName("labelling.search");
  search->setPlaceholderText(tr("Find (Ctrl+F): name, subject, notes"));
  search->setClearButtonEnabled(true);
  search->installEventFilter(this);
  progress = new QLabel(q);
  auto* left = new QWidget(q);
  auto* ll = new QVBoxLayout(left);
  ll->setContentsMargins(4, 4, 0, 4);
  auto* title = new QLabel(tr("<b>Images</b>"), left);
  ll->addWidget(title);
  ll->addWidget(filter_box);
  ll->addWidget(search);
  ll->addWidget(list, 1);
  ll->addWidget(progress);

  // Centre: the canvas and a line of information under it.
  auto* centre = new QWidget(q);
  auto* cl = new QVBoxLayout(centre);
  cl->setContentsMargins(0, 4, 0, 4);
  cl->setSpacing(2);
  canvas = new LabelCanvas(centre);
  help = new HelpOverlay(q);
  info = new QLabel(centre);
  info->setTextFormat(Qt::PlainText);
  info->setSizePolicy(QSizePolicy::Ignored, QSizePolicy::Preferred);  // never widens the view
  save_label = new QLabel(centre);
  save_label->setTextFormat(Qt::RichText);
  auto* info_row = new QHBoxLayout;
  info_row->setContentsMargins(6, 0, 6, 0);
  info_row->addWidget(info, 1);
  info_row->addWidget(save_label);
  cl->addWidget(canvas, 1);
  cl->addLayout(info_row);

  // Right: points, image details, comparison.
  tabs = new QTabWidget(q);
  tabs->setObjectName("labelling.tabs");
  tabs->setFocusPolicy(Qt::NoFocus);
  auto* points_page = new QWidget(tabs);
  auto* pl = new QVBoxLayout(points_page);
  point_set_box = new QComboBox(points_page);
  point_set_box->setObjectName("labelling.pointSet");
  point_set_box->addItem(tr("MCP, PIP (thumb IP) and tip: 15 points"), int(PointSet::Project15));
  point_set_box->addItem(tr("All 21 points (DIPs, thumb CMC, wrist)"), int(PointSet::Full21));
  point_set_box->setFocusPolicy(Qt::ClickFocus);
  point_set_box->setToolTip(
      tr("The points an image needs before it counts as done, in the "
         "guided order; the others can still be placed"));
  points = new PointList(points_page);
  auto* vis_row = new QHBoxLayout;
  for (QAction* a :
       {actions.mark_visible, actions.mark_estimated, actions.mark_absent, actions.delete_point}) {
    auto* b = new QToolButton(points_page);
    b->setDefaultAction(a);
    b->setToolButtonStyle(Qt::ToolButtonTextOnly);
    b->setFocusPolicy(Qt::NoFocus);
    vis_row->addWidget(b);
  }
  vis_row->addStretch(1);
  auto* hint = new QLabel(
      tr("Click to place the point named at the cursor; the next one follows. Drag a point to "
         "move it, Ctrl+Shift+drag moves the whole hand. F pre-fills from the detector, Return "
         "accepts. F1 lists every key."),
      points_page);
  hint->setWordWrap(true);
  QPalette hp = hint->palette();
  hp.setColor(QPalette::WindowText, hp.color(QPalette::Disabled, QPalette::WindowText));
  hint->setPalette(hp);
  auto* legend = new QWidget(points_page);
  auto* lg = new QGridLayout(legend);
  lg->setContentsMargins(2, 4, 2, 4);
  lg->setHorizontalSpacing(6);
  lg->setVerticalSpacing(2);
  const QColor c = fingerColour(6);
  const QList<std::pair<QIcon, QString>> entries = {
      {LabelCanvas::legendIcon(LabelCanvas::Marker::Visible, c), tr("visible")},
      {LabelCanvas::legendIcon(LabelCanvas::Marker::Estimated, c), tr("occluded / estimated")},
      {LabelCanvas::legendIcon(LabelCanvas::Marker::Suggestion, c),
       tr("detector's suggestion (not a label yet)")},
      {LabelCanvas::legendIcon(LabelCanvas::Marker::Other, LabelCanvas::errorColour(0.1)),
       tr("compare view: the other labels, error < 0.25 / 0.5 / more FW")}};
  for (int i = 0; i < entries.size(); ++i) {
    auto* icon = new QLabel(legend);
    icon->setPixmap(entries[i].first.pixmap(22, 18));
    auto* text = new QLabel(entries[i].second, legend);
    text->setWordWrap(true);
    lg->addWidget(icon, i, 0);
    lg->addWidget(text, i, 1);
  }
  lg->setColumnStretch(1, 1);
  pl->addWidget(point_set_box);
  pl->addWidget(points, 1);
  pl->addLayout(vis_row);
  pl->addWidget(legend);
  pl->addWidget(hint);
  metadata = new MetadataPanel(tabs);
  metadata->setObjectName("labelling.metadata");
  compare = new ComparePanel(tabs);
  compare->setObjectName("labelling.compare");
  tabs->addTab(points_page, tr("Points"));
  tabs->addTab(metadata, tr("Image"));
  tabs->addTab(compare, tr("Compare"));
  comparer = new CompareController(doc, compare, canvas, q, q);
  comparer->setPrompts(prompts.get());

  splitter = new QSplitter(Qt::Horizontal, q);
  splitter->addWidget(left);
  splitter->addWidget(centre);
  splitter->addWidget(tabs);
  splitter->setStretchFactor(0, 0);
  splitter->setStretchFactor(1, 1);
  splitter->setStretchFactor(2, 0);
  splitter->setSizes({230, 760, 330});
  splitter->setChildrenCollapsible(false);

  auto* layout = new QVBoxLayout(q);
  layout->setContentsMargins(0, 0, 0, 0);
  layout->setSpacing(0);
  layout->addWidget(toolbar);
  layout->addWidget(splitter, 1);

  q->addActions(actions.all());
  q->setFocusProxy(canvas);
  buildMenus();
  connectActions();
  help->setSections(helpSections());
}

void LabellingWidget::Private::buildMenus() {
  auto menu = [this](const QString& title, const QList<QAction*>& list_of) {
    auto* m = new QMenu(title, q);
    for (QAction* a : list_of) {
      if (a)
        m->addAction(a);
      else
        m->addSeparator();
    }
    menus.append(m);
    return m;
  };
  menu(tr("&Labels"), actions.fileActions());
  menu(tr("&Edit"), actions.editActions());
  menu(tr("&Point"), actions.pointActions());
  menu(tr("&Go"), actions.goActions());
  menu(tr("&View"), actions.viewActions());
}

QList<HelpOverlay::Section> LabellingWidget::Private::helpSections() const {
  const auto& a = actions;
  QList<HelpOverlay::Section> s;
  HelpOverlay::Section mouse;
  mouse.title = tr("Mouse");
  mouse.rows = {{tr("Click"), tr("place the point named at the cursor")},
                {tr("Drag a point"), tr("move that point only")},
                {tr("Ctrl+Shift+drag"), tr("move the whole hand")},
                {tr("Drag a suggestion"), tr("accept it where you drop it")},
                {tr("Double-click suggestion"), tr("accept it")},
                {tr("Drag elsewhere, middle"), tr("pan")},
                {tr("Wheel"), tr("zoom at the cursor")},
                {tr("Right-click"), tr("point menu")},
                {tr("Arrow keys"), tr("nudge the current point (Shift: ×10)")}};
  s << mouse;
  s << HelpOverlay::fromActions(
      tr("Points"),
      {a.next_point, a.prev_point, a.finger[0], a.finger[1], a.finger[2], a.finger[3], a.finger[4],
       a.joint_mcp, a.joint_pip, a.joint_dip, a.joint_tip, a.thumb_cmc, a.wrist});
  s << HelpOverlay::fromActions(tr("Visibility"),
                                {a.mark_visible, a.mark_estimated, a.mark_absent, a.delete_point});
  s << HelpOverlay::fromActions(
      tr("Detector"), {a.prefill, a.accept_suggestion, a.accept_all, a.clear_suggestions});
  s << HelpOverlay::fromActions(tr("Images"), {a.prev_image, a.next_image, a.next_unfinished,
                                               a.prev_unfinished, a.find, a.flag});
  s << HelpOverlay::fromActions(
      tr("Edit"), {a.undo, a.redo, a.measure_width, a.save, a.save_as, a.open_folder});
  s << HelpOverlay::fromActions(tr("View"), {a.zoom_in, a.zoom_out, a.fit, a.actual_size,
                                             a.magnifier, a.names, a.compare, a.help});
  return s;
}

void LabellingWidget::Private::connectActions() {
  auto on = [this](QAction* a, auto fn) { QObject::connect(a, &QAction::triggered, this, fn); };
  on(actions.open_folder, [this] { openFolderDialog(); });
  on(actions.open_labels, [this] { openLabelsDialog(); });
  on(actions.new_labels, [this] { newLabelsDialog(); });
  on(actions.save, [this] { doc->save(true); });
  on(actions.save_as, [this] { saveAsDialog(); });
  on(actions.import_coco, [this] { importDialog(); });
  on(actions.export_coco, [this] { exportCocoDialog(); });
  on(actions.export_csv, [this] { exportCsvDialog(); });
  on(actions.prefill, [this] { prefill(); });
  on(actions.accept_suggestion, [this] { acceptSuggestion(canvas->currentPoint(), std::nullopt); });
  on(actions.accept_all, [this] { acceptAll(); });
  on(actions.clear_suggestions, [this] { clearSuggestions(); });
  QObject::connect(actions.auto_prefill, &QAction::toggled, this, [this] { saveSettings(); });
  on(actions.measure_width, [this] {
    if (!editable()) return;
    canvas->setMode(LabelCanvas::Mode::MeasureWidth);
    canvas->setFocus();
    say(
        tr("Finger width: click one edge of the middle finger across its PIP, then the other "
           "(Esc cancels)"));
  });
  QObject::connect(actions.flag, &QAction::triggered, this, [this](bool on_) {
    edit([&](ImageState& s) { s.labels.flagged = on_; },
         on_ ? tr("Flag for review") : tr("Remove review flag"));
  });
  on(actions.copy_previous, [this] { copyPrevious(); });
  on(actions.next_point, [this] { cyclePoint(1); });
  on(actions.prev_point, [this] { cyclePoint(-1); });
  for (int f = 0; f < 5; ++f) on(actions.finger[f], [this, f] { jumpFinger(f); });
  on(actions.joint_mcp, [this] { jumpJoint(core::JointKind::Mcp); });
  on(actions.joint_pip, [this] { jumpJoint(core::JointKind::Pip); });
  on(actions.joint_dip, [this] { jumpJoint(core::JointKind::Dip); });
  on(actions.joint_tip, [this] { jumpJoint(core::JointKind::Tip); });
  on(actions.wrist, [this] { setCurrent(0); });
  on(actions.thumb_cmc, [this] { setCurrent(1); });
  on(actions.mark_visible, [this] { markVisibility(2); });
  on(actions.mark_estimated, [this] { markVisibility(1); });
  on(actions.mark_absent, [this] { markAbsent(); });
  on(actions.delete_point, [this] { deletePoint(); });
  on(actions.prev_image, [this] { navigate(-1, false); });
  on(actions.next_image, [this] { navigate(1, false); });
  on(actions.next_unfinished, [this] { navigate(1, true); });
  on(actions.prev_unfinished, [this] { navigate(-1, true); });
  on(actions.find, [this] {
    search->setFocus();
    search->selectAll();
  });
  on(actions.zoom_in, [this] { canvas->zoomIn(); });
  on(actions.zoom_out, [this] { canvas->zoomOut(); });
  on(actions.fit, [this] { canvas->fitToWindow(); });
  on(actions.actual_size, [this] { canvas->actualSize(); });
  QObject::connect(actions.magnifier, &QAction::toggled, this, [this](bool v) {
    canvas->setMagnifierEnabled(v);
    saveSettings();
  });
  QObject::connect(actions.names, &QAction::toggled, this, [this](bool v) {
    canvas->setShowNames(v);
    saveSettings();
  });
  QObject::connect(actions.compare, &QAction::toggled, this, [this](bool v) {
    if (v) tabs->setCurrentWidget(compare);
    comparer->setActive(v);
  });
  on(actions.reset_display, [this] {
    brightness->setValue(0);
    contrast->setValue(0);
  });
  QObject::connect(actions.help, &QAction::toggled, this, [this](bool v) { toggleHelp(v); });

  // Document.
  QObject::connect(doc, &LabelDocument::opened, this, [this] {
    model->refreshAll();
    row = -1;
    detections.clear();
    prefill_jobs.clear();
    compare_jobs.clear();
    const int first = doc->rowCount() > 0 ? 0 : -1;
    // Start at the first image that is not done: where the annotator left off.
    int start = first;
    for (int r = 0; r < doc->rowCount(); ++r)
      if (doc->onDisk(r) && doc->status(r) != ImageStatus::Done) {
        start = r;
        break;
      }
    showRow(start);
    refreshTitle();
  });
  QObject::connect(doc, &LabelDocument::imageChanged, this, [this](int r) {
    model->refreshRow(r);
    if (r == row) refresh();
    refreshInfo();
  });
  QObject::connect(doc, &LabelDocument::navigateTo, this, [this](int r) {
    if (r != row) showRow(r);
  });
  QObject::connect(doc, &LabelDocument::saveStatusChanged, this, [this] {
    refreshInfo();
    refreshTitle();
    emit q->saveStateChanged(doc->isSaved());
  });
  QObject::connect(doc, &LabelDocument::message, this, [this](const QString& m) { say(m); });
  QObject::connect(runner, &DetectorRunner::finished, this,
                   [this](int job, const QString& tag, const core::DetectionResult& r,
                          const QString& problem) { onDetection(job, tag, r, problem); });

  // List and filter.
  QObject::connect(list->selectionModel(), &QItemSelectionModel::currentRowChanged, this,
                   [this](const QModelIndex& current) {
                     if (!current.isValid()) return;
                     const int r = filter->mapToSource(current).row();
                     if (r != row) showRow(r);
                   });
  QObject::connect(filter_box, &QComboBox::currentIndexChanged, this, [this] {
    filter->setFilter(static_cast<ImageFilterModel::Filter>(filter_box->currentData().toInt()));
    selectInList(row);
    saveSettings();
  });
  QObject::connect(search, &QLineEdit::textChanged, this, [this](const QString& t) {
    filter->setText(t);
    selectInList(row);
  });
  QObject::connect(point_set_box, &QComboBox::currentIndexChanged, this, [this] {
    doc->setPointSet(static_cast<PointSet>(point_set_box->currentData().toInt()));
    points->setPointSet(doc->pointSet());
    canvas->setPointSet(doc->pointSet());
    model->refreshAll();
    selectInList(row);
    refresh();
    saveSettings();
  });

  // Canvas.
  QObject::connect(canvas, &LabelCanvas::placeRequested, this,
                   [this](int k, QPointF p, int v) { place(k, p, v); });
  QObject::connect(canvas, &LabelCanvas::moveRequested, this,
                   [this](int k, QPointF p) { move(k, p, false); });
  QObject::connect(canvas, &LabelCanvas::nudgeRequested, this,
                   [this](int k, QPointF p) { move(k, p, true); });
  QObject::connect(canvas, &LabelCanvas::suggestionMoved, this,
                   [this](int k, QPointF p) { acceptSuggestion(k, p); });
  QObject::connect(canvas, &LabelCanvas::suggestionAcceptRequested, this,
                   [this](int k) { acceptSuggestion(k, std::nullopt); });
  QObject::connect(canvas, &LabelCanvas::handMoveRequested, this,
                   [this](QPointF d_) { moveHand(d_); });
  QObject::connect(canvas, &LabelCanvas::pointClicked, this, [this](int k) { setCurrent(k); });
  QObject::connect(canvas, &LabelCanvas::widthMeasured, this,
                   [this](QPointF a, QPointF b) { setWidth(a, b); });
  QObject::connect(canvas, &LabelCanvas::measureCancelled, this,
                   [this] { say(tr("Finger width measurement cancelled")); });
  QObject::connect(canvas, &LabelCanvas::contextMenuRequested, this,
                   [this](int k, QPoint g) { contextMenu(k, g); });
  QObject::connect(canvas, &LabelCanvas::nothingToPlace, this, [this] {
    say(
        tr("Every point is placed. Select a point (keys or list) to place it again, drag a point "
           "to move it, or press N for the next unfinished image."));
  });
  QObject::connect(canvas, &LabelCanvas::viewChanged, this, [this] { refreshInfo(); });
  QObject::connect(canvas, &LabelCanvas::cursorMoved, this, [this](QPointF p, bool inside) {
    cursor_px = p;
    cursor_inside = inside;
    refreshInfo();
  });
  QObject::connect(brightness, &QSlider::valueChanged, this, [this] {
    canvas->setBrightnessContrast(brightness->value(), contrast->value());
  });
  QObject::connect(contrast, &QSlider::valueChanged, this, [this] {
    canvas->setBrightnessContrast(brightness->value(), contrast->value());
  });

  // Side panels.
  QObject::connect(points, &PointList::pointChosen, this, [this](int k) {
    setCurrent(k);
    canvas->setFocus();
  });
  QObject::connect(metadata, &MetadataPanel::subjectEdited, this, [this](const QString& t) {
    edit([&](ImageState& s) { s.labels.subject_id = fromQ(t); }, tr("Set subject code"));
  });
  QObject::connect(metadata, &MetadataPanel::handEdited, this, [this](const QString& t) {
    edit([&](ImageState& s) { s.labels.hand = fromQ(t); }, tr("Set hand side"));
  });
  QObject::connect(metadata, &MetadataPanel::tableEdited, this, [this](const QString& t) {
    edit([&](ImageState& s) { s.labels.table = fromQ(t); }, tr("Set table colour"));
  });
  QObject::connect(metadata, &MetadataPanel::backgroundEdited, this, [this](const QString& t) {
    detections.remove(doc->fileName(row));
    edit([&](ImageState& s) { s.labels.background = fromQ(t); }, tr("Set background frame"));
  });
  QObject::connect(metadata, &MetadataPanel::notesEdited, this, [this](const QString& t) {
    edit(
        [&](ImageState& s) {
          s.labels.notes = t.isEmpty() ? std::nullopt : std::optional(t.toStdString());
        },
        tr("Edit notes"), kNotesMerge);
  });
  QObject::connect(metadata, &MetadataPanel::flaggedEdited, this, [this](bool f) {
    edit([&](ImageState& s) { s.labels.flagged = f; },
         f ? tr("Flag for review") : tr("Remove review flag"));
  });
  QObject::connect(metadata, &MetadataPanel::measureWidthRequested, actions.measure_width,
                   &QAction::trigger);
  QObject::connect(metadata, &MetadataPanel::clearWidthRequested, this, [this] {
    edit(
        [&](ImageState& s) {
          s.labels.finger_width_px.reset();
          s.labels.finger_width_line.reset();
          s.labels.extra_annotation.erase("finger_width_px");
        },
        tr("Clear finger width"));
  });
  QObject::connect(metadata, &MetadataPanel::browseBackgroundRequested, this,
                   [this] { browseBackground(); });
  QObject::connect(metadata, &MetadataPanel::copyFromPreviousRequested, this,
                   [this] { copyPrevious(); });
  QObject::connect(metadata, &MetadataPanel::editingDone, this, [this] { canvas->setFocus(); });
  QObject::connect(comparer, &CompareController::changed, this, [this] { updateComparison(); });
  QObject::connect(comparer, &CompareController::detectionWanted, this,
                   [this] { startCompareDetection(); });
  QObject::connect(comparer, &CompareController::message, this,
                   [this](const QString& m) { say(m); });
  QObject::connect(compare, &ComparePanel::pointChosen, this, [this](int k) { setCurrent(k); });
}

void LabellingWidget::Private::loadSettings() {
  loading = true;
  QSettings s;
  const bool full = s.value(keys::kLabellingPointSet).toString() == QLatin1String("full21");
  point_set_box->setCurrentIndex(full ? 1 : 0);
  doc->setPointSet(full ? PointSet::Full21 : PointSet::Project15);
  points->setPointSet(doc->pointSet());
  canvas->setPointSet(doc->pointSet());
  actions.magnifier->setChecked(s.value(keys::kLabellingMagnifier, true).toBool());
  actions.names->setChecked(s.value(keys::kLabellingPointNames, true).toBool());
  canvas->setMagnifierEnabled(actions.magnifier->isChecked());
  canvas->setShowNames(actions.names->isChecked());
  actions.auto_prefill->setChecked(s.value(keys::kLabellingAutoPrefill, false).toBool());
  const int f = filter_box->findData(s.value(keys::kLabellingFilter, 0).toInt());
  filter_box->setCurrentIndex(std::max(0, f));
  const QByteArray split = s.value(keys::kLabellingSplitter).toByteArray();
  if (!split.isEmpty()) splitter->restoreState(split);
  loading = false;
}

void LabellingWidget::Private::saveSettings() const {
  if (loading) return;
  QSettings s;
  s.setValue(keys::kLabellingPointSet, doc->pointSet() == PointSet::Full21
                                           ? QStringLiteral("full21")
                                           : QStringLiteral("project15"));
  s.setValue(keys::kLabellingMagnifier, actions.magnifier->isChecked());
  s.setValue(keys::kLabellingPointNames, actions.names->isChecked());
  s.setValue(keys::kLabellingAutoPrefill, actions.auto_prefill->isChecked());
  s.setValue(keys::kLabellingFilter, filter_box->currentData().toInt());
  s.setValue(keys::kLabellingSplitter, splitter->saveState());
}

// ------------------------------------------------------------------------------------ state

int LabellingWidget::Private::nextUndecided(int after) const {
  return row < 0 ? -1 : labelling::nextUndecided(state().labels, pointSet(), after);
}

std::vector<int> LabellingWidget::Private::cycleOrder() const {
  std::vector<int> order = guidedOrder(pointSet());
  for (int k = 0; k < core::kHandKeypointCount; ++k)
    if (!inPointSet(pointSet(), k)) order.push_back(k);
  return order;
}

void LabellingWidget::Private::setCurrent(int k) {
  canvas->setCurrentPoint(k);
  points->setCurrentPoint(k);
  updateActionStates();
  if (k >= 0 && (canvas->mode() != LabelCanvas::Mode::Place))
    canvas->setMode(LabelCanvas::Mode::Place);
  placement_visibility = 2;
  canvas->setPlacementVisibility(2);
  if (k >= 0) {
    const core::LabelledPoint p = state().labels.keypoints[k];
    hint(p.labelled() ? tr("%1 selected: drag it, click to place it again, or use V / O / X / Del")
                            .arg(pointDisplayName(k))
                      : tr("Place %1").arg(pointDisplayName(k)));
  }
}

void LabellingWidget::Private::refresh() {
  const ImageState s = state();
  canvas->setLabels(s.labels, s.suggestions);
  points->setState(s.labels, s.suggestions);
  const int total = pointSetSize(pointSet());
  canvas->setProgress(decidedCount(s.labels, pointSet()), total);
  QString info_text;
  if (row >= 0) {
    info_text = QStringLiteral("%1\n%2").arg(QDir::toNativeSeparators(doc->imagePath(row)));
    info_text = info_text.arg(image_ok ? tr("%1 × %2 px").arg(image.cols).arg(image.rows)
                                       : tr("cannot be read"));
  }
  metadata->setLabels(s.labels, info_text, editable());
  updateActionStates();
  if (actions.compare->isChecked()) updateComparison();
  refreshInfo();
}

void LabellingWidget::Private::updateActionStates() {
  const ImageState s = state();
  const int sugg = labelling::suggestionCount(s.suggestions);
  actions.accept_all->setEnabled(editable() && sugg > 0);
  actions.clear_suggestions->setEnabled(editable() && sugg > 0);
  const int cur = canvas->currentPoint();
  actions.accept_suggestion->setEnabled(editable() && cur >= 0 && s.suggestions[cur].has_value());
  actions.flag->setChecked(s.labels.flagged);
  for (QAction* a :
       {actions.prefill, actions.measure_width, actions.flag, actions.mark_visible,
        actions.mark_estimated, actions.mark_absent, actions.delete_point, actions.copy_previous})
    a->setEnabled(editable());
  for (QAction* a : {actions.save, actions.save_as, actions.new_labels, actions.import_coco,
                     actions.export_coco, actions.export_csv})
    a->setEnabled(doc->isOpen());
}

void LabellingWidget::Private::refreshInfo() {
  int done = 0;
  for (int r = 0; r < doc->rowCount(); ++r)
    if (doc->status(r) == ImageStatus::Done) ++done;
  progress->setText(doc->isOpen() ? tr("%1 of %2 images done").arg(done).arg(doc->rowCount())
                                  : QString());
  QStringList parts;
  if (row >= 0) {
    parts << doc->fileName(row);
    parts << tr("%1/%2 points").arg(doc->decided(row)).arg(pointSetSize(pointSet()));
    parts << tr("zoom %1%").arg(std::lround(canvas->zoom() * 100));
    if (cursor_inside)
      parts << tr("x %1  y %2").arg(cursor_px.x(), 0, 'f', 2).arg(cursor_px.y(), 0, 'f', 2);
  }
  info->setText(parts.join(QStringLiteral("   ·   ")));
  const QString status = doc->saveStatusText();
  const QString file =
      doc->labelsPath().isEmpty() ? tr("no labels file") : QFileInfo(doc->labelsPath()).fileName();
  if (!doc->isOpen())
    save_label->clear();
  else if (doc->isSaved())
    save_label->setText(QStringLiteral("<span style='color:#2e7d32'>&#10003; %1</span>")
                            .arg(tr("saved: %1").arg(file).toHtmlEscaped()));
  else
    save_label->setText(QStringLiteral("<span style='color:#c62828'><b>&#9888; %1</b></span>")
                            .arg(tr("not saved").toHtmlEscaped()));
  save_label->setToolTip(status);
}

void LabellingWidget::Private::refreshTitle() {
  QString t;
  if (row >= 0) t = doc->fileName(row);
  const QString labels_name =
      doc->labelsPath().isEmpty() ? tr("no labels file") : QFileInfo(doc->labelsPath()).fileName();
  if (doc->isOpen()) t += QStringLiteral(" – ") + labels_name;
  if (!doc->isSaved()) t += QStringLiteral(" *");
  emit q->titleChanged(t);
}

int LabellingWidget::Private::proxyRow(int source_row) const {
  if (source_row < 0) return -1;
  return filter->mapFromSource(model->index(source_row, 0)).row();
}

void LabellingWidget::Private::selectInList(int source_row) {
  if (source_row < 0) return;
  const QModelIndex idx = filter->mapFromSource(model->index(source_row, 0));
  if (!idx.isValid()) return;
  QSignalBlocker block(list->selectionModel());
  list->selectionModel()->setCurrentIndex(
      idx, QItemSelectionModel::ClearAndSelect | QItemSelectionModel::Rows);
  list->scrollTo(idx);
}

void LabellingWidget::Private::showRow(int r) {
  metadata->commitPending();
  canvas->showMessage({}, 0);  // a message about the previous image is stale now
  row = r;
  filter->setPinnedRow(r);
  selectInList(r);
  image.release();
  image_ok = false;
  canvas->setMode(LabelCanvas::Mode::Place);
  if (r < 0) {
    canvas->setImage({}, doc->isOpen() ? tr("This folder has no images.") : QString());
    canvas->setLabels({}, {});
  } else {
    QString problem;
    try {
      image = core::loadImage(QFile::encodeName(doc->imagePath(r)).toStdString());
      image_ok = true;
    } catch (const core::Error& e) {
      problem = tr("This image cannot be read, so it cannot be labelled:\n%1")
                    .arg(QString::fromStdString(e.what()));
    }
    if (image_ok) {
      doc->setImageSize(r, image.cols, image.rows);
      canvas->setImage(toQImage(image));
    } else {
      canvas->setImage({}, problem);
    }
  }
  placement_visibility = 2;
  refresh();
  setCurrent(image_ok ? firstUndecided() : -1);
  refresh();
  refreshTitle();
  if (image_ok && actions.auto_prefill->isChecked() && state().labels.labelledCount() == 0 &&
      labelling::suggestionCount(state().suggestions) == 0)
    prefill();
}

// ------------------------------------------------------------------------------------ edits

void LabellingWidget::Private::edit(const std::function<void(ImageState&)>& change,
                                    const QString& text, int merge) {
  if (!editable()) return;
  ImageState s = state();
  change(s);
  s.labels.has_annotation = s.labels.has_annotation || s.labels.labelledCount() > 0;
  doc->edit(row, s, text, merge);
}

void LabellingWidget::Private::place(int k, QPointF pos, int visibility) {
  if (!editable() || k < 0) return;
  const bool again = state().labels.keypoints[k].labelled();
  edit(
      [&](ImageState& s) {
        placePoint(s, k, {pos.x(), pos.y()}, visibility);
      },
      again ? tr("Move %1").arg(pointDisplayName(k)) : tr("Place %1").arg(pointDisplayName(k)));
  const int next = nextUndecided(k);
  setCurrent(next);
  if (next < 0)
    say(tr("All %1 points placed. N: next unfinished image.").arg(pointSetSize(pointSet())));
}

void LabellingWidget::Private::move(int k, QPointF pos, bool nudge) {
  if (!editable() || k < 0) return;
  edit(
      [&](ImageState& s) {
        movePoint(s, k, {pos.x(), pos.y()});
      },
      tr("Move %1").arg(pointDisplayName(k)), nudge ? kNudgeMerge + k : -1);
  if (canvas->currentPoint() != k) setCurrent(k);
}

void LabellingWidget::Private::acceptSuggestion(int k, std::optional<QPointF> at) {
  if (!editable() || k < 0) return;
  const std::optional<cv::Point2d> where =
      at ? std::optional(cv::Point2d(at->x(), at->y())) : std::nullopt;
  ImageState s = state();
  if (!labelling::acceptSuggestion(s, k, where)) return;
  doc->edit(row, s,
            at ? tr("Place %1 from its suggestion").arg(pointDisplayName(k))
               : tr("Accept the suggestion for %1").arg(pointDisplayName(k)));
  // On to the next point that still has a suggestion, else the next to place.
  const int next = nextSuggested(state(), pointSet(), k);
  setCurrent(next >= 0 ? next : nextUndecided(k));
}

void LabellingWidget::Private::acceptAll() {
  if (!editable()) return;
  ImageState s = state();
  const int n = acceptAllSuggestions(s);
  if (n == 0) return;
  doc->edit(row, s, tr("Accept %n suggestion(s)", "", n));
  setCurrent(firstUndecided());
  say(tr("%n suggestion(s) accepted: drag any point that is off, then N for the next image", "",
         n));
}

void LabellingWidget::Private::clearSuggestions() {
  if (labelling::suggestionCount(state().suggestions) == 0) return;
  edit([](ImageState& s) { s.suggestions = {}; }, tr("Clear suggestions"));
}

void LabellingWidget::Private::deletePoint() {
  const int k = canvas->currentPoint();
  if (!editable() || k < 0) return;
  const core::ImageLabels l = state().labels;
  if (!l.keypoints[k].labelled() && !l.absent[k]) return;
  edit([&](ImageState& s) { labelling::deletePoint(s, k); },
       tr("Delete %1").arg(pointDisplayName(k)));
  setCurrent(k);
}

void LabellingWidget::Private::markVisibility(int v) {
  const int k = canvas->currentPoint();
  if (!editable() || k < 0) return;
  if (!state().labels.keypoints[k].labelled()) {
    // Not placed yet: the next click places it with this visibility.
    placement_visibility = v;
    canvas->setPlacementVisibility(v);
    say(v == 1 ? tr("The next click places %1 as occluded / estimated").arg(pointDisplayName(k))
               : tr("The next click places %1 as visible").arg(pointDisplayName(k)));
    return;
  }
  edit([&](ImageState& s) { s.labels.keypoints[k].visibility = v; },
       v == 1 ? tr("Mark %1 estimated").arg(pointDisplayName(k))
              : tr("Mark %1 visible").arg(pointDisplayName(k)));
}

void LabellingWidget::Private::markAbsent() {
  const int k = canvas->currentPoint();
  if (!editable() || k < 0) return;
  const bool was = state().labels.absent[k];
  edit([&](ImageState& s) { toggleAbsent(s, k); },
       was ? tr("%1 no longer absent").arg(pointDisplayName(k))
           : tr("Mark %1 absent").arg(pointDisplayName(k)));
  setCurrent(was ? k : nextUndecided(k));
}

void LabellingWidget::Private::moveHand(QPointF delta) {
  if (!editable()) return;
  edit(
      [&](ImageState& s) {
        labelling::moveHand(s, {delta.x(), delta.y()}, image.size());
      },
      tr("Move the whole hand"));
}

void LabellingWidget::Private::setWidth(QPointF a, QPointF b) {
  canvas->setMode(LabelCanvas::Mode::Place);
  if (std::hypot(b.x() - a.x(), b.y() - a.y()) < 1.0) {
    say(tr("The two clicks are too close: measure the finger width again (W)"));
    return;
  }
  double w = 0;
  edit(
      [&](ImageState& s) {
        w = setFingerWidth(s, {a.x(), a.y()}, {b.x(), b.y()});
      },
      tr("Measure finger width"));
  say(tr("Finger width %1 px").arg(w, 0, 'f', 1));
}

void LabellingWidget::Private::copyPrevious() {
  if (!editable()) return;
  for (int r = row - 1; r >= 0; --r) {
    const ImageState prev = doc->state(r);
    const auto& p = prev.labels;
    if (!p.subject_id && !p.hand && !p.table && !p.background) continue;
    edit(
        [&](ImageState& s) {
          s.labels.subject_id = p.subject_id;
          s.labels.hand = p.hand;
          s.labels.table = p.table;
          s.labels.background = p.background;
        },
        tr("Copy metadata from %1").arg(doc->fileName(r)));
    detections.remove(doc->fileName(row));
    return;
  }
  say(tr("No earlier image has metadata to copy"));
}

// ------------------------------------------------------------------------------------ commands

void LabellingWidget::Private::navigate(int step, bool unfinished_only) {
  const int n = filter->rowCount();
  if (n == 0) return;
  int pos = proxyRow(row);
  for (int i = 0; i < n; ++i) {
    pos = pos < 0 ? (step > 0 ? 0 : n - 1) : pos + step;
    if (!unfinished_only && (pos < 0 || pos >= n)) {
      say(step > 0 ? tr("This is the last image") : tr("This is the first image"));
      return;
    }
    pos = (pos + n) % n;
    const int r = filter->mapToSource(filter->index(pos, 0)).row();
    if (r == row && unfinished_only) break;
    if (!unfinished_only || (doc->onDisk(r) && doc->status(r) != ImageStatus::Done)) {
      showRow(r);
      return;
    }
  }
  say(tr("Every image in the list is done"));
}

void LabellingWidget::Private::jumpFinger(int finger) {
  core::JointKind kind = core::JointKind::Mcp;
  const int cur = canvas->currentPoint();
  if (cur >= 0 && !jointKindOf(cur, &kind)) kind = core::JointKind::Mcp;
  int k = keypointOf(static_cast<core::Finger>(finger), kind);
  if (k < 0) k = keypointOf(static_cast<core::Finger>(finger), core::JointKind::Pip);
  setCurrent(k);
}

void LabellingWidget::Private::jumpJoint(core::JointKind kind) {
  int finger = fingerOf(canvas->currentPoint());
  if (finger < 0) finger = 0;
  const int k = keypointOf(static_cast<core::Finger>(finger), kind);
  if (k < 0) {
    say(tr("The thumb has no DIP joint"));
    return;
  }
  setCurrent(k);
}

void LabellingWidget::Private::cyclePoint(int step) {
  const auto order = cycleOrder();
  const int n = static_cast<int>(order.size());
  int i = -1;
  for (int j = 0; j < n; ++j)
    if (order[j] == canvas->currentPoint()) i = j;
  if (i < 0) i = step > 0 ? -1 : 0;
  setCurrent(order[((i + step) % n + n) % n]);
}

void LabellingWidget::Private::prefill() {
  if (!editable()) return;
  const QString name = doc->fileName(row);
  if (detections.contains(name)) {
    applySuggestions(row, detections[name], {});
    return;
  }
  if (prefill_jobs.contains(name)) return;
  QString problem;
  const QString bg = doc->backgroundPath(row, &problem);
  if (!problem.isEmpty()) say(tr("Pre-fill without a background frame: %1").arg(problem));
  prefill_jobs[name] = runner->start(name, image, bg);
  if (problem.isEmpty())
    say(bg.isEmpty() ? tr("Running the detector…")
                     : tr("Running the detector with the background frame %1…")
                           .arg(QFileInfo(bg).fileName()));
}

void LabellingWidget::Private::onDetection(int job, const QString& tag,
                                           const core::DetectionResult& r, const QString& problem) {
  const int target = doc->rowOf(tag);
  const bool for_prefill = prefill_jobs.value(tag, -1) == job;
  const bool for_compare = compare_jobs.value(tag, -1) == job;
  if (for_prefill) prefill_jobs.remove(tag);
  if (for_compare) compare_jobs.remove(tag);
  if (target < 0 || (!for_prefill && !for_compare)) return;  // another dataset meanwhile
  if (problem.isEmpty() || r.hasJoints()) detections[tag] = r;
  if (for_prefill) applySuggestions(target, r, problem);
  if (for_compare && target == row) updateComparison();
}

void LabellingWidget::Private::applySuggestions(int target, const core::DetectionResult& r,
                                                const QString& problem) {
  if (!r.hasJoints()) {
    QString why = problem.isEmpty() ? reasonsText(r) : problem;
    say(tr("The detector found no joints in %1%2")
            .arg(doc->fileName(target), why.isEmpty() ? QString() : QStringLiteral(": ") + why));
    return;
  }
  ImageState s = doc->state(target);
  s.suggestions = suggestionsFromDetection(r, s.labels, doc->pointSet());
  const int n = labelling::suggestionCount(s.suggestions);
  if (n == 0) {
    say(tr("Nothing to suggest: every point the detector found is already placed"));
    return;
  }
  doc->edit(target, s, tr("Pre-fill from the detector"));
  QString text = tr("%n suggestion(s) from the detector on %1: Return accepts all, A the current "
                    "one; drag one to move it, Shift+Del clears them",
                    "", n)
                     .arg(doc->fileName(target));
  if (r.status == core::Status::Rejected && !r.reasons.empty())
    text += tr(" (the detector was unsure: %1)").arg(reasonsText(r));
  say(text);
  if (target == row) {
    const int cur = canvas->currentPoint();
    if (cur < 0 || !state().suggestions[cur]) setCurrent(firstUndecided());
    refresh();
  }
}

void LabellingWidget::Private::updateComparison() {
  const QString name = doc->fileName(row);
  const auto it = detections.constFind(name);
  comparer->update(image_ok ? row : -1, pointSet(), it == detections.constEnd() ? nullptr : &*it);
}

void LabellingWidget::Private::startCompareDetection() {
  const QString name = doc->fileName(row);
  if (!image_ok || compare_jobs.contains(name)) return;
  compare_jobs[name] = runner->start(name, image, doc->backgroundPath(row));
}

void LabellingWidget::Private::openFolderDialog() {
  QSettings s;
  const QString start =
      doc->isOpen() ? doc->rootDir() : s.value(keys::kLabellingLastFolder).toString();
  const QString dir = prompts->folder(q, tr("Open Image Folder"), start);
  if (!dir.isEmpty()) q->openDataset(dir);
}

void LabellingWidget::Private::openLabelsDialog() {
  QSettings s;
  const QString start =
      doc->isOpen() ? doc->rootDir() : s.value(keys::kLabellingLastFolder).toString();
  const QString file =
      prompts->openFile(q, tr("Open Labels File"), start, tr("COCO keypoints (*.json)"));
  if (!file.isEmpty()) q->openDataset(file);
}

void LabellingWidget::Private::newLabelsDialog() {
  if (!doc->isOpen() || !doc->maybeClose()) return;
  const QString file = prompts->saveFile(q, tr("New Labels File"), doc->suggestedNewLabelsFile(),
                                         tr("COCO keypoints (*.json)"));
  if (file.isEmpty()) return;
  if (doc->createLabelsFile(file))
    say(tr("New labels file %1: metadata copied, no points").arg(QDir::toNativeSeparators(file)));
}

void LabellingWidget::Private::saveAsDialog() {
  if (!doc->isOpen()) return;
  const QString file = prompts->saveFile(q, tr("Save Labels As"), doc->suggestedNewLabelsFile(),
                                         tr("COCO keypoints (*.json)"));
  if (!file.isEmpty()) doc->saveAs(file);
}

void LabellingWidget::Private::importDialog() {
  const QString file = prompts->openFile(q, tr("Import COCO Keypoints"), doc->rootDir(),
                                         tr("COCO keypoints (*.json)"));
  if (!file.isEmpty()) doc->importCoco(file);
}

void LabellingWidget::Private::exportCocoDialog() {
  const QString file =
      prompts->saveFile(q, tr("Export COCO Keypoints"),
                        QDir(doc->rootDir()).filePath("labels-export.json"), tr("JSON (*.json)"));
  if (!file.isEmpty()) doc->exportCoco(file);
}

void LabellingWidget::Private::exportCsvDialog() {
  const QString file = prompts->saveFile(
      q, tr("Export CSV"), QDir(doc->rootDir()).filePath("labels.csv"), tr("CSV (*.csv)"));
  if (!file.isEmpty()) doc->exportCsv(file);
}

void LabellingWidget::Private::browseBackground() {
  const QString file = prompts->openFile(q, tr("Empty-Table Frame"), doc->rootDir(),
                                         tr("Images (*.png *.jpg *.jpeg *.bmp *.tif *.tiff)"));
  if (file.isEmpty()) return;
  // Stored relative to the labels file's folder when it lies below it, as the datasets do.
  const QString rel = QDir(doc->rootDir()).relativeFilePath(file);
  const QString stored = rel.startsWith(QLatin1String("..")) ? file : rel;
  detections.remove(doc->fileName(row));
  edit([&](ImageState& s) { s.labels.background = stored.toStdString(); },
       tr("Set background frame"));
}

void LabellingWidget::Private::contextMenu(int k, QPoint global) {
  if (!editable()) return;
  QMenu menu(q);
  if (k >= 0) {
    setCurrent(k);
    menu.addSection(pointDisplayName(k));
    if (state().suggestions[k]) menu.addAction(actions.accept_suggestion);
    menu.addAction(actions.mark_visible);
    menu.addAction(actions.mark_estimated);
    menu.addAction(actions.mark_absent);
    menu.addAction(actions.delete_point);
    menu.addSeparator();
  }
  menu.addAction(actions.prefill);
  menu.addAction(actions.accept_all);
  menu.addAction(actions.clear_suggestions);
  menu.addSeparator();
  menu.addAction(actions.measure_width);
  menu.addAction(actions.fit);
  menu.exec(global);
}

void LabellingWidget::Private::toggleHelp(bool on) {
  if (on) {
    help->setSections(helpSections());
    help->setGeometry(q->rect());
    help->raise();
    help->show();
  } else {
    help->hide();
  }
}

// ------------------------------------------------------------------------------------ public

LabellingWidget::LabellingWidget(QWidget* parent)
    : QWidget(parent), d(std::make_unique<Private>(this)) {
  d->build();
  d->loadSettings();
  d->refresh();
  d->help->installEventFilter(d.get());
  // The overlay hides itself on a click; keep the action's check state in step.
  connect(d->doc->undoStack(), &QUndoStack::indexChanged, this, [this] { d->refreshTitle(); });
}

LabellingWidget::~LabellingWidget() {
  d->metadata->commitPending();
  d->saveSettings();
  // The document writes a change made in the last event-loop turn, while everything it needs
  // still exists.
  // The views go first: the models they read from and the document behind them go after; the
  // document's signals are cut so that nothing reacts to its teardown.
  d->doc->undoStack()->disconnect();
  d->doc->disconnect();
  delete d->splitter;
  delete d->filter;
  delete d->model;
  delete d->doc;
  delete d->runner;
}

bool LabellingWidget::openDataset(const QString& path, const QString& labels_file) {
  if (!d->doc->maybeClose()) return false;
  d->comparer->reset();
  if (!d->doc->open(path, labels_file)) return false;
  QSettings().setValue(keys::kLabellingLastFolder, d->doc->rootDir());
  emit statusMessage(tr("%n image(s) in %1", "", d->doc->rowCount())
                         .arg(QDir::toNativeSeparators(d->doc->imagesDir())));
  return true;
}

QString LabellingWidget::imagesFolder() const {
  return d->doc->imagesDir();
}

QString LabellingWidget::labelsFile() const {
  return d->doc->labelsPath();
}

QList<QAction*> LabellingWidget::actionsOf(ActionGroup group) const {
  return d->menus.at(static_cast<int>(group))->actions();
}

QList<QMenu*> LabellingWidget::menus() const {
  return d->menus;
}

QToolBar* LabellingWidget::toolBar() const {
  return d->toolbar;
}

QUndoStack* LabellingWidget::undoStack() const {
  return d->doc->undoStack();
}

bool LabellingWidget::maybeSave() {
  d->metadata->commitPending();
  return d->doc->maybeClose();
}

bool LabellingWidget::isSaved() const {
  return d->doc->isSaved();
}

QString LabellingWidget::saveStatusText() const {
  return d->doc->saveStatusText();
}

void LabellingWidget::setDetectorOptions(const core::DetectorOptions& options) {
  core::DetectorOptions o = options;
  o.verification.enabled = false;
  d->runner->setOptions(o);
  d->detections.clear();
}

void LabellingWidget::setPrompts(std::unique_ptr<LabellingPrompts> prompts) {
  if (!prompts) return;
  d->prompts = std::move(prompts);
  d->doc->setPrompts(d->prompts.get());
  d->comparer->setPrompts(d->prompts.get());
}

int LabellingWidget::imageCount() const {
  return d->doc->rowCount();
}

int LabellingWidget::currentImage() const {
  return d->row;
}

void LabellingWidget::setCurrentImage(int row) {
  if (row >= 0 && row < d->doc->rowCount() && row != d->row) d->showRow(row);
}

QString LabellingWidget::currentFileName() const {
  return d->doc->fileName(d->row);
}

int LabellingWidget::currentPoint() const {
  return d->canvas->currentPoint();
}

void LabellingWidget::setCurrentPoint(int keypoint) {
  d->setCurrent(keypoint);
}

core::ImageLabels LabellingWidget::labels(int row) const {
  return d->doc->state(row).labels;
}

int LabellingWidget::suggestionCount() const {
  return labelling::suggestionCount(d->state().suggestions);
}

bool LabellingWidget::detectorRunning() const {
  return d->runner->runningJobs() > 0;
}

LabelCanvas* LabellingWidget::canvas() const {
  return d->canvas;
}

void LabellingWidget::showEvent(QShowEvent* event) {
  QWidget::showEvent(event);
  d->canvas->setFocus();
}

}  // namespace fj::ui
