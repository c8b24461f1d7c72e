#pragma once
// openCvErrorText: an OpenCV exception as an error message may quote it. cv::Exception::what()
// ends with a newline (and the text it quotes may hold more), and HandDrive's errors are one line
// each.

#include <string>

#include <opencv2/core.hpp>

namespace hd {

/// `e.what()` on one line: control characters become spaces, trailing spaces are dropped.
std::string openCvErrorText(const cv::Exception& e);

}  // namespace hd
