// handdrive: command-line entry point. Each subcommand lives in its own file and registers itself
// here; see `handdrive --help`.

#include <CLI/CLI.hpp>

#include <cstdio>

#include "app/DriveCommand.h"
#include "app/PlayCommand.h"
#include "app/ViewCommand.h"
#include "game/app/TrackCommand.h"

int main(int argc, char** argv) {
    CLI::App app{"HandDrive: drive a car with bare hands in front of one webcam"};
    app.require_subcommand(0, 1);
    hd::addDriveCommand(app);
    hd::addViewCommand(app);
    hd::addPlayCommand(app);
    addTrackCommand(app);
    try {
        app.parse(argc, argv);
    } catch (const CLI::ParseError& e) {
        return app.exit(e);
    }
    if (app.get_subcommands().empty()) {
        std::puts(app.help().c_str());
    }
    return 0;
}
