// handdrive: command-line entry point. Each subcommand lives in its own file and registers itself
// here; see `handdrive --help`.

#include <CLI/CLI.hpp>

#include <string>

#include "app/CalibrateCommand.h"
#include "app/DriveCommand.h"
#include "app/PlayCommand.h"
#include "app/ReplayCommand.h"
#include "app/ViewCommand.h"
#include "app/TrackCommand.h"

int main(int argc, char** argv) {
    CLI::App app{"HandDrive: drive a car with bare hands in front of one webcam"};
    app.require_subcommand(0, 1);
    std::string dataDir = HANDDRIVE_DATA_DIR;
    app.add_option("--data-dir", dataDir, "folder that holds shaders/ and assets/ (for the default job)");
    hd::addDriveCommand(app);
    hd::addViewCommand(app);
    hd::addPlayCommand(app);
    hd::addReplayCommand(app);
    hd::addTrackCommand(app);
    hd::addCalibrateCommand(app);
    try {
        app.parse(argc, argv);
    } catch (const CLI::ParseError& e) {
        return app.exit(e);
    }
    // No subcommand: the main job picks a sensible default by itself (see README, "What the main job
    // does"). Until the gesture pipeline exists that is the keyboard game, or a headless demo drive.
    if (app.get_subcommands().empty()) return hd::runDefaultGame(dataDir);
    return 0;
}
