// The labelling widget driven like a user would: simulated clicks, drags and keys under the
// offscreen platform, with scripted answers to every question it asks. Any Qt warning fails.
#include <QAction>
#include <QApplication>
#include <QComboBox>
#include <QDir>
#include <QFile>
#include <QMenu>
#include <QMenuBar>
#include <QRegularExpression>
#include <QSettings>
#include <QTabWidget>
#include <QTemporaryDir>
#include <QTest>
#include <QTreeView>
#include <QUndoStack>
#include <cmath>
#include <memory>
#include <nlohmann/json.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "detector/detector.h"
#include "detector/image_io.h"
#include "io/coco.h"
#include "io/result_json.h"
#include "labelling/compare_panel.h"
#include "labelling/label_canvas.h"
#include "labelling/labelling_prompts.h"
#include "labelling/labelling_widget.h"
#include "labelling/labelling_window.h"
#include "labelling/skeleton_template.h"

using fj::ui::LabellingPrompts;
using fj::ui::LabellingWidget;
using fj::ui::labelling::LabelCanvas;
using fj::ui::labelling::PointSet;
using json = nlohmann::ordered_json;

namespace {

// Answers the widget's questions from a script and records what it asked.
class ScriptedPrompts : public LabellingPrompts {
 public:
  QStringList errors, overwrite_questions, unsaved_questions, confirmations;
  QList<Choice> overwrite_answers;  // consumed in order; Cancel when empty
  Choice unsaved_answer = Choice::Cancel;
  bool confirm_answer = true;
  QStringList save_files;  // answers to saveFile, consumed in order; "" when empty
  QStringList open_files;
  int save_file_calls = 0;

  void error(QWidget*, const QString& title, const QString& text) override {
    errors << title + ": " + text;
  }
  Choice askOverwrite(QWidget*, const QString&, const QString& text) override {
    overwrite_questions << text;
    return overwrite_answers.isEmpty() ? Choice::Cancel : overwrite_answers.takeFirst();
  }
  Choice askUnsaved(QWidget*, const QString& text) override {
    unsaved_questions << text;
    return unsaved_answer;
  }
  bool confirm(QWidget*, const QString&, const QString& text) override {
    confirmations << text;
    return confirm_answer;
  }
  QString saveFile(QWidget*, const QString&, const QString&, const QString&) override {
    ++save_file_calls;
    return save_files.isEmpty() ? QString() : save_files.takeFirst();
  }
  QString openFile(QWidget*, const QString&, const QString&, const QString&) override {
    return open_files.isEmpty() ? QString() : open_files.takeFirst();
  }
  QString folder(QWidget*, const QString&, const QString&) override { return {}; }
};

// A simple hand on a dark table, palm down, fingers pointing down, and the empty table: the
// detector finds all five fingers in it.
void drawHand(const QString& image_file, const QString& background_file) {
  cv::Mat table(300, 400, CV_8UC3, cv::Scalar(40, 35, 30));
  cv::Mat hand = table.clone();
  const cv::Scalar skin(120, 150, 200);
  cv::rectangle(hand, cv::Point(160, 0), cv::Point(240, 100), skin, cv::FILLED);
  cv::ellipse(hand, cv::Point(200, 122), cv::Size(70, 48), 0, 0, 360, skin, cv::FILLED);
  const int xs[4] = {152, 184, 216, 248};
  const int lens[4] = {80, 92, 86, 64};
  for (int i = 0; i < 4; ++i) {
    const double ang = (i - 1.5) * 9.0 * CV_PI / 180;
    const cv::Point a(xs[i], 140);
    const cv::Point b(xs[i] + static_cast<int>(std::sin(ang) * lens[i]),
                      140 + static_cast<int>(std::cos(ang) * lens[i]));
    cv::line(hand, a, b, skin, 20, cv::LINE_AA);
  }
  cv::line(hand, cv::Point(140, 120), cv::Point(95, 185), skin, 26, cv::LINE_AA);
  cv::GaussianBlur(hand, hand, cv::Size(3, 3), 0);
  QVERIFY(cv::imwrite(image_file.toStdString(), hand));
  if (!background_file.isEmpty()) QVERIFY(cv::imwrite(background_file.toStdString(), table));
}

QByteArray readAll(const QString& file) {
  QFile f(file);
  if (!f.open(QIODevice::ReadOnly)) return {};
  return f.readAll();
}

void writeAll(const QString& file, const QByteArray& bytes) {
  QFile f(file);
  QVERIFY(f.open(QIODevice::WriteOnly | QIODevice::Truncate));
  f.write(bytes);
}

json readJson(const QString& file) {
  return json::parse(readAll(file).toStdString());
}

// num_keypoints of the file's first annotation; -1 while there is none (QTRY_ polls this).
int numKeypoints(const QString& file) {
  const QByteArray bytes = readAll(file);
  if (bytes.isEmpty()) return -1;
  const json j = json::parse(bytes.toStdString(), nullptr, false);
  if (j.is_discarded() || !j.contains("annotations") || j["annotations"].empty()) return -1;
  return j["annotations"][0].value("num_keypoints", -1);
}

QAction* action(LabellingWidget& w, const char* name) {
  auto* a = w.findChild<QAction*>(QStringLiteral("labelling.") + QLatin1String(name));
  if (!a) qFatal("no action %s", name);
  return a;
}

// Positions for 21 points, far enough apart not to hit each other at the fitted zoom.
QPointF gridPoint(int i) {
  return {40.25 + (i % 7) * 52.0, 50.5 + (i / 7) * 90.0};
}

}  // namespace

