// The hand skeleton template of the labelling tool: which points are labelled and in what order,
// their display names, colours and keys. Indices are those of the 21-point layout (io/coco.h).
#pragma once

#include <QColor>
#include <QString>
#include <vector>

#include "detector/types.h"

namespace fj::ui::labelling {

// The points an image needs before it counts as done.
enum class PointSet {
  Project15,  // MCP, PIP (thumb: IP) and tip of each finger: what the project's labels hold
  Full21      // all 21 points, DIPs, thumb CMC and wrist included
};

// The guided placement order: thumb MCP, IP, tip, then MCP, PIP, (DIP,) tip of index..little;
// Full21 ends with thumb CMC and wrist.
const std::vector<int>& guidedOrder(PointSet set);
bool inPointSet(PointSet set, int keypoint);
int pointSetSize(PointSet set);

// -1 for the wrist, else the finger (thumb CMC belongs to the thumb).
int fingerOf(int keypoint);
// The joint kind a keypoint is, for the joint keys (M, P, D, T); the thumb's IP counts as PIP,
// thumb CMC and wrist have none (returns false).
bool jointKindOf(int keypoint, core::JointKind* kind);
// The keypoint of `finger` with the joint kind `kind`, or -1 (the thumb has no DIP).
int keypointOf(core::Finger finger, core::JointKind kind);

// Translated display name: "thumb MCP", "thumb IP", "index PIP", "wrist", ...
QString pointDisplayName(int keypoint);
// The short name drawn beside a point: "MCP", "IP", "PIP", "DIP", "tip", "CMC", "wrist".
QString pointShortName(int keypoint);
// The keys that jump to a point, as shown in the point list ("2 P", "0").
QString pointKeysText(int keypoint);

// The colour of a finger's points and lines; grey for the wrist.
QColor fingerColour(int keypoint);

}  // namespace fj::ui::labelling
