#include "app/PeerReplay.h"

#include <charconv>
#include <cmath>
#include <numbers>

#include "app/DriveSession.h"
#include "app/ReplayCursor.h"
#include "common/TextFile.h"
#include "sim/Telemetry.h"

namespace hd {

namespace {

template <typename T>
bool parseFinite(std::string_view s, T& out) {
    if (s.empty()) return false;
    auto [p, ec] = std::from_chars(s.data(), s.data() + s.size(), out);
    if constexpr (std::is_floating_point_v<T>) {
        if (!std::isfinite(out)) return false;
    }
    return ec == std::errc{} && p == s.data() + s.size();
}

}  // namespace

std::expected<PeerReplay, std::string> PeerReplay::fromText(std::string_view text, std::string_view name, double packetIntervalS,
                                                            double latencyS) {
    const std::string n(name);
    PeerReplay r;
    std::size_t pos = 0;
    int lineNo = 0;
    double nextSendS = -1e300;
    std::uint32_t sequence = 0;
    while (pos < text.size()) {
        ++lineNo;
        const std::size_t nl = text.find('\n', pos);
        std::string_view line = text.substr(pos, nl == std::string_view::npos ? std::string_view::npos : nl - pos);
        pos = nl == std::string_view::npos ? text.size() : nl + 1;
        if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
        if (lineNo == 1) {
            if (line != kTelemetryHeader) return std::unexpected(n + ": line 1: expected the telemetry header '" + std::string(kTelemetryHeader) + "'");
            continue;
        }
        if (line.empty()) continue;
        std::vector<std::string_view> f;
        for (std::size_t start = 0;;) {
            const std::size_t comma = line.find(',', start);
            f.push_back(line.substr(start, comma == std::string_view::npos ? std::string_view::npos : comma - start));
            if (comma == std::string_view::npos) break;
            start = comma + 1;
        }
        if (f.size() != 14) return std::unexpected(n + ": line " + std::to_string(lineNo) + ": expected 14 comma-separated fields, got " + std::to_string(f.size()));
        double t = 0.0, yawDeg = 0.0, kmh = 0.0;
        PeerCarSample s;
        const auto bad = [&](const char* field) {
            return std::unexpected(n + ": line " + std::to_string(lineNo) + ": field '" + field + "': expected a finite number");
        };
        if (!parseFinite(f[0], t) || t < 0.0) return bad("t");
        if (!parseFinite(f[1], s.position.x)) return bad("x");
        if (!parseFinite(f[2], s.position.y)) return bad("y");
        if (!parseFinite(f[3], s.position.z)) return bad("z");
        if (!parseFinite(f[4], yawDeg)) return bad("yaw_deg");
        if (!parseFinite(f[5], kmh)) return bad("speed_kmh");
        if (!parseFinite(f[11], s.lap) || s.lap < 0) return bad("lap");
        if (t + 1e-9 < nextSendS) continue;
        nextSendS = (packetIntervalS > 0.0 && nextSendS > -1e299 ? nextSendS : t) + packetIntervalS;
        s.sequence = sequence++;
        s.sentTimeS = t;
        s.receivedTimeS = t + latencyS;
        s.yawRad = static_cast<float>(yawDeg * std::numbers::pi / 180.0);
        s.speedMps = static_cast<float>(kmh / 3.6);
        if (!r.samples_.empty() && t < r.samples_.back().sentTimeS)
            return std::unexpected(n + ": line " + std::to_string(lineNo) + ": field 't': time goes backwards");
        r.samples_.push_back(s);
    }
    if (lineNo == 0) return std::unexpected(n + ": empty file, expected the telemetry header");
    return r;
}

std::expected<PeerReplay, std::string> PeerReplay::load(const std::filesystem::path& file, double packetIntervalS, double latencyS) {
    auto text = readTextFile(file, "cannot open the peer's telemetry");
    if (!text) return std::unexpected(text.error());
    return fromText(*text, file.string(), packetIntervalS, latencyS);
}

std::expected<PeerReplay, std::string> PeerReplay::fromRecording(const MotionRecording& r, const std::filesystem::path& dataDir,
                                                                 double packetIntervalS, double latencyS) {
    DriveOptions o;
    o.dataDir = dataDir;
    o.track = r.header.track;
    if (!r.header.car.empty()) o.car = r.header.car;
    o.tickRateHz = r.header.tickRateHz;
    auto session = DriveSession::create(o);
    if (!session) return std::unexpected(session.error());
    DriveSession& s = **session;
    ReplayCursor cursor(r, s);
    PeerReplay out;
    double nextSendS = 0.0;
    const auto sample = [&] {
        const Simulation& sim = s.simulation();
        if (sim.time() + 1e-9 < nextSendS) return;
        nextSendS += packetIntervalS > 0.0 ? packetIntervalS : sim.dt();
        PeerCarSample p;
        p.sequence = static_cast<std::uint32_t>(out.samples_.size());
        p.sentTimeS = sim.time();
        p.receivedTimeS = sim.time() + latencyS;
        p.position = sim.car().position;
        p.yawRad = sim.car().yawRad;
        p.speedMps = sim.car().speedMps;
        p.lap = sim.laps().lap();
        out.samples_.push_back(p);
    };
    sample();
    while (!cursor.finished()) {
        s.step(cursor.next());
        sample();
    }
    return out;
}

std::expected<std::shared_ptr<const PeerReplay>, std::string> loadPeerReplay(const std::filesystem::path& file, const std::filesystem::path& dataDir) {
    auto text = readTextFile(file, "cannot open the peer's drive");
    if (!text) return std::unexpected(text.error());
    std::expected<PeerReplay, std::string> r = std::unexpected(std::string());
    if (std::string_view(*text).starts_with(kMotionRecordingMagic)) {
        std::string error;
        const auto recording = parseMotionRecording(*text, file.string(), &error);
        if (!recording) return std::unexpected(error);
        r = PeerReplay::fromRecording(*recording, dataDir);
    } else {
        r = PeerReplay::fromText(*text, file.string());
    }
    if (!r) return std::unexpected(r.error());
    return std::make_shared<const PeerReplay>(std::move(*r));
}

std::string peerSummaryLine(std::shared_ptr<const PeerReplay> replay, const Simulation& own) {
    PeerGhost ghost(std::move(replay));
    return ghost.at(own, own.time()).hudLine;
}

void PeerGhost::deliverUntil(double localTimeS) {
    const auto& samples = replay_->samples();
    while (next_ < samples.size() && samples[next_].receivedTimeS <= localTimeS + 1e-9) car_.receive(samples[next_++]);
}

PeerDisplay PeerGhost::at(const Simulation& own, double localTimeS) {
    deliverUntil(localTimeS);
    return peerDisplay(car_, own, localTimeS);
}

PeerDisplay peerDisplay(const PeerCar& peer, const Track* track, int ownLap, double ownS, float ownSpeedMps, double localTimeS) {
    PeerDisplay d;
    d.pose = peer.poseAt(localTimeS);
    d.visible = d.pose.status != PeerStatus::NoData;
    if (d.visible) {
        d.car.position = d.pose.position;
        d.car.yawRad = d.pose.yawRad;
        d.car.orientation = glm::angleAxis(d.pose.yawRad, glm::vec3(0.0f, 1.0f, 0.0f));
        d.car.speedMps = d.pose.speedMps;
        if (track) {
            const double peerS = track->project(d.pose.position).s;
            d.gapS = gapSeconds(lapProgressM(d.pose.lap, peerS, track->length()), lapProgressM(ownLap, ownS, track->length()), ownSpeedMps,
                                d.pose.speedMps);
        }
    }
    d.hudLine = peerHudLine(d.pose, d.gapS);
    return d;
}

PeerDisplay peerDisplay(const PeerCar& peer, const Simulation& own, double localTimeS) {
    return peerDisplay(peer, own.track(), own.laps().lap(), own.trackStatus().projection.s, own.car().speedMps, localTimeS);
}

}  // namespace hd