class LabellingWidgetTest : public QObject {
  Q_OBJECT

 private:
  std::unique_ptr<QTemporaryDir> tmp_;
  QString dir_;

  // A folder with `n` synthetic hand images (a.png, b.png, ...) and an empty-table frame in
  // backgrounds/ (not listed as an image).
  void makeFolder(int n = 2) {
    QDir(dir_).mkpath("backgrounds");
    for (int i = 0; i < n; ++i)
      drawHand(QDir(dir_).filePath(QString(QChar('a' + i)) + ".png"),
               i == 0 ? QDir(dir_).filePath("backgrounds/bg.png") : QString());
  }

  std::unique_ptr<LabellingWidget> makeWidget(ScriptedPrompts** prompts) {
    auto w = std::make_unique<LabellingWidget>();
    auto p = std::make_unique<ScriptedPrompts>();
    *prompts = p.get();
    w->setPrompts(std::move(p));
    w->resize(1280, 800);
    w->show();
    if (!QTest::qWaitForWindowExposed(w.get())) qWarning("window not exposed");
    return w;
  }

  void setPointSet(LabellingWidget& w, PointSet set) {
    auto* box = w.findChild<QComboBox*>("labelling.pointSet");
    QVERIFY(box);
    box->setCurrentIndex(set == PointSet::Full21 ? 1 : 0);
  }

  void click(LabellingWidget& w, QPointF image_px, Qt::KeyboardModifiers mods = {}) {
    LabelCanvas* c = w.canvas();
    QTest::mouseClick(c, Qt::LeftButton, mods, c->toWidget(image_px).toPoint());
  }

  void drag(LabellingWidget& w, QPointF from, QPointF to, Qt::KeyboardModifiers mods = {}) {
    LabelCanvas* c = w.canvas();
    const QPoint a = c->toWidget(from).toPoint(), b = c->toWidget(to).toPoint();
    QTest::mousePress(c, Qt::LeftButton, mods, a);
    QTest::mouseMove(c, (a + b) / 2);
    QTest::mouseMove(c, b);
    QTest::mouseRelease(c, Qt::LeftButton, mods, b);
  }

  QString labelsFile() const { return QDir(dir_).filePath("labels.json"); }

 private slots:
  void initTestCase() {
    QCoreApplication::setOrganizationName("FingerJointTests");
    QCoreApplication::setApplicationName("labelling_widget_test");
  }

  void init() {
    // Every warning fails the test but one the offscreen platform gives for any top-level window.
    QTest::failOnWarning(
        QRegularExpression(R"(^(?!This plugin does not support propagateSizeHints\(\)$).*)"));
    tmp_ = std::make_unique<QTemporaryDir>();
    QVERIFY(tmp_->isValid());
    dir_ = tmp_->path();
  }

  void guidedPlacementOfAFullSkeleton() {
    makeFolder(1);
    ScriptedPrompts* prompts = nullptr;
    auto w = makeWidget(&prompts);
    QVERIFY(w->openDataset(dir_));
    setPointSet(*w, PointSet::Full21);
    QCOMPARE(w->imageCount(), 1);
    QVERIFY(w->canvas()->hasImage());

    const auto& order = fj::ui::labelling::guidedOrder(PointSet::Full21);
    QCOMPARE(int(order.size()), 21);
    // The order of the issue: thumb MCP, IP, tip, then index MCP, PIP, DIP, tip, ...
    QCOMPARE(order[0], fj::core::keypointIndex(fj::core::Finger::Thumb, fj::core::JointKind::Mcp));
    QCOMPARE(order[1], fj::core::keypointIndex(fj::core::Finger::Thumb, fj::core::JointKind::Pip));
    QCOMPARE(order[3], fj::core::keypointIndex(fj::core::Finger::Index, fj::core::JointKind::Mcp));
    for (int i = 0; i < 21; ++i) {
      QCOMPARE(w->currentPoint(), order[i]);  // auto-advance to the next point of the template
      click(*w, gridPoint(i));
    }
    QCOMPARE(w->currentPoint(), -1);  // everything placed: a further click places nothing
    click(*w, {200, 280});
    const fj::core::ImageLabels l = w->labels(0);
    QCOMPARE(l.labelledCount(), 21);
    const double px = 1.0 / w->canvas()->zoom();
    for (int i = 0; i < 21; ++i) {
      const auto& p = l.keypoints[order[i]];
      QCOMPARE(p.visibility, 2);
      QVERIFY2(
          std::abs(p.pos.x - gridPoint(i).x()) <= px && std::abs(p.pos.y - gridPoint(i).y()) <= px,
          qPrintable(QString("point %1 at %2,%3").arg(i).arg(p.pos.x).arg(p.pos.y)));
    }
    // Sub-pixel placement at high zoom: the stored position is the exact spot under the cursor.
    w->setCurrentPoint(order[0]);
    w->canvas()->zoomBy(12.0);
    const QPoint at = w->canvas()->toWidget(gridPoint(10) + QPointF(3.3, 2.7)).toPoint();
    QTest::mouseClick(w->canvas(), Qt::LeftButton, {}, at);
    const QPointF expect = w->canvas()->toImage(at);
    const auto moved = w->labels(0).keypoints[order[0]].pos;
    QVERIFY(std::abs(moved.x - expect.x()) < 0.006 && std::abs(moved.y - expect.y()) < 0.006);
    QVERIFY(std::abs(moved.x - std::round(moved.x)) > 0.001 ||
            std::abs(moved.y - std::round(moved.y)) > 0.001);
    // Saved at once, with all 21 points.
    QTRY_VERIFY(QFile::exists(labelsFile()));
    QTRY_COMPARE(numKeypoints(labelsFile()), 21);
    QVERIFY(prompts->errors.isEmpty());
  }

