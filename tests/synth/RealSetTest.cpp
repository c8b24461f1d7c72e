// RealSet: the real test set's manifest and label files (tools/bench/RealSet.h), and the sets
// committed under tests/data/ themselves: every item's media and labels load; the tracker acquires
// every still of tests/data/real/ (held out: this guards, nothing is tuned on it) and finds the
// raised hands of tests/data/real_tuning/ that the acquisition was tuned on.
#include "tools/bench/RealSet.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <optional>
#include <sstream>

#include <gtest/gtest.h>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/videoio.hpp>

#include "tracker/Tracker.h"

namespace {

using hd::bench::Mirroring;
using hd::bench::readRealSet;

// A still tracked as tools/bench/tracker_real tracks it: 60 identical frames at 30 fps; the last
// frame's estimate. Empty when the tracker has no Haar cascade (the caller then skips).
std::optional<hd::MotionFrame> trackStill(const cv::Mat& image, Mirroring mirroring) {
    hd::TrackerSettings settings;
    settings.mirrored = mirroring == Mirroring::Yes;
    hd::Tracker tracker(settings);
    if (tracker.faceDetectorMessage().find("no Haar cascade") != std::string::npos) return std::nullopt;
    hd::MotionFrame m;
    for (int i = 0; i < 60; ++i) m = tracker.track(image, i, i / 30.0);
    return m;
}

TEST(RealSet, ReadsItemsJoinsPathsAndSkipsComments) {
    std::istringstream in(
        "# a comment\n"
        "\n"
        "item,media,labels,mirrored\r\n"
        "a,a.jpg,a.csv,no\n"
        "b,/abs/b.mp4,sub/b.csv,yes\n"
        "c,c.png,c.csv,unknown\n");
    const auto items = readRealSet(in, "set.csv", "base");
    ASSERT_TRUE(items) << items.error();
    ASSERT_EQ(items->size(), 3u);
    EXPECT_EQ((*items)[0].name, "a");
    EXPECT_EQ((*items)[0].mediaPath, (std::filesystem::path("base") / "a.jpg").string());
    EXPECT_EQ((*items)[0].mirroring, Mirroring::No);
    EXPECT_EQ((*items)[1].mediaPath, "/abs/b.mp4");
    EXPECT_EQ((*items)[1].labelsPath, (std::filesystem::path("base") / "sub/b.csv").string());
    EXPECT_EQ((*items)[1].mirroring, Mirroring::Yes);
    EXPECT_EQ((*items)[2].mirroring, Mirroring::Unknown);
}

TEST(RealSet, ErrorsNameTheLine) {
    auto error = [](const std::string& text) {
        std::istringstream in(text);
        const auto items = readRealSet(in, "set.csv", "");
        return items ? std::string("no error") : items.error();
    };
    EXPECT_EQ(error(""), "set.csv: empty manifest, expected the header 'item,media,labels,mirrored'");
    EXPECT_EQ(error("item,media\n"), "set.csv:1: expected the header 'item,media,labels,mirrored'");
    EXPECT_EQ(error("item,media,labels,mirrored\n"), "set.csv: the manifest lists no item");
    EXPECT_EQ(error("item,media,labels,mirrored\na,a.jpg,a.csv\n"),
              "set.csv:2: expected 4 comma-separated fields (item,media,labels,mirrored), got 3");
    EXPECT_EQ(error("item,media,labels,mirrored\na,a.jpg,a.csv,maybe\n"),
              "set.csv:2: field 'mirrored': expected yes, no or unknown, got 'maybe'");
    EXPECT_EQ(error("item,media,labels,mirrored\na,,a.csv,no\n"), "set.csv:2: field 2: expected a non-empty value");
    EXPECT_EQ(error("item,media,labels,mirrored\na,a.jpg,a.csv,no\na,b.jpg,b.csv,no\n"), "set.csv:3: item 'a' is listed twice");
}

std::string writeTemp(const std::string& name, const std::string& text) {
    const auto path = std::filesystem::temp_directory_path() / name;
    std::ofstream(path) << text;
    return path.string();
}

TEST(RealSet, LabelsAreCheckedForRadiusAndBounds) {
    const std::string header = "frame,time_s,part,x_px,y_px,z,radius_px,state,shape,roll_deg\n";
    const std::string good = writeTemp("realset_good.csv", header +
                                                               "0,0,right_hand,10,20,1,5,tracking,unknown,\n"
                                                               "0,0,left_hand,0,0,1,0,lost,unknown,\n"
                                                               "0,0,face,50,30,1,12,tracking,,\n");
    const auto frames = hd::bench::readRealLabels(good, 64, 48);
    ASSERT_TRUE(frames) << frames.error();
    ASSERT_EQ(frames->size(), 1u);
    EXPECT_FLOAT_EQ((*frames)[0][hd::PartId::Face].x, 50.0f);
    EXPECT_EQ((*frames)[0][hd::PartId::LeftHand].state, hd::TrackState::Lost);  // out of view: no radius needed

    const std::string outside = writeTemp("realset_outside.csv", header +
                                                                     "0,0,right_hand,70,20,1,5,tracking,unknown,\n"
                                                                     "0,0,left_hand,5,5,1,5,tracking,unknown,\n"
                                                                     "0,0,face,50,30,1,12,tracking,,\n");
    const auto bad = hd::bench::readRealLabels(outside, 64, 48);
    ASSERT_FALSE(bad);
    EXPECT_EQ(bad.error(), outside + ": frame 0, right_hand: position outside the 64x48 frame");

    const std::string noRadius = writeTemp("realset_noradius.csv", header +
                                                                       "0,0,right_hand,10,20,1,5,tracking,unknown,\n"
                                                                       "0,0,left_hand,5,5,1,5,tracking,unknown,\n"
                                                                       "0,0,face,50,30,1,0,tracking,,\n");
    const auto bad2 = hd::bench::readRealLabels(noRadius, 64, 48);
    ASSERT_FALSE(bad2);
    EXPECT_EQ(bad2.error(), noRadius + ": frame 0, face: expected a positive radius_px");
}

// A clip as tracker_real tracks it (loadRealClip): a still is repeated and scored at its end; a
// video's labels must lie within the frames read, and the error says when the reading stopped
// short of the video.
TEST(RealSet, ClipsRepeatAStillAndCheckAVideosLabels) {
    const std::string header = "frame,time_s,part,x_px,y_px,z,radius_px,state,shape,roll_deg\n";
    auto labelsAt = [&](const std::string& name, int frame) {
        const std::string f = std::to_string(frame);
        return writeTemp(name, header + f + ",0,right_hand,10,20,1,5,tracking,unknown,\n" + f +
                                   ",0,left_hand,40,20,1,5,tracking,unknown,\n" + f + ",0,face,30,10,1,8,tracking,,\n");
    };
    const cv::Mat frame(48, 64, CV_8UC3, cv::Scalar(90, 120, 160));
    const std::string still = (std::filesystem::temp_directory_path() / "realclip_still.png").string();
    ASSERT_TRUE(cv::imwrite(still, frame));
    const hd::bench::RealItem stillItem{"still", still, labelsAt("realclip_still.csv", 0), Mirroring::No};
    const auto clip = hd::bench::loadRealClip(stillItem, 6, 2);
    ASSERT_TRUE(clip) << clip.error();
    EXPECT_TRUE(clip->still);
    ASSERT_EQ(clip->frames.size(), 1u);
    ASSERT_EQ(clip->order.size(), 6u);
    EXPECT_DOUBLE_EQ(clip->timesS[3], 0.1);
    EXPECT_FALSE(clip->labels[3]);
    EXPECT_TRUE(clip->labels[4] && clip->labels[5]);
    const auto tooMany = hd::bench::loadRealClip(stillItem, 6, 7);
    ASSERT_FALSE(tooMany);
    EXPECT_EQ(tooMany.error(), "still: expected 1 <= score frames <= still frames");

    const std::string video = (std::filesystem::temp_directory_path() / "realclip_video.avi").string();
    {
        cv::VideoWriter writer(video, cv::VideoWriter::fourcc('M', 'J', 'P', 'G'), 30.0, frame.size());
        ASSERT_TRUE(writer.isOpened());
        for (int i = 0; i < 5; ++i) writer.write(frame);
    }
    const std::string late = labelsAt("realclip_late.csv", 4);
    const auto whole = hd::bench::loadRealClip({"video", video, late, Mirroring::No}, 6, 2);
    ASSERT_TRUE(whole) << whole.error();
    EXPECT_FALSE(whole->still);
    EXPECT_EQ(whole->frames.size(), 5u);
    EXPECT_TRUE(whole->labels[4]);
    const auto cut = hd::bench::loadRealClip({"video", video, late, Mirroring::No}, 6, 2, 3);
    ASSERT_FALSE(cut);
    EXPECT_EQ(cut.error(), late + ": labels frame 4 of a video with 3 frames read (at most 3 are read)");
    const std::string past = labelsAt("realclip_past.csv", 9);
    const auto beyond = hd::bench::loadRealClip({"video", video, past, Mirroring::No}, 6, 2);
    ASSERT_FALSE(beyond);
    EXPECT_EQ(beyond.error(), past + ": labels frame 9 of a video with 5 frames");

    const std::string missing = (std::filesystem::temp_directory_path() / "realclip_missing.jpg").string();
    std::filesystem::remove(missing);
    const auto none = hd::bench::loadRealClip({"missing", missing, late, Mirroring::No}, 6, 2);
    ASSERT_FALSE(none);
    EXPECT_EQ(none.error(), missing + ": no such file");
    const std::string garbage = writeTemp("realclip_garbage.jpg", "not a picture\n");
    const auto unreadable = hd::bench::loadRealClip({"garbage", garbage, late, Mirroring::No}, 6, 2);
    ASSERT_FALSE(unreadable);
    EXPECT_EQ(unreadable.error(), garbage + ": cannot read as an image or a video (no frame decodes)");
}

// The committed set: every item's media loads (a still at most 640 wide, a video too), and its
// labels load and lie inside the frame; a still shows the face and both hands.
TEST(RealSet, CommittedSetLoads) {
    const auto items = readRealSet(std::string(HANDDRIVE_SOURCE_DIR) + "/tests/data/real/items.csv");
    ASSERT_TRUE(items) << items.error();
    EXPECT_GE(items->size(), 6u);
    for (const auto& item : *items) {
        cv::Mat first = cv::imread(item.mediaPath, cv::IMREAD_COLOR);
        const bool still = !first.empty();
        if (!still) {
            cv::VideoCapture video(item.mediaPath);
            ASSERT_TRUE(video.isOpened()) << item.mediaPath;
            ASSERT_TRUE(video.read(first)) << item.mediaPath;
        }
        EXPECT_LE(first.cols, 640) << item.mediaPath;
        const auto labels = hd::bench::readRealLabels(item.labelsPath, first.cols, first.rows);
        ASSERT_TRUE(labels) << labels.error();
        if (still) {
            ASSERT_EQ(labels->size(), 1u) << item.name << ": a still has one labelled frame";
            for (const hd::PartId part : hd::kAllParts)
                EXPECT_NE((*labels)[0][part].state, hd::TrackState::Lost) << item.name << ": a still shows the face and both hands";
        }
        for (const auto& frame : *labels) EXPECT_NE(frame[hd::PartId::Face].state, hd::TrackState::Lost) << item.name;
    }
}

// The real tuning set (tests/data/real_tuning/): every item loads, is a still with one labelled
// frame, the face in view and at least one hand (a hand outside the picture is labelled lost).
TEST(RealSet, CommittedTuningSetLoads) {
    const auto items = readRealSet(std::string(HANDDRIVE_SOURCE_DIR) + "/tests/data/real_tuning/items.csv");
    ASSERT_TRUE(items) << items.error();
    EXPECT_GE(items->size(), 12u);
    int handsInView = 0;
    for (const auto& item : *items) {
        const cv::Mat still = cv::imread(item.mediaPath, cv::IMREAD_COLOR);
        ASSERT_FALSE(still.empty()) << item.mediaPath;
        const auto labels = hd::bench::readRealLabels(item.labelsPath, still.cols, still.rows);
        ASSERT_TRUE(labels) << labels.error();
        ASSERT_EQ(labels->size(), 1u) << item.name << ": a still has one labelled frame";
        const hd::MotionFrame& f = (*labels)[0];
        EXPECT_NE(f[hd::PartId::Face].state, hd::TrackState::Lost) << item.name;
        const int hands = (f[hd::PartId::RightHand].state != hd::TrackState::Lost) +
                          (f[hd::PartId::LeftHand].state != hd::TrackState::Lost);
        EXPECT_GE(hands, 1) << item.name;
        handsInView += hands;
    }
    EXPECT_EQ(handsInView, 18);
}

// Raised bare forearms of the real tuning set (issue 9 item 2): the hand, not the elbow. A hand
// held up beside the face (rock_0cc7ad09, right) was put at the elbow by the lap rule, and one whose
// forearm is cut in two by the upper-arm mask (four_07fdea90, left) at the elbow's stub; before
// 2026-12-22: 16.64 and 29.51 % of the diagonal off. Both must be within 3 %.
TEST(RealSet, RaisedForearmsOfTheTuningSetEndAtTheHand) {
    const auto items = readRealSet(std::string(HANDDRIVE_SOURCE_DIR) + "/tests/data/real_tuning/items.csv");
    ASSERT_TRUE(items) << items.error();
    const std::pair<std::string, hd::PartId> cases[] = {{"hagrid_rock_0cc7ad09", hd::PartId::RightHand},
                                                        {"hagrid_four_07fdea90", hd::PartId::LeftHand}};
    for (const auto& [name, part] : cases) {
        const auto item = std::find_if(items->begin(), items->end(), [&](const auto& i) { return i.name == name; });
        ASSERT_NE(item, items->end()) << name;
        const cv::Mat image = cv::imread(item->mediaPath, cv::IMREAD_COLOR);
        ASSERT_FALSE(image.empty()) << item->mediaPath;
        const auto labels = hd::bench::readRealLabels(item->labelsPath, image.cols, image.rows);
        ASSERT_TRUE(labels) << labels.error();
        const auto tracked = trackStill(image, item->mirroring);
        if (!tracked) GTEST_SKIP() << "no Haar cascade (install opencv-data)";
        const hd::MotionFrame& m = *tracked;
        const hd::PartEstimate& truth = (*labels)[0][part];
        ASSERT_NE(m[part].state, hd::TrackState::Lost) << name;
        const double diagonal = std::hypot(image.cols, image.rows);
        EXPECT_LT(std::hypot(m[part].x - truth.x, m[part].y - truth.y), 0.03 * diagonal)
            << name << ": " << hd::toString(part) << " at " << m[part].x << "," << m[part].y << ", labelled at "
            << truth.x << "," << truth.y;
    }
}

// Acquisition on real photographs (issue 9 item 1): the tracker, given a still as 60 frames at
// 30 fps (as tools/bench/tracker_real tracks it), reports the face and both hands on every still
// by itself, the face within its labelled radius. A 37 px face in front of a crowd (messi5) and a
// head tilted by about 20 degrees (mediapipe_sitting) were not acquired before 2026-12-22. The
// hands' accuracy is not guarded here (tracker_real reports it; the goal is not met yet).
TEST(RealSet, TrackerAcquiresEveryStill) {
    const auto items = readRealSet(std::string(HANDDRIVE_SOURCE_DIR) + "/tests/data/real/items.csv");
    ASSERT_TRUE(items) << items.error();
    int stills = 0;
    for (const auto& item : *items) {
        const cv::Mat image = cv::imread(item.mediaPath, cv::IMREAD_COLOR);
        if (image.empty()) continue;  // the video
        ++stills;
        const auto labels = hd::bench::readRealLabels(item.labelsPath, image.cols, image.rows);
        ASSERT_TRUE(labels) << labels.error();
        const hd::PartEstimate& truth = (*labels)[0][hd::PartId::Face];
        const auto tracked = trackStill(image, item.mirroring);
        if (!tracked) GTEST_SKIP() << "no Haar cascade (install opencv-data)";
        const hd::MotionFrame& m = *tracked;
        for (const hd::PartId part : hd::kAllParts)
            EXPECT_NE(m[part].state, hd::TrackState::Lost) << item.name << ": " << hd::toString(part) << " not found";
        if (m[hd::PartId::Face].state == hd::TrackState::Lost) continue;
        EXPECT_LT(std::hypot(m[hd::PartId::Face].x - truth.x, m[hd::PartId::Face].y - truth.y), truth.radius)
            << item.name << ": face at " << m[hd::PartId::Face].x << "," << m[hd::PartId::Face].y << ", labelled at "
            << truth.x << "," << truth.y << " (radius " << truth.radius << ")";
    }
    EXPECT_GE(stills, 8);
}

}  // namespace
