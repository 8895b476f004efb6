// The built-in demo source: the synthetic generator's looping demo scene (a hand enters, settles,
// holds still, moves once, holds still again and leaves), delivered like a camera at `fps`.
#pragma once

#include <memory>
#include <opencv2/core.hpp>

#include "sources/frame_source.h"

namespace fj::core {

// `size` of the frames; the scene's empty-table frame is available for the background capture.
std::unique_ptr<FrameSource> makeDemoSource(cv::Size size = {640, 480}, double fps = 15.0);

}  // namespace fj::core