  void keysJumpMarkAndShowInMenus() {
    makeFolder(1);
    ScriptedPrompts* prompts = nullptr;
    auto w = makeWidget(&prompts);
    QVERIFY(w->openDataset(dir_));
    setPointSet(*w, PointSet::Project15);
    QApplication::setActiveWindow(w.get());
    QVERIFY(QTest::qWaitForWindowActive(w.get()));
    w->canvas()->setFocus();
    using fj::core::Finger;
    using fj::core::JointKind;
    QTest::keyClick(w->canvas(), Qt::Key_3);
    QTest::keyClick(w->canvas(), Qt::Key_T);
    QCOMPARE(w->currentPoint(), fj::core::keypointIndex(Finger::Middle, JointKind::Tip));
    QTest::keyClick(w->canvas(), Qt::Key_O);  // the next click places it as estimated
    click(*w, {176, 250});
    QCOMPARE(w->labels(0).keypoints[12].visibility, 1);
    // Placing advanced to the ring MCP; 5 keeps the joint kind on the little finger.
    QCOMPARE(w->currentPoint(), fj::core::keypointIndex(Finger::Ring, JointKind::Mcp));
    QTest::keyClick(w->canvas(), Qt::Key_5);
    QCOMPARE(w->currentPoint(), fj::core::keypointIndex(Finger::Little, JointKind::Mcp));
    QTest::keyClick(w->canvas(), Qt::Key_T);
    QCOMPARE(w->currentPoint(), fj::core::keypointIndex(Finger::Little, JointKind::Tip));
    QTest::keyClick(w->canvas(), Qt::Key_X);  // absent: decided, not labelled
    QVERIFY(w->labels(0).absent[20]);
    QCOMPARE(w->labels(0).keypoints[20].visibility, 0);
    // Every frequent command has a key, and the menus show it.
    for (const char* name :
         {"prev_image", "next_image", "next_unfinished", "prefill", "accept_all",
          "accept_suggestion", "mark_visible", "mark_estimated", "mark_absent", "delete_point",
          "undo", "redo", "measure_width", "finger_index", "joint_pip", "help"})
      QVERIFY2(!action(*w, name)->shortcut().isEmpty(), name);
    int in_menus = 0;
    for (QMenu* m : w->menus())
      for (QAction* a : m->actions())
        if (!a->isSeparator()) ++in_menus;
    QVERIFY(in_menus >= 40);
    QVERIFY(w->actionsOf(LabellingWidget::ActionGroup::Go).contains(action(*w, "next_unfinished")));
    QCOMPARE(w->menus().size(), 5);
    // The help overlay lists the keys.
    action(*w, "help")->trigger();
    QVERIFY(action(*w, "help")->isChecked());
  }

  void filtersKeepTheImageOnScreenAndNavigate() {
    makeFolder(3);
    ScriptedPrompts* prompts = nullptr;
    auto w = makeWidget(&prompts);
    QVERIFY(w->openDataset(dir_));
    setPointSet(*w, PointSet::Project15);
    auto* filter = w->findChild<QComboBox*>("labelling.filter");
    QVERIFY(filter);
    filter->setCurrentIndex(filter->findText("Unfinished"));
    auto* list = w->findChild<QTreeView*>("labelling.imageList");
    QVERIFY(list);
    QCOMPARE(list->model()->rowCount(), 3);
    for (int i = 0; i < 15; ++i) click(*w, gridPoint(i));
    QCOMPARE(w->currentPoint(), -1);
    // Done, yet still listed while on screen: finishing an image never makes it jump away.
    QCOMPARE(list->model()->rowCount(), 3);
    QCOMPARE(w->currentImage(), 0);
    action(*w, "next_unfinished")->trigger();
    QCOMPARE(w->currentImage(), 1);
    QCOMPARE(list->model()->rowCount(), 2);  // the done image has left the list
    action(*w, "next_image")->trigger();
    QCOMPARE(w->currentImage(), 2);
    action(*w, "next_unfinished")->trigger();  // wraps round to the first unfinished one
    QCOMPARE(w->currentImage(), 1);
    // Reopening starts where the annotator left off: the first image not done.
    QVERIFY(w->openDataset(dir_));
    QCOMPARE(w->currentImage(), 1);
  }

