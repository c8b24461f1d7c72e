#pragma once
// TrackerOverlay: draws a MotionFrame onto its video frame (parts, support rings and chains,
// states, shapes, face roll) for `handdrive track --overlay` and for looking at failures.

#include <opencv2/core/mat.hpp>

#include "tracker/MotionFrame.h"

namespace hd {

/// Draws onto an 8-bit BGR image in place. Lost parts are not drawn; occluded ones are dashed grey.
void drawTrackerOverlay(cv::Mat& bgr, const MotionFrame& frame);

}  // namespace hd
