#include "app/NetworkDrive.h"

#include <chrono>
#include <cstdio>
#include <thread>

#include "app/DriveSession.h"
#include "app/GameLoop.h"
#include "app/GestureSetup.h"
#include "net/HostPort.h"

namespace hd {

namespace {

double secondsOf(NetClock::time_point t) { return std::chrono::duration<double>(t.time_since_epoch()).count(); }

// A sender's controls win over its motion; its motion drives the local gestures only when no
// controls came for this long (a `track --osc` stream has none).
constexpr double kControlsPreferredS = 1.0;

}  // namespace

NetworkControls::NetworkControls(const OscReceiver& receiver, const GestureSettings& gestures, RemoteFailsafeSettings failsafe)
    : receiver_(receiver), gestures_(gestures), remote_(failsafe) {}

Controls NetworkControls::controlsFor(NetClock::time_point now, float speedMps) {
    if (auto c = receiver_.latestControls(); c && c->serial != controlsSeen_) {
        controlsSeen_ = c->serial;
        lastControlsAt_ = c->receivedAt;
        remote_.received(c->value, secondsOf(c->receivedAt));
    } else if (auto m = receiver_.latestMotion(); m && m->serial != motionSeen_) {
        motionSeen_ = m->serial;
        const bool controlsFresh = lastControlsAt_ && secondsOf(m->receivedAt) - secondsOf(*lastControlsAt_) < kControlsPreferredS;
        if (!controlsFresh) {
            const double t = m->value.motion.timeS;
            const double dt = lastMotionT_ && t > *lastMotionT_ ? t - *lastMotionT_ : 0.0;
            lastMotionT_ = t;
            remote_.received(gestures_.update(m->value.motion, dt, speedMps), secondsOf(m->receivedAt));
        }
    }
    return remote_.at(secondsOf(now));
}

std::string NetworkControls::message() const {
    if (!remote_.status().empty()) return remote_.status();
    const OscCounters c = receiver_.counters();
    if (c.ignored() > 0 || c.rateLimited > 0) return c.text();
    return gestures_.status();
}

OscFrame oscFrameOf(const MotionFrame& motion, cv::Size image, const Controls& controls, const CarState& car, int lap) {
    OscFrame f;
    f.motion = motion;
    f.imageWidth = image.width;
    f.imageHeight = image.height;
    f.controls = controls;
    f.car = OscCarState{car.timeS, car.position.x, car.position.y, car.position.z, car.yawRad, car.speedMps, lap};
    return f;
}

OscFrame oscFrameOf(const MotionFrame& motion, cv::Size image, const Controls& controls, const Simulation& sim) {
    return oscFrameOf(motion, image, controls, sim.car(), sim.laps().lap());
}

OscFrame oscFrameOf(std::int64_t index, const Controls& controls, const Simulation& sim) {
    MotionFrame m;
    m.frameIndex = index;
    m.timeS = sim.time();
    for (PartId p : kAllParts) m[p].part = p;
    return oscFrameOf(m, cv::Size(0, 0), controls, sim);
}

std::expected<std::unique_ptr<OscSender>, std::string> openOscSender(const std::string& hostPort) {
    if (hostPort.empty()) return std::unique_ptr<OscSender>();
    auto hp = parseHostPort(hostPort);
    if (!hp) return std::unexpected("--osc " + hp.error());
    auto s = OscSender::open(*hp);
    if (!s) return std::unexpected("--osc: " + s.error());
    return s;
}

int runNetworkDrive(const char* command, DriveSession& s, const GestureSetup& setup, const GestureArgs& a, const GameOptions& game,
                    bool window) {
    OscReceiverSettings rs;
    rs.port = static_cast<std::uint16_t>(setup.spec.oscPort);
    rs.bindAddress = a.oscBind;
    auto receiver = OscReceiver::open(rs);
    if (!receiver) {
        std::fprintf(stderr, "%s: --input osc:%d: %s\n", command, setup.spec.oscPort, receiver.error().c_str());
        return 2;
    }
    std::fprintf(stderr, "%s: %s\n", command, (*receiver)->listening().c_str());
    NetworkControls net(**receiver, setup.gestures);
    const auto start = std::chrono::steady_clock::now();
    int rc = 0;
    if (window) {
        FrameExtras extras;
        extras.message = [&] { return net.message(); };
        const auto planner = [&](const Simulation& sim) { return net.controlsFor(NetClock::now(), sim.car().speedMps); };
        rc = runWindowedGame(game, s.simulation(), planner, [&s](const Controls& c) { s.step(c); }, [&s] { return s.finished(); }, extras);
    } else {
        // Real time: tick k runs at start + k dt. A stall (a suspended process) drops the backlog
        // beyond a tenth of a second rather than racing to catch up.
        const auto dt = std::chrono::duration_cast<NetClock::duration>(std::chrono::duration<double>(s.simulation().dt()));
        auto due = NetClock::now();
        RemoteControls::Link said = RemoteControls::Link::Live;
        while (!s.finished()) {
            const auto now = NetClock::now();
            if (now - due > std::chrono::milliseconds(100)) due = now;
            else if (due > now) std::this_thread::sleep_until(due);
            due += dt;
            const Controls c = net.controlsFor(NetClock::now(), s.simulation().car().speedMps);
            if (net.link() != said) {
                said = net.link();
                std::fprintf(stderr, "%s: %s\n", command, net.link() == RemoteControls::Link::Live ? "network: packets arriving, driving" : net.remote().status().c_str());
            }
            s.step(c);
        }
    }
    std::printf("%s: %s\n", command, (*receiver)->counters().text().c_str());
    std::fputs(driveSummary(s, std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count()).c_str(), stdout);
    return rc;
}

}  // namespace hd