  void dragMovesOnePointOnly() {
    makeFolder(1);
    ScriptedPrompts* prompts = nullptr;
    auto w = makeWidget(&prompts);
    QVERIFY(w->openDataset(dir_));
    setPointSet(*w, PointSet::Project15);
    for (int i = 0; i < 6; ++i) click(*w, gridPoint(i));
    const fj::core::ImageLabels before = w->labels(0);
    const auto& order = fj::ui::labelling::guidedOrder(PointSet::Project15);
    const int k = order[2];
    const QPointF from = gridPoint(2), to = gridPoint(2) + QPointF(14.0, 20.0);
    drag(*w, from, to);
    const fj::core::ImageLabels after = w->labels(0);
    const double px = 1.0 / w->canvas()->zoom();
    QVERIFY(std::abs(after.keypoints[k].pos.x - to.x()) <= px);
    QVERIFY(std::abs(after.keypoints[k].pos.y - to.y()) <= px);
    for (int j = 0; j < fj::core::kHandKeypointCount; ++j)
      if (j != k) QCOMPARE(after.keypoints[j].pos, before.keypoints[j].pos);
    QCOMPARE(after.labelledCount(), 6);
    // One drag is one undo step.
    w->undoStack()->undo();
    QCOMPARE(w->labels(0).keypoints[k].pos, before.keypoints[k].pos);
    w->undoStack()->redo();
    QCOMPARE(w->labels(0).keypoints[k].pos, after.keypoints[k].pos);
    // A drag that starts beside the points pans the view and changes no label.
    const double zoom = w->canvas()->zoom();
    drag(*w, {200, 280}, {230, 260});
    QCOMPARE(w->labels(0).keypoints[k].pos, after.keypoints[k].pos);
    QCOMPARE(w->canvas()->zoom(), zoom);
    // The whole hand moves only when asked for (Ctrl+Shift).
    const QPointF a = w->canvas()->toImage(w->canvas()->toWidget(gridPoint(0)).toPoint());
    drag(*w, gridPoint(0), gridPoint(0) + QPointF(10, 0), Qt::ControlModifier | Qt::ShiftModifier);
    const fj::core::ImageLabels all = w->labels(0);
    for (int j = 0; j < 6; ++j)
      QVERIFY(std::abs(all.keypoints[order[j]].pos.x - after.keypoints[order[j]].pos.x - 10.0) <
              2 * px);
    Q_UNUSED(a);
    w->undoStack()->undo();
    QCOMPARE(w->labels(0).keypoints[order[4]].pos, after.keypoints[order[4]].pos);
  }

  void undoAndRedoEveryEdit() {
    makeFolder(2);
    ScriptedPrompts* prompts = nullptr;
    auto w = makeWidget(&prompts);
    QVERIFY(w->openDataset(dir_));
    setPointSet(*w, PointSet::Project15);
    QUndoStack* stack = w->undoStack();
    QCOMPARE(stack->count(), 0);
    click(*w, gridPoint(0));                  // place thumb MCP
    click(*w, gridPoint(1));                  // place thumb IP
    action(*w, "mark_estimated")->trigger();  // (current: thumb tip, not placed: no edit)
    w->setCurrentPoint(2);
    action(*w, "mark_estimated")->trigger();  // thumb MCP estimated
    action(*w, "delete_point")->trigger();    // delete it
    w->setCurrentPoint(8);
    action(*w, "mark_absent")->trigger();  // index tip absent
    action(*w, "flag")->trigger();         // flag the image
    auto* canvas = w->canvas();
    action(*w, "measure_width")->trigger();
    QCOMPARE(canvas->mode(), LabelCanvas::Mode::MeasureWidth);
    click(*w, {170, 195});
    click(*w, {190, 195});
    QCOMPARE(canvas->mode(), LabelCanvas::Mode::Place);
    const fj::core::ImageLabels end = w->labels(0);
    QVERIFY(end.finger_width_px && std::abs(*end.finger_width_px - 20.0) < 1.5);
    QVERIFY(end.flagged);
    QVERIFY(end.absent[8]);
    QCOMPARE(end.labelledCount(), 1);
    QCOMPARE(stack->count(), 7);
    // Back to the start, one edit at a time, then forward again.
    for (int i = 0; i < 7; ++i) stack->undo();
    QCOMPARE(w->labels(0).labelledCount(), 0);
    QVERIFY(!w->labels(0).flagged);
    QVERIFY(!w->labels(0).absent[8]);
    QVERIFY(!w->labels(0).finger_width_px);
    for (int i = 0; i < 7; ++i) stack->redo();
    QCOMPARE(w->labels(0).labelledCount(), 1);
    QVERIFY(w->labels(0).flagged && w->labels(0).absent[8] && w->labels(0).finger_width_px);
    // Undo of an edit of another image brings that image back on screen.
    action(*w, "next_image")->trigger();
    QCOMPARE(w->currentImage(), 1);
    stack->undo();
    QCOMPARE(w->currentImage(), 0);
  }

  void autosaveWithBackupAndReload() {
    makeFolder(2);
    {
      ScriptedPrompts* prompts = nullptr;
      auto w = makeWidget(&prompts);
      QVERIFY(w->openDataset(dir_));
      setPointSet(*w, PointSet::Project15);
      QVERIFY(!QFile::exists(labelsFile()));  // a new labels file, written at the first change
      click(*w, gridPoint(0));
      QTRY_VERIFY(QFile::exists(labelsFile()));
      QVERIFY(w->isSaved());
      const QByteArray first = readAll(labelsFile());
      click(*w, gridPoint(1));
      QTRY_VERIFY(readAll(labelsFile()) != first);
      QCOMPARE(readAll(labelsFile() + ".bak"), first);  // the previous version
      const QStringList session = QDir(dir_).entryList({"labels.json.*-*.bak"});
      QCOMPARE(session.size(), 1);  // the file as the session found it
      // A change made just before the widget goes away is still written.
      click(*w, gridPoint(2));
      QVERIFY(w->maybeSave());
      QCOMPARE(prompts->unsaved_questions.size(), 0);
    }
    const json j = readJson(labelsFile());
    QCOMPARE(int(j["annotations"][0]["num_keypoints"]), 3);
    QVERIFY(j["info"]["written_by"].get<std::string>().rfind("FingerJoint", 0) == 0);
    {
      ScriptedPrompts* prompts = nullptr;
      auto w = makeWidget(&prompts);
      QVERIFY(w->openDataset(dir_));
      QCOMPARE(w->labels(0).labelledCount(), 3);
      QCOMPARE(w->labels(0).keypoints[2].visibility, 2);
      QVERIFY(std::abs(w->labels(0).keypoints[2].pos.x - gridPoint(0).x()) < 1.0);
      // Ours: no question before writing into it.
      click(*w, gridPoint(5));
      QTRY_COMPARE(numKeypoints(labelsFile()), 4);
      QVERIFY(prompts->overwrite_questions.isEmpty());
    }
    // Destroying the widget right after an edit (no event loop in between) loses nothing.
    {
      ScriptedPrompts* prompts = nullptr;
      auto w = makeWidget(&prompts);
      QVERIFY(w->openDataset(dir_));
      w->setCurrentPoint(8);
      click(*w, gridPoint(6));
    }
    QCOMPARE(numKeypoints(labelsFile()), 5);
  }

