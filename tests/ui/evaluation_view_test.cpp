// The evaluation view runs the evaluation in the background and shows the CLI's figures.
#include <QtTest>

#include "strict_main.h"

#include <QLineEdit>
#include <QTabWidget>
#include <QTemporaryDir>
#include <QTextBrowser>

#include "detector/image_io.h"
#include "evaluation_view.h"
#include "synth/generator.h"
#include "synth/synth_json.h"

using namespace fj;

class EvaluationViewTest : public QObject {
  Q_OBJECT
 private slots:
  void runsOnASyntheticDatasetAndShowsTheFigures() {
    QTemporaryDir dir;
    const std::filesystem::path root = dir.path().toStdString();
    std::filesystem::create_directories(root / "images");
    std::filesystem::create_directories(root / "backgrounds");
    core::SynthOptions o;
    o.image_size = {512, 384};
    o.seed = 5;
    const core::SynthGenerator gen(o);
    std::vector<core::SynthLabelEntry> entries;
    for (int i = 0; i < 3; ++i) {
      const core::SynthFrame f = gen.frame(i);
      const std::string name = "000" + std::to_string(i + 1) + ".png";
      core::saveImage(root / "images" / name, f.image);
      core::saveImage(root / "backgrounds" / name, f.background);
      core::SynthLabelEntry e;
      e.id = i + 1;
      e.file_name = name;
      e.background = "backgrounds/" + name;
      e.subject_id = "s";
      e.size = o.image_size;
      e.truth = f.truth;
      entries.push_back(e);
    }
    core::cocoLabels(entries, {}).save(root / "labels.json");

    ui::EvaluationView view;
    view.setLabelsFile(QString::fromStdString((root / "labels.json").string()));
    // The generator writes each image's view ("dorsal"): the results are split by it too.
    auto* split_by = view.findChild<QLineEdit*>(QStringLiteral("splitBy"));
    QVERIFY(split_by);
    QTest::keyClicks(split_by, QStringLiteral("view, hand"));
    QSignalSpy done(&view, &ui::EvaluationView::finished);
    view.start();
    QVERIFY(view.running());
    QVERIFY(done.wait(120000));
    QVERIFY2(done.first().at(0).toBool(), qPrintable(done.first().at(1).toString()));
    QVERIFY(view.lastRun());
    QCOMPARE(static_cast<int>(view.lastRun()->images.size()), 3);
    int view_splits = 0;
    for (const auto& g : view.lastRun()->summary.splits)
      if (g.key == "field:view") {
        ++view_splits;
        QCOMPARE(QString::fromStdString(g.value), QStringLiteral("dorsal"));
        QCOMPARE(g.images, 3);
      }
    QCOMPARE(view_splits, 1);
    QVERIFY(view.findChild<QTextBrowser*>()->toMarkdown().contains(QStringLiteral("field:view")));
    auto* figures = view.findChildren<QTabWidget*>().last();
    QCOMPARE(figures->count(), 7);
  }

  void unknownSplitFieldGivesTheMessage() {
    QTemporaryDir dir;
    QFile f(dir.filePath(QStringLiteral("labels.json")));
    QVERIFY(f.open(QIODevice::WriteOnly));
    f.write(R"({"images": [{"id": 1, "file_name": "a.png", "width": 40, "height": 30}],
               "annotations": []})");
    f.close();
    ui::EvaluationView view;
    view.setLabelsFile(f.fileName());
    QTest::keyClicks(view.findChild<QLineEdit*>(QStringLiteral("splitBy")),
                     QStringLiteral("annotator"));
    QSignalSpy done(&view, &ui::EvaluationView::finished);
    view.start();
    QVERIFY(done.wait(30000));
    QVERIFY(!done.first().at(0).toBool());
    QVERIFY2(done.first().at(1).toString().contains(QStringLiteral("split field annotator: no image")),
             qPrintable(done.first().at(1).toString()));
  }

  void badLabelsFileGivesTheMessage() {
    QTemporaryDir dir;
    QFile f(dir.filePath(QStringLiteral("bad.json")));
    QVERIFY(f.open(QIODevice::WriteOnly));
    f.write("{\"images\": 3}");
    f.close();
    ui::EvaluationView view;
    view.setLabelsFile(f.fileName());
    QSignalSpy done(&view, &ui::EvaluationView::finished);
    view.start();
    QVERIFY(done.wait(30000));
    QVERIFY(!done.first().at(0).toBool());
    QVERIFY(done.first().at(1).toString().contains(QStringLiteral("bad.json")));
  }
};

FJ_QTEST_MAIN(EvaluationViewTest)
#include "evaluation_view_test.moc"
