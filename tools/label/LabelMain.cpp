// handdrive-label: draws hand-made labels (a MotionCsv) back onto the image or video frame they
// describe, with an optional coordinate grid and zoom, and writes a PNG to look at. It is the check
// of labels made by eye: label, draw, view, correct.
//
//   handdrive-label --media tests/data/real/messi.jpg [--labels tests/data/real/messi.csv]
//                   [--frame 0] [--grid 20] [--zoom 2] [--crop x,y,w,h] [--mirrored]
//                   [--tracked tracked.csv [--tracked-frame N]] --out /tmp/l.png
//
// Right hand red, left hand blue, face green: a cross at the centre, a circle of the labelled
// radius and the part's name. "Right" is the person's own right hand; for a camera that does not
// mirror it appears on the image's left (the legend says which way the item is). `--tracked` also
// draws a tracker's estimates (a MotionCsv, e.g. from `tracker_real --out-dir`) as squares in the
// same colours, joined to the label by a line, so a wrong estimate can be seen at once.

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <opencv2/videoio.hpp>

#include "tools/synth/ToolCli.h"
#include "tracker/MotionCsv.h"

namespace {

constexpr std::string_view kTool = "handdrive-label";

int fail(const std::string& message) { return hd::tools::failWith(kTool, message); }

/// Frame `index` of an image (index 0 only) or a video file; empty with a reason in `why` on failure.
cv::Mat loadFrame(const std::string& path, int index, std::string& why) {
    std::error_code ec;
    if (!std::filesystem::is_regular_file(path, ec)) {
        why = path + ": no such file (expected a picture or a video)";
        return {};
    }
    cv::Mat image = cv::imread(path, cv::IMREAD_COLOR);
    if (!image.empty()) {
        if (index != 0) why = path + ": a still image has only frame 0";
        return index == 0 ? image : cv::Mat{};
    }
    // FFmpeg only, as in FrameSource: CAP_ANY would also try GStreamer and gphoto2, which scans
    // every USB device (and leaks what it scanned) before giving up on a file it cannot read.
    cv::VideoCapture video(path, cv::CAP_FFMPEG);
    if (!video.isOpened()) {
        why = path + ": cannot read as an image or a video";
        return {};
    }
    cv::Mat frame;
    for (int i = 0; i <= index; ++i)
        if (!video.read(frame)) {
            why = path + ": has no frame " + std::to_string(index);
            return {};
        }
    return frame;
}

cv::Scalar partColour(hd::PartId part) {
    switch (part) {
        case hd::PartId::RightHand: return {40, 40, 230};  // BGR: red
        case hd::PartId::LeftHand: return {230, 90, 30};   // blue
        case hd::PartId::Face: return {40, 200, 40};       // green
    }
    return {255, 255, 255};
}

std::string partLabel(hd::PartId part) {
    switch (part) {
        case hd::PartId::RightHand: return "R palm";
        case hd::PartId::LeftHand: return "L palm";
        case hd::PartId::Face: return "face";
    }
    return "?";
}

/// Text with a dark outline so it reads on any background.
void putOutlined(cv::Mat& img, const std::string& text, cv::Point at, double scale, cv::Scalar colour) {
    cv::putText(img, text, at, cv::FONT_HERSHEY_SIMPLEX, scale, {0, 0, 0}, 3, cv::LINE_AA);
    cv::putText(img, text, at, cv::FONT_HERSHEY_SIMPLEX, scale, colour, 1, cv::LINE_AA);
}

}  // namespace

