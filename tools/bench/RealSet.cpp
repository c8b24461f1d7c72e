#include "tools/bench/RealSet.h"

#include <filesystem>
#include <fstream>

#include <opencv2/imgcodecs.hpp>
#include <opencv2/videoio.hpp>

#include "tracker/CsvFields.h"
#include "tracker/MotionCsv.h"

namespace hd::bench {

namespace {

std::string joined(const std::string& baseDir, const std::string& path) {
    if (baseDir.empty() || std::filesystem::path(path).is_absolute()) return path;
    return (std::filesystem::path(baseDir) / path).string();
}

}  // namespace

std::string_view toString(Mirroring mirroring) {
    switch (mirroring) {
        case Mirroring::No: return "no";
        case Mirroring::Yes: return "yes";
        case Mirroring::Unknown: return "unknown";
    }
    return "?";
}

std::expected<std::vector<RealItem>, std::string> readRealSet(std::istream& in, const std::string& name,
                                                               const std::string& baseDir) {
    constexpr const char* kHeader = "item,media,labels,mirrored";
    std::vector<RealItem> items;
    std::string line;
    int lineNo = 0;
    bool headerSeen = false;
    auto fail = [&](const std::string& why) { return std::unexpected(name + ":" + std::to_string(lineNo) + ": " + why); };
    while (std::getline(in, line)) {
        ++lineNo;
        if (!line.empty() && line.back() == '\r') line.pop_back();
        if (line.empty() || line.front() == '#') continue;
        if (!headerSeen) {
            if (line != kHeader) return fail(std::string("expected the header '") + kHeader + "'");
            headerSeen = true;
            continue;
        }
        const auto views = splitCommas(line);
        const std::vector<std::string> f(views.begin(), views.end());
        if (f.size() != 4) return fail("expected 4 comma-separated fields (item,media,labels,mirrored), got " + std::to_string(f.size()));
        for (std::size_t i = 0; i < 3; ++i)
            if (f[i].empty()) return fail("field " + std::to_string(i + 1) + ": expected a non-empty value");
        RealItem item{f[0], joined(baseDir, f[1]), joined(baseDir, f[2]), Mirroring::No};
        if (f[3] == "no") item.mirroring = Mirroring::No;
        else if (f[3] == "yes") item.mirroring = Mirroring::Yes;
        else if (f[3] == "unknown") item.mirroring = Mirroring::Unknown;
        else return fail("field 'mirrored': expected yes, no or unknown, got '" + f[3] + "'");
        for (const RealItem& other : items)
            if (other.name == item.name) return fail("item '" + item.name + "' is listed twice");
        items.push_back(std::move(item));
    }
    if (!headerSeen) return std::unexpected(name + ": empty manifest, expected the header '" + kHeader + "'");
    if (items.empty()) return std::unexpected(name + ": the manifest lists no item");
    return items;
}

std::expected<std::vector<RealItem>, std::string> readRealSet(const std::string& path) {
    std::ifstream in(path);
    if (!in) return std::unexpected(path + ": cannot open for reading");
    return readRealSet(in, path, std::filesystem::path(path).parent_path().string());
}

std::expected<std::vector<MotionFrame>, std::string> readRealLabels(const std::string& path, int width, int height) {
    auto frames = readMotionCsv(path);
    if (!frames) return std::unexpected(frames.error());
    if (frames->empty()) return std::unexpected(path + ": no labelled frame");
    for (const MotionFrame& frame : *frames)
        for (const PartId part : kAllParts) {
            const PartEstimate& p = frame[part];
            const std::string where = path + ": frame " + std::to_string(frame.frameIndex) + ", " + std::string(toString(part));
            if (p.state == TrackState::Lost) continue;  // labelled as out of view
            if (!(p.radius > 0.0f)) return std::unexpected(where + ": expected a positive radius_px");
            if (width > 0 && height > 0 && (p.x < 0.0f || p.y < 0.0f || p.x >= static_cast<float>(width) || p.y >= static_cast<float>(height)))
                return std::unexpected(where + ": position outside the " + std::to_string(width) + "x" + std::to_string(height) + " frame");
        }
    return frames;
}

std::expected<RealClip, std::string> loadRealClip(const RealItem& item, int stillFrames, int scoreFrames,
                                                  int maxVideoFrames) {
    constexpr double kStillFps = 30.0;
    if (stillFrames < 1 || scoreFrames < 1 || scoreFrames > stillFrames)
        return std::unexpected(item.name + ": expected 1 <= score frames <= still frames");
    std::error_code ec;
    if (!std::filesystem::is_regular_file(item.mediaPath, ec)) return std::unexpected(item.mediaPath + ": no such file");
    RealClip clip;
    cv::Mat image = cv::imread(item.mediaPath, cv::IMREAD_COLOR);
    if (image.empty()) {
        // FFmpeg only: OpenCV's other backends (gphoto2 scans the USB devices, and leaks what it
        // scanned) have nothing to say about a file.
        cv::VideoCapture video(item.mediaPath, cv::CAP_FFMPEG);
        if (!video.isOpened()) return std::unexpected(item.mediaPath + ": cannot read as an image or a video");
        double fps = video.get(cv::CAP_PROP_FPS);
        if (!(fps > 1.0 && fps < 240.0)) fps = kStillFps;
        cv::Mat frame;
        while (static_cast<int>(clip.frames.size()) < maxVideoFrames && video.read(frame)) {
            clip.order.push_back(clip.frames.size());
            clip.timesS.push_back(static_cast<double>(clip.frames.size()) / fps);
            clip.frames.push_back(frame.clone());
        }
        if (clip.frames.empty())
            return std::unexpected(item.mediaPath + ": cannot read as an image or a video (no frame decodes)");
        clip.still = false;
    } else {
        clip.frames.push_back(image);
        for (int i = 0; i < stillFrames; ++i) {
            clip.order.push_back(0);
            clip.timesS.push_back(i / kStillFps);
        }
    }
    const cv::Mat& first = clip.frames.front();
    auto labels = readRealLabels(item.labelsPath, first.cols, first.rows);
    if (!labels) return std::unexpected(labels.error());
    clip.labels.assign(clip.order.size(), std::nullopt);
    if (clip.still) {
        if (labels->size() != 1 || labels->front().frameIndex != 0)
            return std::unexpected(item.labelsPath + ": a still image takes exactly one labelled frame, frame 0");
        for (std::size_t i = clip.order.size() - static_cast<std::size_t>(scoreFrames); i < clip.order.size(); ++i)
            clip.labels[i] = labels->front();
        return clip;
    }
    const bool cut = clip.order.size() == static_cast<std::size_t>(maxVideoFrames);
    for (const MotionFrame& label : *labels) {
        if (label.frameIndex >= static_cast<std::int64_t>(clip.order.size()))
            return std::unexpected(item.labelsPath + ": labels frame " + std::to_string(label.frameIndex) +
                                   " of a video with " + std::to_string(clip.order.size()) + " frames" +
                                   (cut ? " read (at most " + std::to_string(maxVideoFrames) + " are read)" : ""));
        clip.labels[static_cast<std::size_t>(label.frameIndex)] = label;
    }
    return clip;
}

}  // namespace hd::bench
