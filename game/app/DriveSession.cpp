#include "app/DriveSession.h"

#include <chrono>
#include <cmath>
#include <cstdio>

#include "sim/CarSettingsFile.h"

namespace hd {

std::expected<std::unique_ptr<DriveSession>, std::string> DriveSession::create(const DriveOptions& o) {
    std::unique_ptr<DriveSession> s(new DriveSession());
    s->options_ = o;
    if (o.script && o.autopilot) return std::unexpected(std::string("drive: expected --script FILE or --autopilot, not both"));
    if (!(o.tickRateHz >= 60.0 && o.tickRateHz <= 1000.0))
        return std::unexpected("drive: --hz: expected 60..1000, got " + std::to_string(o.tickRateHz));
    if (o.durationS && !(std::isfinite(*o.durationS) && *o.durationS > 0.0))
        return std::unexpected(std::string("drive: --duration: expected a positive number of seconds"));

    // "flat" (unless a track file of that name exists) is the physics tests' endless flat asphalt.
    const bool flat = o.track == kFlatGround && !std::filesystem::exists(trackPath(o.dataDir, o.track));
    if (!flat) {
        auto track = Track::load(trackPath(o.dataDir, o.track));
        if (!track) return std::unexpected(track.error());
        s->track_ = std::make_shared<const Track>(std::move(*track));
    }
    if (flat && o.autopilot) return std::unexpected(std::string("drive: --autopilot needs a circuit, not --track flat"));

    SimulationSettings settings;
    settings.tickRateHz = o.tickRateHz;
    if (o.car) {
        auto car = loadCarSettings(*o.car);
        if (!car) return std::unexpected(car.error());
        settings.car = std::move(*car);
    }
    s->sim_ = std::make_unique<Simulation>(s->track_, settings);

    if (o.script) {
        auto script = DriveScript::load(*o.script);
        if (!script) return std::unexpected(script.error());
        s->script_ = std::move(*script);
        s->durationS_ = o.durationS.value_or(s->script_->lastEntryTime() + 5.0);
    } else if (o.autopilot) {
        s->autopilot_.emplace(*s->track_, s->sim_->settings().car);
        // Three laps of a 1.4 km circuit take under four minutes; ten minutes is a safe cap.
        s->durationS_ = o.durationS.value_or(o.laps ? 1e9 : 600.0);
        if (!o.durationS && !o.laps) s->options_.laps = 3;
    } else {
        // Nobody scripted: the caller supplies the controls (the windowed game's live input).
        s->durationS_ = o.durationS.value_or(1e9);
    }

    if (o.telemetry) {
        s->telemetryFile_.open(*o.telemetry, std::ios::binary | std::ios::trunc);
        if (!s->telemetryFile_) return std::unexpected(o.telemetry->string() + ": cannot write the telemetry file");
        s->telemetry_.emplace(s->telemetryFile_, o.telemetryIntervalS, s->sim_->dt());
        s->telemetry_->writeHeader();
        s->telemetry_->record(*s->sim_);
    }
    return s;
}

Controls DriveSession::plannedControls() const {
    if (script_) return script_->at(sim_->time());
    if (autopilot_) return autopilot_->drive(sim_->car(), sim_->trackStatus().projection);
    return Controls{};
}

void DriveSession::step(const Controls& controls) {
    if (recorder_) recorder_->controls(sim_->tick(), controls);
    sim_->step(controls);
    if (telemetry_) telemetry_->record(*sim_);
}

void DriveSession::resetToTrack() {
    if (recorder_) recorder_->reset(sim_->tick());
    sim_->resetToTrack();
}

bool DriveSession::finished() const {
    if (options_.laps && static_cast<int>(sim_->laps().lapTimes().size()) >= *options_.laps) return true;
    // Compare whole ticks so "--duration 10" runs exactly 10 s of ticks.
    return static_cast<double>(sim_->tick()) >= std::round(durationS_ / sim_->dt());
}

double runHeadless(DriveSession& session, const std::function<void(const Simulation&)>& afterTick) {
    const auto start = std::chrono::steady_clock::now();
    while (!session.finished()) {
        session.step(session.plannedControls());
        if (afterTick) afterTick(session.simulation());
    }
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

std::string driveSummary(const DriveSession& session, double wallS) {
    const Simulation& sim = session.simulation();
    char buf[256];
    std::string out;
    std::snprintf(buf, sizeof buf, "drive: %s, %.2f s simulated in %.3f s wall (%.0fx real time), %llu ticks at %.0f Hz\n",
                  sim.track() ? sim.track()->name().c_str() : "flat ground", sim.time(), wallS, wallS > 0 ? sim.time() / wallS : 0.0,
                  static_cast<unsigned long long>(sim.tick()), 1.0 / sim.dt());
    out += buf;
    const auto& laps = sim.laps().lapTimes();
    for (std::size_t i = 0; i < laps.size(); ++i) {
        std::snprintf(buf, sizeof buf, "lap %zu: %.3f s\n", i + 1, laps[i]);
        out += buf;
    }
    if (auto best = sim.laps().bestLap()) {
        std::snprintf(buf, sizeof buf, "best lap: %.3f s\n", *best);
        out += buf;
    }
    const CarState& c = sim.car();
    std::snprintf(buf, sizeof buf, "final: x=%.2f z=%.2f m, %.1f km/h, lap %d, %s\n", static_cast<double>(c.position.x),
                  static_cast<double>(c.position.z), static_cast<double>(c.speedMps) * 3.6, sim.laps().lap(),
                  sim.trackStatus().onTrack ? "on track" : "off track");
    out += buf;
    return out;
}

}  // namespace hd
