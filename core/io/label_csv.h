// CSV export of a labels file, for spreadsheets and statistics tools.
#pragma once

#include <string>

#include "io/coco.h"

namespace fj::core {

// One row per image and keypoint (21 per image, in the layout's order), after a header row:
//   file_name,image_id,subject_id,hand,table,keypoint,x,y,visibility,state,finger_width_px,flagged
// x and y are image px (origin at the centre of the top-left pixel), empty when not labelled;
// state is "visible", "estimated", "absent" or "unlabelled". Fields are quoted where they hold a
// comma, quote or line break (RFC 4180); lines end in "\n".
std::string labelsToCsv(const CocoDataset& dataset);

}  // namespace fj::core
