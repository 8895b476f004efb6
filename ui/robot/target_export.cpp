#include "robot/target_export.h"

#include <QCoreApplication>
#include <QDateTime>
#include <QSaveFile>

#include "stereo/stereo_json.h"
#include "io/json_text.h"

namespace fj::ui {

QString exportTargets(const QString& path, const core::StereoResult& result,
                      const Eigen::Matrix4d& table_to_robot, const core::TargetOptions& options) {
  auto tr = [](const char* text) {
    return QCoreApplication::translate("fj::ui::TargetExport", text);
  };
  if (result.targets.empty())
    return tr("There are no scan targets to export yet: hold the hand still until it is stable.");
  const QByteArray text = QByteArray::fromStdString(
      core::jsonText(core::targetsDocument(result, table_to_robot,
                                           QDateTime::currentMSecsSinceEpoch(), options),
                     2) +
      "\n");
  QSaveFile file(path);
  if (!file.open(QIODevice::WriteOnly))
    return tr("Cannot write %1: %2").arg(path, file.errorString());
  if (file.write(text) != text.size() || !file.commit())
    return tr("Cannot write %1: %2").arg(path, file.errorString());
  return {};
}

}  // namespace fj::ui
