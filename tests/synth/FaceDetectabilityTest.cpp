// The synthetic face must be a face to OpenCV's stock detector too: HandDrive's tracker finds the
// face with the Haar cascades of Debian's opencv-data, on real and on synthetic frames.

#include <filesystem>

#include <gtest/gtest.h>
#include <opencv2/imgproc.hpp>
#include <opencv2/objdetect.hpp>

#include "synth/SyntheticDriver.h"

namespace hd::synth {
namespace {

constexpr const char* kCascade = "/usr/share/opencv4/haarcascades/haarcascade_frontalface_default.xml";

TEST(FaceDetectability, HaarCascadeFindsTheUprightSyntheticFace) {
    if (!std::filesystem::exists(kCascade)) GTEST_SKIP() << kCascade << " missing (install opencv-data)";
    cv::CascadeClassifier cascade(kCascade);
    ASSERT_FALSE(cascade.empty());
    int tried = 0, found = 0;
    for (const char* skin : {"light", "brown"})
        for (Background bg : {Background::Plain, Background::Cluttered}) {
            SynthConfig c;
            c.scenario = "steering";
            c.width = 320;
            c.height = 240;
            c.skin = skin;
            c.background = bg;
            c.noiseSigma = 2;
            SyntheticDriver d(c);
            cv::Mat f, grey;
            MotionFrame t;
            for (std::int64_t i : {0, 60}) {
                ASSERT_TRUE(d.render(i, f, t));
                cv::cvtColor(f, grey, cv::COLOR_BGR2GRAY);
                std::vector<cv::Rect> faces;
                cascade.detectMultiScale(grey, faces, 1.1, 3, 0, cv::Size(24, 24));
                ++tried;
                for (const auto& r : faces) {
                    const cv::Point2d c0(r.x + r.width * 0.5, r.y + r.height * 0.5);
                    if (std::hypot(c0.x - t[PartId::Face].x, c0.y - t[PartId::Face].y) < t[PartId::Face].radius * 0.5) {
                        ++found;
                        break;
                    }
                }
            }
        }
    EXPECT_GE(found, tried - 1) << found << " of " << tried << " frames";
}

}  // namespace
}  // namespace hd::synth