  void damagedFileIsRefusedWithoutLoss() {
    makeFolder(1);
    const QByteArray damaged = "{\"images\": [{\"id\": 1, \"file_name\": \"a.png\"";
    writeAll(labelsFile(), damaged);
    ScriptedPrompts* prompts = nullptr;
    auto w = makeWidget(&prompts);
    QVERIFY(w->openDataset(dir_));
    QCOMPARE(prompts->errors.size(), 1);
    QVERIFY2(
        prompts->errors[0].contains("labels.json") && prompts->errors[0].contains("not valid JSON"),
        qPrintable(prompts->errors[0]));
    QVERIFY(w->labelsFile().isEmpty());
    // The first change asks where the labels go; cancelling keeps them in memory, unsaved.
    click(*w, gridPoint(0));
    QTRY_COMPARE(prompts->save_file_calls, 1);
    QVERIFY(!w->isSaved());
    QCOMPARE(readAll(labelsFile()), damaged);
    click(*w, gridPoint(1));  // the autosave does not ask again
    QTest::qWait(20);
    QCOMPARE(prompts->save_file_calls, 1);
    // Closing asks; "save elsewhere" writes a new file, the damaged one stays as it was.
    const QString rescue = QDir(dir_).filePath("rescued.json");
    prompts->unsaved_answer = LabellingPrompts::Choice::SaveElsewhere;
    prompts->save_files << rescue;
    QVERIFY(w->maybeSave());
    QCOMPARE(numKeypoints(rescue), 2);
    QCOMPARE(readAll(labelsFile()), damaged);
    QVERIFY(!QFile::exists(labelsFile() + ".bak"));
    // From now on the autosave goes to the new file.
    click(*w, gridPoint(2));
    QTRY_COMPARE(numKeypoints(rescue), 3);
    QCOMPARE(readAll(labelsFile()), damaged);

    // A valid JSON file that breaks the format names the image and field.
    json bad = readJson(rescue);
    bad["annotations"][0]["keypoints"][2] = 7;  // wrist visibility 7
    writeAll(labelsFile(), QByteArray::fromStdString(bad.dump()));
    prompts->errors.clear();
    QVERIFY(w->openDataset(dir_, labelsFile()));
    QCOMPARE(prompts->errors.size(), 1);
    QVERIFY2(prompts->errors[0].contains("a.png") && prompts->errors[0].contains("wrist"),
             qPrintable(prompts->errors[0]));
  }

  void foreignOrChangedFileIsOverwrittenOnlyAfterAsking() {
    makeFolder(1);
    json other = {
        {"info", {{"description", "made in CVAT"}}},
        {"images",
         json::array({{{"id", 4}, {"file_name", "a.png"}, {"width", 400}, {"height", 300}}})},
        {"annotations", json::array()}};
    const QByteArray original = QByteArray::fromStdString(other.dump(2));
    writeAll(labelsFile(), original);
    ScriptedPrompts* prompts = nullptr;
    auto w = makeWidget(&prompts);
    QVERIFY(w->openDataset(dir_));
    QVERIFY(prompts->errors.isEmpty());
    prompts->overwrite_answers << LabellingPrompts::Choice::Cancel;
    click(*w, gridPoint(0));
    QTRY_COMPARE(prompts->overwrite_questions.size(), 1);
    QVERIFY(prompts->overwrite_questions[0].contains("not written by FingerJoint"));
    QCOMPARE(readAll(labelsFile()), original);
    QVERIFY(!w->isSaved());
    // Ctrl+S asks again; yes writes it and keeps the original as the backup.
    prompts->overwrite_answers << LabellingPrompts::Choice::Proceed;
    action(*w, "save")->trigger();
    QCOMPARE(prompts->overwrite_questions.size(), 2);
    QVERIFY(w->isSaved());
    QCOMPARE(readAll(labelsFile() + ".bak"), original);
    QCOMPARE(numKeypoints(labelsFile()), 1);

    // Someone else writes the file meanwhile: asked again before it is replaced.
    json changed = readJson(labelsFile());
    changed["info"]["note"] = "edited elsewhere";
    QTest::qWait(15);  // a later modification time
    writeAll(labelsFile(), QByteArray::fromStdString(changed.dump(2)));
    const QByteArray theirs = readAll(labelsFile());
    prompts->overwrite_answers << LabellingPrompts::Choice::Cancel;
    click(*w, gridPoint(1));
    QTRY_COMPARE(prompts->overwrite_questions.size(), 3);
    QVERIFY(prompts->overwrite_questions[2].contains("changed on disk"));
    QCOMPARE(readAll(labelsFile()), theirs);
  }

