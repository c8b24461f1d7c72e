#pragma once
// RealSet: the small real test set (tests/data/real/): photographs (and short videos) of people
// nobody here made, each with face and palm centres labelled by eye in a MotionCsv. A manifest
// lists the items, one a line:
//
//   item,media,labels,mirrored
//   messi5,messi5.jpg,messi5.csv,no
//
// `media` and `labels` are relative to the manifest's folder. `mirrored` is `yes` (a selfie view:
// the person's right hand on the image's right), `no` (the person's right hand on the image's
// left) or `unknown` (nothing in the picture tells; labelled as `no`, and the benchmark reports
// the identity-free error beside the labelled one). Lines starting with `#` and blank lines are
// skipped.

#include <cstddef>
#include <cstdint>
#include <expected>
#include <istream>
#include <optional>
#include <string>
#include <vector>

#include <opencv2/core.hpp>

#include "tracker/MotionFrame.h"

namespace hd::bench {

enum class Mirroring : std::uint8_t { No, Yes, Unknown };

/// "no", "yes", "unknown".
std::string_view toString(Mirroring mirroring);

/// One line of the manifest, paths already joined to the manifest's folder.
struct RealItem {
    std::string name;        ///< short label for tables
    std::string mediaPath;   ///< image (jpg, png) or video file
    std::string labelsPath;  ///< MotionCsv with the labelled frames
    Mirroring mirroring = Mirroring::No;
};

/// Reads a manifest. The error is one line naming the file, the line and what was expected.
std::expected<std::vector<RealItem>, std::string> readRealSet(const std::string& path);
/// Same, from a stream; `name` is used in error messages and `baseDir` is joined to relative
/// paths ("" keeps them as written).
std::expected<std::vector<RealItem>, std::string> readRealSet(std::istream& in, const std::string& name,
                                                               const std::string& baseDir);

/// The labelled frames of an item: its MotionCsv, checked. Every frame must label the face and
/// both hands as `tracking` or `occluded` (a part out of view is `lost`), with a positive radius
/// and a position inside `width` x `height` (pixels; 0 skips the bounds check).
std::expected<std::vector<MotionFrame>, std::string> readRealLabels(const std::string& path, int width, int height);

/// Most frames of a video an item's clip reads: 30 s at 30 fps (the set's videos are a few seconds).
inline constexpr int kMaxRealVideoFrames = 900;

/// The frames an item is tracked on and, per step, the labels it is scored against (if any).
struct RealClip {
    std::vector<cv::Mat> frames;     ///< distinct frames; `order` says which one each step shows
    std::vector<std::size_t> order;  ///< per step: index into `frames`
    std::vector<double> timesS;      ///< per step: timestamp, seconds
    std::vector<std::optional<MotionFrame>> labels;  ///< per step: scored against this, or not scored
    bool still = true;
};

/// An item as tracker_real tracks it. A still photograph is `stillFrames` steps of its one frame at
/// 30 fps, the last `scoreFrames` scored against its frame-0 labels (1 <= scoreFrames <=
/// stillFrames). A video is its first `maxVideoFrames` frames at the video's rate, scored on its
/// labelled frames. The error is one line naming the file and what was expected.
std::expected<RealClip, std::string> loadRealClip(const RealItem& item, int stillFrames, int scoreFrames,
                                                  int maxVideoFrames = kMaxRealVideoFrames);

}  // namespace hd::bench
