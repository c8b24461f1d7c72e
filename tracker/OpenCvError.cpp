#include "tracker/OpenCvError.h"

namespace hd {

std::string openCvErrorText(const cv::Exception& e) {
    std::string text = e.what();
    for (char& c : text)
        if (static_cast<unsigned char>(c) < 0x20 || c == 0x7f) c = ' ';
    while (!text.empty() && text.back() == ' ') text.pop_back();
    return text;
}

}  // namespace hd
