// A replayed folder with an image that cannot be read: the pipeline passes over it (with a
// message naming it) and goes on with the next; a run of unreadable images ends the replay.
#include <QSignalSpy>
#include <QTemporaryDir>
#include <QtTest>
#include <opencv2/core.hpp>

#include "detector/image_io.h"
#include "pipeline.h"
#include "sources/frame_source.h"
#include "strict_main.h"

class PipelineReplayTest : public QObject {
  Q_OBJECT
 private slots:
  void anUnreadableImageIsSkipped() {
    QTemporaryDir dir;
    QVERIFY(dir.isValid());
    const cv::Mat grey(120, 160, CV_8UC3, cv::Scalar(40, 40, 40));
    fj::core::saveImage(dir.filePath("0001.png").toStdString(), grey);
    QFile bad(dir.filePath("0002.png"));
    QVERIFY(bad.open(QIODevice::WriteOnly));
    bad.write("not a png");
    bad.close();
    fj::core::saveImage(dir.filePath("0003.png").toStdString(), grey);

    fj::ui::Pipeline pipeline;
    QSignalSpy skipped(&pipeline, &fj::ui::Pipeline::frameSkipped);
    QSignalSpy processed(&pipeline, &fj::ui::Pipeline::frameProcessed);
    QSignalSpy failed(&pipeline, &fj::ui::Pipeline::sourceFailed);
    QSignalSpy ended(&pipeline, &fj::ui::Pipeline::sourceEnded);
    pipeline.start(fj::core::makeImageFolderSource(dir.path().toStdString(), 5.0, false));
    QVERIFY(ended.wait(10000));
    QTRY_COMPARE_WITH_TIMEOUT(processed.count(), 2, 5000);  // 0001 and 0003
    QCOMPARE(skipped.count(), 1);
    QVERIFY2(skipped.first().first().toString().contains(QStringLiteral("0002.png")),
             qPrintable(skipped.first().first().toString()));
    QCOMPARE(failed.count(), 0);
    pipeline.stop();
  }

  void aRunOfUnreadableImagesEndsTheReplay() {
    QTemporaryDir dir;
    QVERIFY(dir.isValid());
    for (int i = 1; i <= 6; ++i) {
      QFile bad(dir.filePath(QStringLiteral("%1.png").arg(i, 4, 10, QLatin1Char('0'))));
      QVERIFY(bad.open(QIODevice::WriteOnly));
      bad.write("not a png");
    }
    fj::ui::Pipeline pipeline;
    QSignalSpy skipped(&pipeline, &fj::ui::Pipeline::frameSkipped);
    QSignalSpy failed(&pipeline, &fj::ui::Pipeline::sourceFailed);
    pipeline.start(fj::core::makeImageFolderSource(dir.path().toStdString(), 20.0, false));
    QVERIFY(failed.wait(10000));
    QCOMPARE(skipped.count(), 4);
    pipeline.stop();
  }
};

FJ_QTEST_MAIN(PipelineReplayTest)
#include "pipeline_replay_test.moc"
