#include "session.h"

#include <QBuffer>
#include <QDir>
#include <QFile>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QRegularExpression>
#include <QSaveFile>

namespace fj::ui {
namespace {

constexpr int kSessionVersion = 1;

void writeAtomically(const QString& path, const QByteArray& data) {
  QSaveFile f(path);
  if (!f.open(QIODevice::WriteOnly))
    throw SessionError(QObject::tr("Cannot write %1: %2").arg(path, f.errorString()).toStdString());
  if (f.write(data) != data.size() || !f.commit())
    throw SessionError(QObject::tr("Cannot write %1: %2").arg(path, f.errorString()).toStdString());
}

QByteArray png(const QImage& image) {
  QByteArray bytes;
  QBuffer buffer(&bytes);
  buffer.open(QIODevice::WriteOnly);
  image.save(&buffer, "PNG");
  return bytes;
}

[[noreturn]] void bad(const QString& file, const QString& what) {
  throw SessionError(QObject::tr("%1: %2").arg(file, what).toStdString());
}

}  // namespace

bool Session::validPatientCode(const QString& code) {
  static const QRegularExpression re(QStringLiteral("^[A-Za-z0-9_-]{1,32}$"));
  return re.match(code).hasMatch();
}

void Session::addStableSet(const core::DetectionResult& r, const QImage& frame) {
  StableJointSet s;
  s.time = QDateTime::currentDateTimeUtc();
  s.hand = QString::fromLatin1(core::toString(r.hand).data());
  s.finger_width_px = r.finger_width_px;
  s.frame = frame;
  for (core::Finger f : core::kAllFingers) {
    const auto& fr = r.fingers[core::idx(f)];
    const std::pair<const char*, const core::Keypoint*> joints[] = {
        {"tip", &fr.tip}, {"dip", &fr.dip}, {"pip", &fr.pip}, {"mcp", &fr.mcp}};
    for (const auto& [name, k] : joints)
      if (k->valid)
        s.joints.push_back({QString::fromLatin1(core::toString(f).data()),
                            QString::fromLatin1(name), k->pos.x, k->pos.y, k->confidence});
  }
  stable_sets.push_back(std::move(s));
}

void Session::save(const QString& folder) const {
  QDir dir(folder);
  if (!dir.mkpath(QStringLiteral("stable")))
    throw SessionError(QObject::tr("Cannot create the folder %1").arg(folder).toStdString());
  QJsonObject root;
  root[QStringLiteral("version")] = kSessionVersion;
  root[QStringLiteral("patient_code")] = patient_code;
  root[QStringLiteral("hands")] = QJsonArray::fromStringList(hands);
  root[QStringLiteral("camera")] = camera;
  root[QStringLiteral("created")] = created.toString(Qt::ISODateWithMs);
  root[QStringLiteral("notes")] = notes;
  root[QStringLiteral("detector_options_yaml")] = detector_options_yaml;
  if (!background.isNull()) {
    writeAtomically(dir.filePath(QStringLiteral("background.png")), png(background));
    root[QStringLiteral("background")] = QStringLiteral("background.png");
  }
  QJsonArray sets;
  for (int i = 0; i < stable_sets.size(); ++i) {
    const StableJointSet& s = stable_sets[i];
    QJsonObject o;
    o[QStringLiteral("time")] = s.time.toString(Qt::ISODateWithMs);
    o[QStringLiteral("hand")] = s.hand;
    o[QStringLiteral("finger_width_px")] = s.finger_width_px;
    QJsonArray joints;
    for (const auto& j : s.joints)
      joints.append(QJsonObject{{QStringLiteral("finger"), j.finger},
                                {QStringLiteral("joint"), j.joint},
                                {QStringLiteral("x"), j.x},
                                {QStringLiteral("y"), j.y},
                                {QStringLiteral("confidence"), j.confidence}});
    o[QStringLiteral("joints")] = joints;
    if (!s.frame.isNull()) {
      const QString name = QStringLiteral("stable/%1.png").arg(i + 1, 3, 10, QLatin1Char('0'));
      writeAtomically(dir.filePath(name), png(s.frame));
      o[QStringLiteral("frame")] = name;
    } else if (!s.frame_file.isEmpty()) {
      o[QStringLiteral("frame")] = s.frame_file;
    }
    sets.append(o);
  }
  root[QStringLiteral("stable_sets")] = sets;
  // The JSON last: a crash before this point leaves the previous session.json in place.
  writeAtomically(dir.filePath(QStringLiteral("session.json")),
                  QJsonDocument(root).toJson(QJsonDocument::Indented));
}

Session Session::load(const QString& folder) {
  const QDir dir(folder);
  const QString file = dir.filePath(QStringLiteral("session.json"));
  QFile f(file);
  if (!f.exists()) bad(file, QObject::tr("no session.json in this folder"));
  if (!f.open(QIODevice::ReadOnly)) bad(file, f.errorString());
  QJsonParseError err{};
  const QJsonDocument doc = QJsonDocument::fromJson(f.readAll(), &err);
  if (err.error != QJsonParseError::NoError)
    bad(file, QObject::tr("not valid JSON (%1)").arg(err.errorString()));
  if (!doc.isObject()) bad(file, QObject::tr("not a session file"));
  const QJsonObject root = doc.object();
  if (root.value(QStringLiteral("version")).toInt() != kSessionVersion)
    bad(file, QObject::tr("unsupported session version"));
  Session s;
  s.patient_code = root.value(QStringLiteral("patient_code")).toString();
  if (!validPatientCode(s.patient_code))
    bad(file, QObject::tr("patient_code is missing or invalid"));
  for (const auto& h : root.value(QStringLiteral("hands")).toArray()) s.hands << h.toString();
  s.camera = root.value(QStringLiteral("camera")).toString();
  s.created =
      QDateTime::fromString(root.value(QStringLiteral("created")).toString(), Qt::ISODateWithMs);
  s.notes = root.value(QStringLiteral("notes")).toString();
  s.detector_options_yaml = root.value(QStringLiteral("detector_options_yaml")).toString();
  if (root.contains(QStringLiteral("background"))) {
    const QString bg = dir.filePath(root.value(QStringLiteral("background")).toString());
    if (!s.background.load(bg)) bad(bg, QObject::tr("cannot read the empty-table frame"));
  }
  for (const auto& v : root.value(QStringLiteral("stable_sets")).toArray()) {
    const QJsonObject o = v.toObject();
    StableJointSet set;
    set.time = QDateTime::fromString(o.value(QStringLiteral("time")).toString(), Qt::ISODateWithMs);
    set.hand = o.value(QStringLiteral("hand")).toString();
    set.finger_width_px = o.value(QStringLiteral("finger_width_px")).toDouble();
    for (const auto& jv : o.value(QStringLiteral("joints")).toArray()) {
      const QJsonObject j = jv.toObject();
      if (!j.value(QStringLiteral("x")).isDouble() || !j.value(QStringLiteral("y")).isDouble())
        bad(file, QObject::tr("a joint of a stable set has no x/y"));
      set.joints.push_back({j.value(QStringLiteral("finger")).toString(),
                            j.value(QStringLiteral("joint")).toString(),
                            j.value(QStringLiteral("x")).toDouble(),
                            j.value(QStringLiteral("y")).toDouble(),
                            j.value(QStringLiteral("confidence")).toDouble()});
    }
    set.frame_file = o.value(QStringLiteral("frame")).toString();
    if (!set.frame_file.isEmpty() && !set.frame.load(dir.filePath(set.frame_file)))
      bad(dir.filePath(set.frame_file), QObject::tr("cannot read the frame of a stable set"));
    s.stable_sets.push_back(std::move(set));
  }
  return s;
}

}  // namespace fj::ui
