#pragma once
// GestureSetup: the `--input` family of options shared by `play` and `drive`, and turning them into
// a source, gesture settings (the controls file, then the player's calibrated profile) and a
// drive: deterministic for files and the demo (GestureDrive), real time for cameras (LivePipeline).

#include <expected>
#include <filesystem>
#include <memory>
#include <string>

#include "app/GameLoop.h"
#include "app/GestureDrive.h"
#include "app/GestureSource.h"
#include "app/LiveGame.h"

namespace CLI {
class App;
}

namespace hd {

class DriveSession;

struct GestureArgs {
    std::string input;        ///< "demo", "camera", "camera:N", "osc:PORT" or a video file; empty = not the hands
    std::string size;         ///< resize camera and file frames to WxH
    bool mirrored = false;    ///< the image is a selfie view
    double delayS = kDefaultPipelineDelayS;  ///< deterministic drives: frame timestamp to controls applied
    std::string controls;     ///< controls file (hand buttons, gesture settings); empty = built in
    std::string profile;      ///< gesture profile; empty = the player's calibrated one if any (not for the demo)
    bool noPictureInPicture = false;
    bool noVirtualPerson = false;
    bool latency = false;     ///< show the latency overlay from the start (F6)
    std::string recordMotion; ///< --record-motion FILE: the motion and controls, for `handdrive replay`; empty = none
    std::string osc;          ///< --osc HOST:PORT: send each frame's bundle there; empty = do not send
    std::string oscBind;      ///< --osc-bind ADDRESS for --input osc:PORT and --peer; empty = loopback
    std::string peer;         ///< --peer HOST:PORT: share the world with another HandDrive there; empty = none
    int peerPort = 0;         ///< --peer-port PORT: where the peer's car arrives; 0 = the peer's port number
};

/// Registers --input, --size, --mirrored, --pipeline-delay, --profile, --no-pip, --no-avatar,
/// --latency, --record-motion, --osc, --osc-bind, --peer, --peer-port on `cmd` (--controls is the
/// command's own).
void addGestureOptions(CLI::App* cmd, GestureArgs& args);

/// --peer: opens the link into `game.peerLink` and says where it sends and listens. False after
/// printing one line "<command>: --peer...: why" (a host that does not resolve, a port in use).
bool openPeer(const char* command, const GestureArgs& args, GameOptions& game);

struct GestureSetup {
    InputSpec spec;
    GestureSourceSettings source;
    GestureSettings gestures;
    std::string notice;  ///< one line to print (a bad profile replaced by the defaults), empty = none
    /// The views shown at start, where calibration stores its profile (empty for the demo), and
    /// whether to offer it (no profile yet).
    TrackingToggles toggles;
};

/// Parses and loads everything; the error is one line. `config` is the controls file already loaded.
std::expected<GestureSetup, std::string> prepareGestures(const GestureArgs& args, const InputConfig& config);

/// Drives `session` from the hands until the input ends or the session finishes: a window when
/// `window`, else headless (rendered to screenshots/video when `game` asks for them). Prints the
/// summary; returns the exit code. `command` names the caller in messages ("play", "drive").
int runHandsDrive(const char* command, DriveSession& session, const GestureSetup& setup, const GestureArgs& args,
                  const GameOptions& game, bool window);

}  // namespace hd