  void cocoRoundTripKeepsUnknownFields() {
    makeFolder(2);
    json kp = json::array();
    for (int i = 0; i < 21; ++i) {
      kp.push_back(i >= 2 ? 20.0 + 10 * i : 0.0);
      kp.push_back(i >= 2 ? 100.5 : 0.0);
      kp.push_back(i >= 2 ? 2 : 0);
    }
    json file = {{"info", {{"description", "other tool"}, {"vendor", {{"version", 3}}}}},
                 {"licenses", json::array({{{"id", 1}, {"name", "CC-BY"}}})},
                 {"vendor_top", {1, 2, 3}},
                 {"images", json::array({{{"id", 10},
                                          {"file_name", "a.png"},
                                          {"width", 400},
                                          {"height", 300},
                                          {"subject_id", "S7"},
                                          {"capture", {{"exposure_ms", 8}}}}})},
                 {"annotations", json::array({{{"id", 55},
                                               {"image_id", 10},
                                               {"category_id", 1},
                                               {"keypoints", kp},
                                               {"attributes", {{"reviewer", "Q"}}}}})},
                 {"categories", json::array({{{"id", 1},
                                              {"name", "hand"},
                                              {"supercategory", "person"},
                                              {"keypoints", json::array()},
                                              {"colour", "teal"}}})}};
    auto& names = file["categories"][0]["keypoints"];
    for (int i = 0; i < 21; ++i) names.push_back(std::string(fj::core::keypointName(i)));
    writeAll(labelsFile(), QByteArray::fromStdString(file.dump(2)));

    ScriptedPrompts* prompts = nullptr;
    auto w = makeWidget(&prompts);
    QVERIFY(w->openDataset(dir_));
    QCOMPARE(w->currentImage(), 1);  // opens at the first image not done: a.png is done
    w->setCurrentImage(0);
    QCOMPARE(w->labels(0).labelledCount(), 19);
    prompts->overwrite_answers << LabellingPrompts::Choice::Proceed;
    drag(*w, {60.0, 100.5}, {64.0, 104.0});                // thumb_tip (index 4)
    QTRY_COMPARE(prompts->overwrite_questions.size(), 1);  // another tool's file: asked first
    QVERIFY(w->isSaved());
    const json back = readJson(labelsFile());
    QVERIFY(back["info"]["vendor"]["version"] == 3);
    QVERIFY(back["licenses"][0]["name"] == std::string("CC-BY"));
    QVERIFY(back["vendor_top"] == json({1, 2, 3}));
    QVERIFY(back["images"][0]["capture"]["exposure_ms"] == 8);
    QVERIFY(back["images"][0]["subject_id"] == std::string("S7"));
    QVERIFY(back["annotations"][0]["attributes"]["reviewer"] == std::string("Q"));
    QVERIFY(back["annotations"][0]["id"] == 55);
    QVERIFY(back["categories"][0]["colour"] == std::string("teal"));
    QVERIFY(back["categories"][0]["supercategory"] == std::string("person"));
    QVERIFY(back["categories"][0]["skeleton"][0] == json({1, 2}));  // COCO's 1-based skeleton
    QVERIFY(std::abs(back["annotations"][0]["keypoints"][12].get<double>() - 64.0) < 1.0);
    QCOMPARE(back["annotations"][0]["keypoints"][15].get<double>(), 70.0);  // untouched

    // Export a copy, then import it into a fresh labels file for the same images.
    const QString exported = QDir(dir_).filePath("export.json");
    prompts->save_files << exported;
    action(*w, "export_coco")->trigger();
    QVERIFY(readJson(exported)["vendor_top"] == json({1, 2, 3}));
    const QString fresh = QDir(dir_).filePath("second.json");
    prompts->save_files << fresh;
    action(*w, "new_labels")->trigger();
    QCOMPARE(w->labelsFile(), fresh);
    QCOMPARE(w->labels(0).labelledCount(), 0);
    QCOMPARE(QString::fromStdString(*w->labels(0).subject_id), QString("S7"));  // metadata copied
    prompts->open_files << exported;
    action(*w, "import_coco")->trigger();
    QCOMPARE(prompts->confirmations.size(), 1);
    QCOMPARE(w->labels(0).labelledCount(), 19);
    QTRY_COMPARE(numKeypoints(fresh), 19);
    w->undoStack()->undo();  // the import is one undo step
    QCOMPARE(w->labels(0).labelledCount(), 0);

    // CSV: one row per image and point.
    const QString csv = QDir(dir_).filePath("labels.csv");
    prompts->save_files << csv;
    action(*w, "export_csv")->trigger();
    const QList<QByteArray> lines = readAll(csv).trimmed().split('\n');
    QCOMPARE(lines.size(), 1 + 21);  // the second image has no entry yet
  }

