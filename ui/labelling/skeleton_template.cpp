#include "labelling/skeleton_template.h"

#include <QCoreApplication>
#include <algorithm>

#include "io/coco.h"

namespace fj::ui::labelling {
namespace {

using core::Finger;
using core::JointKind;

std::vector<int> makeOrder(bool full) {
  std::vector<int> order;
  order.push_back(core::keypointIndex(Finger::Thumb, JointKind::Mcp));
  order.push_back(core::keypointIndex(Finger::Thumb, JointKind::Pip));
  order.push_back(core::keypointIndex(Finger::Thumb, JointKind::Tip));
  for (Finger f : {Finger::Index, Finger::Middle, Finger::Ring, Finger::Little}) {
    order.push_back(core::keypointIndex(f, JointKind::Mcp));
    order.push_back(core::keypointIndex(f, JointKind::Pip));
    if (full) order.push_back(core::keypointIndex(f, JointKind::Dip));
    order.push_back(core::keypointIndex(f, JointKind::Tip));
  }
  if (full) {
    order.push_back(1);  // thumb_cmc
    order.push_back(0);  // wrist
  }
  return order;
}

const char* const kContext = "fj::ui::labelling::Skeleton";

}  // namespace

const std::vector<int>& guidedOrder(PointSet set) {
  static const std::vector<int> project = makeOrder(false);
  static const std::vector<int> full = makeOrder(true);
  return set == PointSet::Full21 ? full : project;
}

bool inPointSet(PointSet set, int keypoint) {
  const auto& o = guidedOrder(set);
  return std::find(o.begin(), o.end(), keypoint) != o.end();
}

int pointSetSize(PointSet set) {
  return static_cast<int>(guidedOrder(set).size());
}

int fingerOf(int keypoint) {
  if (keypoint <= 0) return -1;
  if (keypoint <= 4) return 0;
  return 1 + (keypoint - 5) / 4;
}

bool jointKindOf(int keypoint, JointKind* kind) {
  for (Finger f : core::kAllFingers)
    for (JointKind k : {JointKind::Mcp, JointKind::Pip, JointKind::Dip, JointKind::Tip})
      if (core::keypointIndex(f, k) == keypoint) {
        *kind = k;
        return true;
      }
  return false;
}

int keypointOf(Finger finger, JointKind kind) {
  return core::keypointIndex(finger, kind);
}

QString pointShortName(int keypoint) {
  if (keypoint == 0) return QCoreApplication::translate(kContext, "wrist");
  if (keypoint == 1) return QCoreApplication::translate(kContext, "CMC");
  JointKind kind{};
  if (!jointKindOf(keypoint, &kind)) return {};
  switch (kind) {
    case JointKind::Mcp:
      return QCoreApplication::translate(kContext, "MCP");
    case JointKind::Pip:
      return fingerOf(keypoint) == 0 ? QCoreApplication::translate(kContext, "IP")
                                     : QCoreApplication::translate(kContext, "PIP");
    case JointKind::Dip:
      return QCoreApplication::translate(kContext, "DIP");
    case JointKind::Tip:
      return QCoreApplication::translate(kContext, "tip");
  }
  return {};
}

QString pointDisplayName(int keypoint) {
  if (keypoint == 0) return QCoreApplication::translate(kContext, "wrist");
  static const char* const fingers[] = {QT_TRANSLATE_NOOP("fj::ui::labelling::Skeleton", "thumb"),
                                        QT_TRANSLATE_NOOP("fj::ui::labelling::Skeleton", "index"),
                                        QT_TRANSLATE_NOOP("fj::ui::labelling::Skeleton", "middle"),
                                        QT_TRANSLATE_NOOP("fj::ui::labelling::Skeleton", "ring"),
                                        QT_TRANSLATE_NOOP("fj::ui::labelling::Skeleton", "little")};
  const int f = fingerOf(keypoint);
  if (f < 0) return {};
  //: A finger and one of its joints, e.g. "index PIP".
  return QCoreApplication::translate(kContext, "%1 %2")
      .arg(QCoreApplication::translate(kContext, fingers[f]), pointShortName(keypoint));
}

QString pointKeysText(int keypoint) {
  if (keypoint == 0) return QStringLiteral("0");
  if (keypoint == 1) return QStringLiteral("C");
  JointKind kind{};
  if (!jointKindOf(keypoint, &kind)) return {};
  const char joint = kind == JointKind::Mcp   ? 'M'
                     : kind == JointKind::Pip ? 'P'
                     : kind == JointKind::Dip ? 'D'
                                              : 'T';
  return QStringLiteral("%1 %2").arg(fingerOf(keypoint) + 1).arg(QLatin1Char(joint));
}

QColor fingerColour(int keypoint) {
  static const QColor colours[] = {QColor(0xe5, 0x39, 0x35), QColor(0xfb, 0x8c, 0x00),
                                   QColor(0x43, 0xa0, 0x47), QColor(0x1e, 0x88, 0xe5),
                                   QColor(0x8e, 0x24, 0xaa)};
  const int f = fingerOf(keypoint);
  return f < 0 ? QColor(0x75, 0x75, 0x75) : colours[f];
}

}  // namespace fj::ui::labelling
