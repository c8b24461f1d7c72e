// The synthetic face must be a face to OpenCV's stock detector too: HandDrive's tracker finds the
// face with the Haar cascades of Debian's opencv-data, on real and on synthetic frames.

#include <filesystem>

#include <gtest/gtest.h>
#include <opencv2/imgproc.hpp>
#include <opencv2/objdetect.hpp>

#include "synth/SyntheticDriver.h"
#include "tracker/FaceDetector.h"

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

namespace hd {
namespace {

/// A person sitting far back: a 320x240 synthetic frame pasted at `scale` into a plain 640x480
/// picture, so the face is far smaller than the reduced detector scan can see.
cv::Mat farAway(double scale, cv::Point2d& faceCentre, double& faceRadius) {
    synth::SynthConfig c;
    c.scenario = "steering";
    c.width = 320;
    c.height = 240;
    c.noiseSigma = 2;
    synth::SyntheticDriver d(c);
    cv::Mat f;
    MotionFrame t;
    EXPECT_TRUE(d.render(0, f, t));
    cv::Mat small;
    cv::resize(f, small, cv::Size(), scale, scale, cv::INTER_AREA);
    cv::Mat frame(480, 640, CV_8UC3, f.at<cv::Vec3b>(5, 5));
    const cv::Point off((640 - small.cols) / 2, (480 - small.rows) / 2);
    small.copyTo(frame(cv::Rect(off, small.size())));
    faceCentre = {off.x + t[PartId::Face].x * scale, off.y + t[PartId::Face].y * scale};
    faceRadius = t[PartId::Face].radius * scale;
    return frame;
}

TEST(FaceDetector, FindsAFaceTooSmallForTheReducedScan) {
    if (findFaceCascade().empty()) GTEST_SKIP() << "no Haar cascade (install opencv-data)";
    FaceDetector detector("", 160);
    ASSERT_TRUE(detector.available());
    // A 45 px face in a 640x480 frame: 11 px in the 160-pixel reduction, which sees none under 16.
    // (Smaller synthetic faces are no faces to the Haar cascades at all: the drawn features are too
    // simple below about 40 px, so real imagery has to test the 20-40 px range.)
    for (double scale : {1.0}) {
        cv::Point2d centre;
        double radius = 0.0;
        const cv::Mat frame = farAway(scale, centre, radius);
        const auto face = detector.detect(frame);
        ASSERT_TRUE(face.has_value()) << "scale " << scale << ": face of " << 2 * radius << " px not found";
        const cv::Point2d c(face->x + 0.5 * face->width, face->y + 0.5 * face->height);
        EXPECT_LT(std::hypot(c.x - centre.x, c.y - centre.y), radius) << "scale " << scale;
    }
}

TEST(FaceDetector, FindsARolledFaceTooSmallForTheReducedScan) {
    if (findFaceCascade().empty()) GTEST_SKIP() << "no Haar cascade (install opencv-data)";
    cv::Point2d centre;
    double radius = 0.0;
    const cv::Mat upright = farAway(1.0, centre, radius);
    // The head tilted by 22 degrees: the whole frame turned about its middle.
    const cv::Point2f middle(0.5f * static_cast<float>(upright.cols), 0.5f * static_cast<float>(upright.rows));
    const cv::Mat turn = cv::getRotationMatrix2D(middle, 22.0, 1.0);
    cv::Mat frame;
    cv::warpAffine(upright, frame, turn, upright.size(), cv::INTER_LINEAR, cv::BORDER_REPLICATE);
    const cv::Point2d turned(turn.at<double>(0, 0) * centre.x + turn.at<double>(0, 1) * centre.y + turn.at<double>(0, 2),
                             turn.at<double>(1, 0) * centre.x + turn.at<double>(1, 1) * centre.y + turn.at<double>(1, 2));
    // Upright, the frontal cascade sees no face there at all: only the turned scans can find it.
    cv::CascadeClassifier cascade(findFaceCascade());
    cv::Mat grey;
    cv::cvtColor(frame, grey, cv::COLOR_BGR2GRAY);
    cv::equalizeHist(grey, grey);
    std::vector<cv::Rect> upFaces;
    cascade.detectMultiScale(grey, upFaces, 1.2, 4, 0, cv::Size(20, 20));
    for (const cv::Rect& r : upFaces)
        EXPECT_GT(std::hypot(r.x + 0.5 * r.width - turned.x, r.y + 0.5 * r.height - turned.y), radius)
            << "the upright scan finds the tilted face: this test no longer tests the turned scans";
    // Upright, turned one way, turned the other: one scan per attempt.
    FaceDetector detector("", 160);
    std::optional<cv::Rect> face;
    for (int attempt = 0; attempt < 3 && !face; ++attempt) face = detector.detect(frame);
    ASSERT_TRUE(face.has_value()) << "a face of " << 2 * radius << " px tilted by 22 deg not found in 3 attempts";
    EXPECT_LT(std::hypot(face->x + 0.5 * face->width - turned.x, face->y + 0.5 * face->height - turned.y), radius);
}

TEST(FaceDetector, APlainWallHasNoFace) {
    if (findFaceCascade().empty()) GTEST_SKIP() << "no Haar cascade (install opencv-data)";
    FaceDetector detector("", 160);
    const cv::Mat wall(480, 640, CV_8UC3, cv::Scalar(180, 190, 200));
    EXPECT_FALSE(detector.detect(wall).has_value());
}

}  // namespace
}  // namespace hd
