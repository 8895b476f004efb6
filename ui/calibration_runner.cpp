#include "calibration_runner.h"

#include <QMetaObject>
#include <QPointer>

#include "detector/errors.h"

namespace fj::ui {

CalibrationRunner::CalibrationRunner(QObject* parent) : QObject(parent) {}

CalibrationRunner::~CalibrationRunner() {
  cancel();
  join();
}

void CalibrationRunner::join() {
  if (worker_.joinable()) worker_.join();
}

void CalibrationRunner::cancel() {
  cancel_ = true;
}

QString CalibrationRunner::start(const QString& pairs_dir, const QString& board,
                                 const QString& table_pair) {
  if (running_) return tr("A calibration is already running.");
  join();
  core::CalibrationOptions options;
  std::vector<core::CalibrationPair> pairs;
  try {
    options.board = core::BoardSpec::parse(board.trimmed().toStdString());
    if (!table_pair.trimmed().isEmpty()) options.table_pair = table_pair.trimmed().toStdString();
    options.check();
    pairs = core::findCalibrationPairs(pairs_dir.toStdString());
  } catch (const core::Error& e) {
    return QString::fromStdString(e.what());
  }
  cancel_ = false;
  running_ = true;
  report_.reset();
  worker_ = std::thread([this, pairs = std::move(pairs), options] {
    bool ok = false;
    QString message;
    std::optional<core::CalibrationReport> report;
    try {
      report = core::calibrateStereo(pairs, options,
                                     [this](int done, int total, const std::string& what) {
                                       QMetaObject::invokeMethod(
                                           this,
                                           [this, done, total, w = QString::fromStdString(what)] {
                                             emit progress(done, total, w);
                                           },
                                           Qt::QueuedConnection);
                                       return !cancel_.load();
                                     });
      ok = true;
      message = describe(*report);
    } catch (const core::CalibrationCancelled&) {
      message = tr("Calibration cancelled.");
    } catch (const core::Error& e) {
      message = tr("Calibration failed: %1").arg(QString::fromStdString(e.what()));
    } catch (const std::exception& e) {
      message = tr("Calibration failed: %1").arg(QString::fromUtf8(e.what()));
    }
    QMetaObject::invokeMethod(
        this,
        [this, ok, message, report = std::move(report)]() mutable {
          report_ = std::move(report);
          running_ = false;
          join();
          emit finished(ok, message);
        },
        Qt::QueuedConnection);
  });
  return {};
}

QString CalibrationRunner::describe(const core::CalibrationReport& r) {
  QString text = tr("RMS reprojection error: left %1 px, right %2 px, stereo %3 px.")
                     .arg(r.rms_left_px, 0, 'f', 3)
                     .arg(r.rms_right_px, 0, 'f', 3)
                     .arg(r.rms_stereo_px, 0, 'f', 3);
  text += '\n' + tr("Baseline %1 mm; %2 of %3 pairs used; table frame from pair \"%4\"%5.")
                     .arg(r.calibration.baselineMm(), 0, 'f', 2)
                     .arg(r.used_pairs)
                     .arg(r.pairs.size())
                     .arg(QString::fromStdString(r.table_pair))
                     .arg(r.table_from_flat_board ? QString() : tr(" (not known to lie flat)"));
  int rejected = 0;
  for (const core::PairReport& p : r.pairs) {
    if (p.used_stereo) continue;
    if (rejected++ == 0) text += '\n' + tr("Rejected pairs:");
    text += '\n' + QStringLiteral("  %1: %2")
                       .arg(QString::fromStdString(p.name),
                            QString::fromStdString(p.detail.empty() ? p.failure : p.detail));
  }
  for (const std::string& w : r.warnings)
    text += '\n' + tr("Warning: %1").arg(QString::fromStdString(w));
  return text;
}

}  // namespace fj::ui
