#include "app/MotionRecorder.h"

#include <cmath>

namespace hd {

std::expected<std::unique_ptr<MotionRecorder>, std::string> MotionRecorder::open(const std::filesystem::path& file,
                                                                                 const MotionRecordingHeader& header) {
    for (const std::string* v : {&header.track, &header.car, &header.input, &header.command})
        if (v->find_first_of("\r\n") != std::string::npos)
            return std::unexpected(file.string() + ": cannot record: a header value holds a line break");
    std::unique_ptr<MotionRecorder> r(new MotionRecorder());
    r->path_ = file;
    r->out_.open(file, std::ios::binary | std::ios::trunc);
    if (!r->out_) return std::unexpected(file.string() + ": cannot write the motion recording");
    r->keyframeTicks_ = static_cast<std::uint64_t>(std::max(1.0, std::round(header.tickRateHz)));
    r->out_ << formatRecordingHeader(header);
    return r;
}

void MotionRecorder::motion(std::uint64_t tick, const MotionFrame& frame) {
    out_ << formatMotionRecord(tick, frame);
    ++motion_;
}

void MotionRecorder::controls(std::uint64_t tick, const Controls& controls) {
    Controls c = sanitized(controls);
    // The tick field is the producer's note, not an input: leave it out of the comparison.
    c.tick = last_.tick;
    if (haveControls_ && c == last_ && tick - lastControlsTick_ < keyframeTicks_) return;
    out_ << formatControlsRecord(tick, c);
    last_ = c;
    lastControlsTick_ = tick;
    haveControls_ = true;
    ++controls_;
}

void MotionRecorder::reset(std::uint64_t tick) { out_ << formatResetRecord(tick); }

std::expected<void, std::string> MotionRecorder::finish(std::uint64_t ticks) {
    if (finished_) return {};
    finished_ = true;
    out_ << formatEndRecord(ticks, motion_, controls_);
    out_.close();
    if (!out_) return std::unexpected(path_.string() + ": writing the motion recording failed (disk full?)");
    return {};
}

}  // namespace hd
