#include "app/GestureDrive.h"

namespace hd {

GestureDrive::GestureDrive(std::unique_ptr<GestureSource> source, const GestureDriveSettings& settings)
    : source_(std::move(source)), settings_(settings), gestures_(settings.gestures) {
    // Until the first gestures arrive the car holds still (Neutral at 0 km/h holds 0).
    current_.zone = PedalZone::Neutral;
}

std::optional<Controls> GestureDrive::controlsFor(const Simulation& sim) {
    if (ended_) return std::nullopt;
    events_.clear();
    // Half a tick of tolerance: frame times and tick times are both sums of exact steps.
    const double now = sim.time() + 0.5 * sim.dt();
    while (true) {
        const auto due = source_->nextFrameTimeS();
        if (!due || *due > now) break;
        auto f = source_->next(sim);
        if (!f) {
            ended_ = true;
            return std::nullopt;
        }
        const double dt = frames_ == 0 ? 0.0 : f->motion.timeS - lastFrameT_;
        lastFrameT_ = f->motion.timeS;
        ++frames_;
        if (settings_.onFrame) settings_.onFrame(f->motion);
        const Controls c = gestures_.update(f->motion, dt, sim.car().speedMps);
        events_.insert(events_.end(), gestures_.events().begin(), gestures_.events().end());
        pending_.push_back({f->motion.timeS + settings_.pipelineDelayS, c});
        last_ = std::move(*f);
    }
    while (!pending_.empty() && pending_.front().applyAtS <= now) {
        current_ = pending_.front().controls;
        pending_.pop_front();
    }
    return current_;
}

}  // namespace hd
