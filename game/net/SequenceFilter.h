#pragma once
// SequenceFilter: drops duplicated and out-of-order bundles by their frame sequence number. A
// sender that restarts counts from 0 again; after `restartAfterS` without an accepted bundle any
// sequence number starts a new stream. Pure, header-only; times in seconds on the caller's clock.

#include <cstdint>
#include <optional>

namespace hd {

class SequenceFilter {
public:
    enum class Verdict { New, Duplicate, OutOfOrder };

    explicit SequenceFilter(double restartAfterS = 1.0) : restartAfterS_(restartAfterS) {}

    /// Judges `sequence` arriving at `atS`; New ones become the newest seen. The numbers are 31-bit
    /// and compared modulo 2^31, so the wrap after two years at 30 fps is not a jump back.
    Verdict judge(std::uint32_t sequence, double atS) {
        if (any_ && atS - lastAtS_ < restartAfterS_) {
            if (sequence == newest_) return Verdict::Duplicate;
            const std::uint32_t ahead = (sequence - newest_) & 0x7fffffffu;
            if (ahead == 0 || ahead >= 0x40000000u) return Verdict::OutOfOrder;
        }
        any_ = true;
        newest_ = sequence;
        lastAtS_ = atS;
        return Verdict::New;
    }
    /// The newest sequence number accepted, if any.
    std::optional<std::uint32_t> newest() const { return any_ ? std::optional(newest_) : std::nullopt; }

private:
    // A flag and a plain number rather than std::optional: GCC 12 with the sanitizers warns that
    // an optional's value "may be used uninitialized" when this is inlined (a false alarm).
    double restartAfterS_;
    bool any_ = false;
    std::uint32_t newest_ = 0;
    double lastAtS_ = 0.0;
};

}  // namespace hd