int main(int argc, char** argv) {
    std::string media, labels, tracked, out, crop;
    int frameIndex = 0;
    int trackedFrame = -1;
    int grid = 0;
    double zoom = 1.0;
    bool mirrored = false;
    CLI::App app{"Draws hand-made MotionCsv labels onto their image or video frame (HandDrive)"};
    app.add_option("--media", media, "image (jpg, png) or video file")->required();
    app.add_option("--labels", labels, "MotionCsv with the labels (rows of --frame are drawn); none: the frame alone");
    app.add_option("--tracked", tracked, "a tracker's MotionCsv to draw beside the labels (squares)");
    app.add_option("--tracked-frame", trackedFrame, "frame of --tracked to draw (default: its last)");
    app.add_option("--frame", frameIndex, "frame of a video (0 for a still image)");
    app.add_option("--grid", grid, "draw a coordinate grid every N source pixels, numbered (0: none)");
    app.add_option("--zoom", zoom, "scale the output by this factor (coordinates stay source pixels)");
    app.add_option("--crop", crop, "x,y,w,h: only this region of the source (source pixels)");
    app.add_flag("--mirrored", mirrored, "the item is a mirrored (selfie) view: the person's right hand is on the image's right");
    app.add_option("--out", out, "PNG to write")->required();
    if (auto rc = hd::tools::parseCommandLine(app, argc, argv, kTool)) return *rc;
    if (!(zoom > 0.0 && zoom <= 16.0)) return fail("--zoom: expected a factor in (0, 16]");
    if (grid < 0) return fail("--grid: expected a step in pixels, or 0");

    std::string why;
    cv::Mat frame = loadFrame(media, frameIndex, why);
    if (frame.empty()) return fail(why);

    cv::Rect roi(0, 0, frame.cols, frame.rows);
    if (!crop.empty()) {
        int x = 0, y = 0, w = 0, h = 0;
        if (std::sscanf(crop.c_str(), "%d,%d,%d,%d", &x, &y, &w, &h) != 4 || w <= 0 || h <= 0)
            return fail("--crop: expected x,y,w,h with a positive width and height");
        roi = cv::Rect(x, y, w, h) & cv::Rect(0, 0, frame.cols, frame.rows);
        if (roi.empty()) return fail("--crop: the region is outside the frame");
    }
    cv::Mat view;
    cv::resize(frame(roi), view, {}, zoom, zoom, zoom >= 1.0 ? cv::INTER_NEAREST : cv::INTER_AREA);
    // Source pixel -> output pixel (pixel centres: source x maps to (x - roi.x + 0.5) * zoom).
    auto toView = [&](double x, double y) {
        return cv::Point(static_cast<int>((x - roi.x + 0.5) * zoom), static_cast<int>((y - roi.y + 0.5) * zoom));
    };
    const double textScale = std::clamp(view.cols / 1400.0, 0.35, 0.8);

    if (grid > 0) {
        for (int x = (roi.x + grid - 1) / grid * grid; x < roi.x + roi.width; x += grid) {
            const int vx = toView(x, 0).x;
            const bool major = (x / grid) % 5 == 0;
            cv::line(view, {vx, 0}, {vx, view.rows - 1}, major ? cv::Scalar(0, 255, 255) : cv::Scalar(160, 160, 160), 1);
            putOutlined(view, std::to_string(x), {vx + 2, 12}, textScale, {0, 255, 255});
        }
        for (int y = (roi.y + grid - 1) / grid * grid; y < roi.y + roi.height; y += grid) {
            const int vy = toView(0, y).y;
            const bool major = (y / grid) % 5 == 0;
            cv::line(view, {0, vy}, {view.cols - 1, vy}, major ? cv::Scalar(0, 255, 255) : cv::Scalar(160, 160, 160), 1);
            putOutlined(view, std::to_string(y), {2, vy - 2}, textScale, {0, 255, 255});
        }
    }

    int drawn = 0;
    std::optional<hd::MotionFrame> estimate;  // the tracked frame drawn, if any
    if (!tracked.empty()) {
        const auto frames = hd::readMotionCsv(tracked);
        if (!frames) return fail(frames.error());
        if (frames->empty()) return fail(tracked + ": has no frame");
        const auto it = trackedFrame < 0 ? frames->end() - 1
                                         : std::find_if(frames->begin(), frames->end(),
                                                        [&](const hd::MotionFrame& f) { return f.frameIndex == trackedFrame; });
        if (it == frames->end()) return fail(tracked + ": has no rows for frame " + std::to_string(trackedFrame));
        for (const hd::PartId part : hd::kAllParts) {
            const hd::PartEstimate& p = (*it)[part];
            if (p.state == hd::TrackState::Lost) continue;
            const cv::Point c = toView(p.x, p.y);
            const int r = std::max(3, static_cast<int>(p.radius * zoom));
            cv::rectangle(view, cv::Rect(c.x - r, c.y - r, 2 * r, 2 * r), partColour(part), 1, cv::LINE_AA);
            cv::drawMarker(view, c, partColour(part), cv::MARKER_TILTED_CROSS, 10, 2);
            putOutlined(view, "est. " + partLabel(part), {c.x - r, c.y - r - 4}, textScale, partColour(part));
        }
        estimate = *it;
    }
    if (!labels.empty()) {
        const auto frames = hd::readMotionCsv(labels);
        if (!frames) return fail(frames.error());
        const auto it = std::find_if(frames->begin(), frames->end(),
                                     [&](const hd::MotionFrame& f) { return f.frameIndex == frameIndex; });
        if (it == frames->end()) return fail(labels + ": has no rows for frame " + std::to_string(frameIndex));
        for (const hd::PartId part : hd::kAllParts) {
            const hd::PartEstimate& p = (*it)[part];
            if (p.state == hd::TrackState::Lost) continue;  // labelled as not in view
            const cv::Scalar colour = partColour(part);
            const cv::Point c = toView(p.x, p.y);
            const int r = std::max(2, static_cast<int>(p.radius * zoom));
            if (estimate && (*estimate)[part].state != hd::TrackState::Lost)
                cv::line(view, c, toView((*estimate)[part].x, (*estimate)[part].y), colour, 1, cv::LINE_AA);
            cv::circle(view, c, r, colour, 2, cv::LINE_AA);
            cv::drawMarker(view, c, colour, cv::MARKER_CROSS, 12, 2);
            char text[64];
            std::snprintf(text, sizeof text, "%s (%.0f,%.0f)%s", partLabel(part).c_str(), p.x, p.y,
                          p.state == hd::TrackState::Occluded ? " occl." : "");
            putOutlined(view, text, {c.x + r + 3, c.y + 4}, textScale * 1.2, colour);
            ++drawn;
        }
    }
    char legend[160];
    std::snprintf(legend, sizeof legend, "%dx%d frame %d, %s: person's right hand on the image's %s", frame.cols, frame.rows,
                  frameIndex, mirrored ? "mirrored" : "not mirrored", mirrored ? "right" : "left");
    putOutlined(view, legend, {4, view.rows - 6}, textScale, {255, 255, 255});

    if (!cv::imwrite(out, view)) return fail(out + ": cannot write the PNG");
    std::printf("%s: %d labelled part(s) drawn\n", out.c_str(), drawn);
    return 0;
}