  void prefillFromTheDetectorOnASyntheticImage() {
    makeFolder(1);
    json file = {{"info", {{"written_by", "FingerJoint labelling test"}}},
                 {"images", json::array({{{"id", 1},
                                          {"file_name", "a.png"},
                                          {"width", 400},
                                          {"height", 300},
                                          {"background", "backgrounds/bg.png"}}})}};
    writeAll(labelsFile(), QByteArray::fromStdString(file.dump(2)));
    ScriptedPrompts* prompts = nullptr;
    auto w = makeWidget(&prompts);
    QVERIFY(w->openDataset(dir_));
    setPointSet(*w, PointSet::Project15);
    click(*w, {87, 195});  // the thumb MCP placed by hand stays as it is
    const auto thumb_mcp = w->labels(0).keypoints[2];
    action(*w, "prefill")->trigger();
    QTRY_VERIFY_WITH_TIMEOUT(w->suggestionCount() > 0, 20000);
    QVERIFY(!w->detectorRunning());
    QCOMPARE(w->suggestionCount(), 14);  // every point of the set but the placed one
    QCOMPARE(w->labels(0).labelledCount(), 1);
    // A suggestion is not a label until accepted: the file has one point.
    QTRY_COMPARE(numKeypoints(labelsFile()), 1);
    // Accept one by dragging it, then all the others.
    const int index_tip =
        fj::core::keypointIndex(fj::core::Finger::Index, fj::core::JointKind::Tip);
    w->setCurrentPoint(index_tip);
    action(*w, "accept_suggestion")->trigger();
    QCOMPARE(w->labels(0).keypoints[index_tip].visibility, 2);
    QCOMPARE(w->suggestionCount(), 13);
    action(*w, "accept_all")->trigger();
    QCOMPARE(w->suggestionCount(), 0);
    const fj::core::ImageLabels l = w->labels(0);
    QCOMPARE(l.labelledCount(), 15);
    QCOMPARE(l.keypoints[2].pos, thumb_mcp.pos);
    // The detector's fingertips lie on the drawn fingers (tips at y 205..250).
    const int middle_tip =
        fj::core::keypointIndex(fj::core::Finger::Middle, fj::core::JointKind::Tip);
    QVERIFY(l.keypoints[middle_tip].pos.y > 220 && l.keypoints[middle_tip].pos.y < 260);
    // Undo brings the suggestions back; clearing removes them.
    w->undoStack()->undo();
    QCOMPARE(w->suggestionCount(), 13);
    action(*w, "clear_suggestions")->trigger();
    QCOMPARE(w->suggestionCount(), 0);
    QCOMPARE(w->labels(0).labelledCount(), 2);
    QVERIFY(prompts->errors.isEmpty());
  }

  void worksInsideAMainWindow() {
    makeFolder(1);
    writeAll(labelsFile(), "not json at all");  // refused: changes stay unsaved until asked
    fj::ui::LabellingWindow window;
    auto p = std::make_unique<ScriptedPrompts>();
    ScriptedPrompts* prompts = p.get();
    window.labelling()->setPrompts(std::move(p));
    window.resize(1280, 800);
    window.show();
    QVERIFY(QTest::qWaitForWindowExposed(&window));
    QCOMPARE(window.menuBar()->actions().size(), 5);
    QVERIFY(window.labelling()->openDataset(dir_));
    QVERIFY(window.windowTitle().contains("a.png"));
    QApplication::setActiveWindow(&window);
    QVERIFY(QTest::qWaitForWindowActive(&window));
    LabellingWidget& w = *window.labelling();
    w.canvas()->setFocus();
    QTest::keyClick(w.canvas(), Qt::Key_2);  // the keys work inside the host window
    QCOMPARE(w.currentPoint(),
             fj::core::keypointIndex(fj::core::Finger::Index, fj::core::JointKind::Mcp));
    click(w, gridPoint(0));
    QTRY_COMPARE(prompts->save_file_calls, 1);  // where to? cancelled: not saved
    QVERIFY(!w.isSaved());
    QVERIFY(window.windowTitle().contains(" *"));  // the title says so
    prompts->unsaved_answer = LabellingPrompts::Choice::Cancel;
    QVERIFY(!window.close());  // nothing is lost by closing the window by mistake
    QVERIFY(window.isVisible());
    QCOMPARE(prompts->unsaved_questions.size(), 1);
    prompts->unsaved_answer = LabellingPrompts::Choice::Proceed;  // discard, as the user chose
    QVERIFY(window.close());
  }

  void screenshotsOfARealPhoto();

  void cleanup() {
    tmp_.reset();
    QSettings settings;
    settings.clear();
  }
};

