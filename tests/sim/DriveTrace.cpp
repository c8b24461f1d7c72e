// sim_drive_trace: drives a script or the autopilot and writes every tick's full-precision state
// (StateTrace.h) to a file. CTest runs it twice, as two separate processes, and compares the two files
// byte for byte (tests/sim/CMakeLists.txt): the same inputs give bit-identical states across runs, not
// only inside one process.
//
// Usage: sim_drive_trace (--script FILE | --autopilot) [--track NAME] [--duration S] --out FILE

#include <CLI/CLI.hpp>

#include <fstream>
#include <memory>
#include <optional>
#include <string>

#include "StateTrace.h"
#include "sim/Autopilot.h"
#include "sim/DriveScript.h"
#include "tools/synth/ToolCli.h"

int main(int argc, char** argv) {
    std::string script, out, track = "default", dataDir = HANDDRIVE_DATA_DIR;
    bool autopilot = false;
    double duration = 30.0;
    CLI::App app{"Drives a script or the autopilot and writes every tick's state at full precision"};
    auto* scriptOpt = app.add_option("--script", script, "JSON drive script (game/sim/DRIVE_SCRIPT.md)");
    app.add_flag("--autopilot", autopilot, "let the autopilot drive")->excludes(scriptOpt);
    app.add_option("--track", track, "assets/tracks/<NAME>.json")->capture_default_str();
    app.add_option("--data-dir", dataDir, "folder that holds assets/")->capture_default_str();
    app.add_option("--duration", duration, "simulated seconds")->check(CLI::Range(0.1, 3600.0))->capture_default_str();
    app.add_option("--out", out, "trace file to write")->required();
    if (auto rc = hd::tools::parseCommandLine(app, argc, argv, "sim_drive_trace")) return *rc;
    if (script.empty() == !autopilot) return hd::tools::failWith("sim_drive_trace", "expected --script FILE or --autopilot");

    auto loaded = hd::Track::load(hd::trackPath(dataDir, track));
    if (!loaded) return hd::tools::failWith("sim_drive_trace", loaded.error());
    auto circuit = std::make_shared<const hd::Track>(std::move(*loaded));
    std::optional<hd::DriveScript> drive;
    if (!script.empty()) {
        auto s = hd::DriveScript::load(script);
        if (!s) return hd::tools::failWith("sim_drive_trace", s.error());
        drive = std::move(*s);
    }
    std::ofstream file(out, std::ios::binary | std::ios::trunc);
    if (!file) return hd::tools::failWith("sim_drive_trace", out + ": cannot write the trace file");

    hd::Simulation sim(circuit);
    const hd::Autopilot pilot(*circuit, sim.settings().car);
    file << hd::test::tickTrace(sim);
    while (sim.time() < duration) {
        sim.step(drive ? drive->at(sim.time()) : pilot.drive(sim.car(), sim.trackStatus().projection));
        file << hd::test::tickTrace(sim);
    }
    file.close();
    if (!file) return hd::tools::failWith("sim_drive_trace", out + ": writing the trace failed");
    return 0;
}