// With FJ_LABEL_SCREENSHOTS=<folder> set, writes the README's screenshots there; else it still
// drives the same steps on a real photo. Skips when the real data is not present.
void LabellingWidgetTest::screenshotsOfARealPhoto() {
  const QString data = QStringLiteral(FJ_DATA_DIR) + "/11k_dorsal";
  if (!QFile::exists(data + "/labels.json"))
    QSKIP(qPrintable("real data not found at " + data + " (set FJ_DATA_DIR)"));
  const QString out_dir = qEnvironmentVariable("FJ_LABEL_SCREENSHOTS");
  if (!out_dir.isEmpty()) QDir().mkpath(out_dir);
  auto shot = [&](QWidget* w, const QString& name) {
    if (out_dir.isEmpty()) return;
    QVERIFY(w->grab().save(QDir(out_dir).filePath(name)));
  };
  // A working copy of the real labels (never written in place), with two photos left unlabelled.
  fj::core::CocoDataset real = fj::core::CocoDataset::load((data + "/labels.json").toStdString());
  const std::string to_label = "Hand_0000003.jpg", to_prefill = "Hand_0000023.jpg";
  const fj::core::ImageLabels truth = *real.find(to_label);
  for (const std::string& name : {to_label, to_prefill}) {
    fj::core::ImageLabels* im = real.find(name);
    QVERIFY(im);
    im->keypoints = {};
    im->has_annotation = false;
    im->extra_annotation = json::object();
  }
  real.extra_top["info"]["written_by"] = "FingerJoint labelling (screenshot copy)";
  const QString labels = QDir(dir_).filePath("labels.json");
  real.save(labels.toStdString());

  ScriptedPrompts* prompts = nullptr;
  auto w = makeWidget(&prompts);
  w->resize(1440, 860);
  QVERIFY(w->openDataset(data + "/images", labels));
  setPointSet(*w, PointSet::Project15);
  const int row = [&] {
    for (int r = 0; r < w->imageCount(); ++r)
      if (w->labels(r).file_name == to_label) return r;
    return -1;
  }();
  QVERIFY(row >= 0);
  w->setCurrentImage(row);
  QCoreApplication::processEvents();
  LabelCanvas* c = w->canvas();
  const auto& order = fj::ui::labelling::guidedOrder(PointSet::Project15);
  // Empty, the cursor near the first point: its name at the cursor, the magnifier beside it.
  const auto first = truth.keypoints[order[0]].pos;
  QTest::mouseMove(c, c->toWidget(QPointF(first.x + 6, first.y + 5)).toPoint());
  shot(w.get(), "labelling_empty.png");
  // Half placed: the points the annotators placed, by clicks, in the guided order.
  for (int i = 0; i < 8; ++i) {
    const auto& p = truth.keypoints[order[i]];
    if (p.labelled())
      click(*w, {p.pos.x, p.pos.y});
    else
      w->setCurrentPoint(order[i + 1]);
  }
  QCOMPARE(w->currentPoint(), order[8]);
  const auto next = truth.keypoints[order[8]].pos;
  QTest::mouseMove(c, c->toWidget(QPointF(next.x - 4, next.y + 3)).toPoint());
  shot(w.get(), "labelling_half_placed.png");
  // The finger width by two clicks across the middle finger's PIP, and the image's details.
  {
    const int mpip = fj::core::keypointIndex(fj::core::Finger::Middle, fj::core::JointKind::Pip);
    const auto pip = truth.keypoints[mpip].pos;
    const double half = *truth.finger_width_px / 2;
    const int current = w->currentPoint();
    action(*w, "measure_width")->trigger();
    click(*w, {pip.x - half, pip.y});
    click(*w, {pip.x + half, pip.y});
    QVERIFY(std::abs(*w->labels(row).finger_width_px - 2 * half) < 1.5);
    w->setCurrentPoint(current);
    auto* tabs = w->findChild<QTabWidget*>("labelling.tabs");
    QVERIFY(tabs);
    tabs->setCurrentIndex(1);
    QTest::mouseMove(c, QPoint(c->width() - 30, 30));
    shot(w.get(), "labelling_image_details.png");
    tabs->setCurrentIndex(0);
  }
  // Pre-filled suggestions on another photo.
  for (int r = 0; r < w->imageCount(); ++r)
    if (w->labels(r).file_name == to_prefill) w->setCurrentImage(r);
  action(*w, "prefill")->trigger();
  QTRY_VERIFY_WITH_TIMEOUT(w->suggestionCount() > 0, 20000);
  QTest::mouseMove(c, QPoint(c->width() - 30, 30));
  shot(w.get(), "labelling_prefilled.png");
  // Compare view: the annotators' labels of a third photo against the detector.
  for (int r = 0; r < w->imageCount(); ++r)
    if (w->labels(r).file_name == "Hand_0000109.jpg") w->setCurrentImage(r);
  action(*w, "compare")->trigger();
  QTRY_VERIFY_WITH_TIMEOUT(!w->detectorRunning(), 20000);
  QCoreApplication::processEvents();
  QTest::mouseMove(c, QPoint(c->width() - 30, 30));
  shot(w.get(), "labelling_compare.png");
  // The inter-annotator report against a second labels file: here the detector's results for
  // the labelled photos, in the JSON of `fingerjoint-cli detect` (the report reads both).
  {
    fj::core::Detector detector;
    fj::core::DetectorOptions options;
    options.verification.enabled = false;
    detector.setOptions(options);
    json entries = json::array();
    for (const auto& im : real.images) {
      if (im.labelledCount() == 0) continue;
      const std::string path = (data + "/images/").toStdString() + im.file_name;
      entries.push_back(fj::core::resultToJson(detector.detect(fj::core::loadImage(path)), path));
    }
    const QString det = QDir(dir_).filePath("detections.json");
    writeAll(det, QByteArray::fromStdString(fj::core::resultsDocument(entries).dump(2)));
    prompts->open_files << det;
  }
  auto* panel = w->findChild<fj::ui::labelling::ComparePanel*>("labelling.compare");
  QVERIFY(panel);
  panel->setSource(fj::ui::labelling::ComparePanel::Source::LabelsFile);
  emit panel->reportRequested();
  QCoreApplication::processEvents();
  shot(w.get(), "labelling_report.png");
  action(*w, "compare")->trigger();
  action(*w, "help")->trigger();
  shot(w.get(), "labelling_help.png");
  action(*w, "help")->trigger();
  QVERIFY(prompts->errors.isEmpty());
}

QTEST_MAIN(LabellingWidgetTest)
#include "labelling_widget_test.moc"
