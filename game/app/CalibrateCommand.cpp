#include "app/CalibrateCommand.h"

#include <CLI/CLI.hpp>

#include <cstdio>
#include <memory>

#include "app/DriveSession.h"
#include "app/GestureSource.h"
#include "gesture/Calibration.h"
#include "gesture/GestureProfile.h"

#ifndef HANDDRIVE_DATA_DIR
#define HANDDRIVE_DATA_DIR "."
#endif

namespace hd {

std::expected<std::string, std::string> runCalibration(const CalibrateOptions& o) {
    auto spec = InputSpec::parse(o.input);
    if (!spec) return std::unexpected("calibrate: " + spec.error());
    DriveOptions d;
    d.dataDir = o.dataDir;
    auto session = DriveSession::create(d);  // the demo driver needs a car to look at
    if (!session) return std::unexpected(session.error());
    GestureSourceSettings gs;
    gs.mirrored = o.mirrored;
    gs.demo.calibrateFirst = true;
    gs.demo.width = 320;
    gs.demo.height = 240;
    gs.demo.durationS = calibrationDurationS() + 2.0;
    if (!o.size.empty()) {
        auto size = parseFrameSize(o.size);
        if (!size) return std::unexpected("calibrate: --size: " + size.error());
        gs.size = *size;
    }
    auto source = GestureSource::open(*spec, (*session)->simulation(), gs);
    if (!source) return std::unexpected("calibrate: " + source.error());
    const double start = o.startS >= 0.0 ? o.startS : (spec->kind == InputSpec::Kind::Demo ? gs.demo.getReadyS : 0.0);
    Calibration calibration(spec->kind == InputSpec::Kind::Demo ? false : o.mirrored);
    double firstT = -1.0;
    while (!calibration.complete()) {
        auto f = (*source)->next((*session)->simulation());
        if (!f) return std::unexpected("calibrate: " + (*source)->endMessage() + " before the calibration sequence (" +
                                       std::to_string(calibrationDurationS()) + " s) was complete");
        if (firstT < 0.0) firstT = f->motion.timeS;
        if (f->motion.timeS - firstT + 1e-9 < start) continue;
        calibration.add(f->motion);
    }
    auto profile = calibration.finish();
    if (!profile) return std::unexpected(profile.error());
    const std::filesystem::path file = o.profile.empty() ? defaultProfilePath() : o.profile;
    if (auto saved = saveProfile(*profile, file); !saved) return std::unexpected("calibrate: " + saved.error());
    return "calibrate: profile written to " + file.string() + "\n" + Calibration::describe(*profile) + calibration.shapeReport();
}

void addCalibrateCommand(CLI::App& app) {
    auto o = std::make_shared<CalibrateOptions>();
    o->dataDir = HANDDRIVE_DATA_DIR;
    auto dataDir = std::make_shared<std::string>(o->dataDir.string());
    auto profile = std::make_shared<std::string>();
    CLI::App* cmd = app.add_subcommand("calibrate", "Learn your wheel and pedal zones from the guided sequence (a video, the demo or a webcam)");
    cmd->add_option("--input", o->input, "demo, camera, camera:N or a video of you following the sequence")->capture_default_str();
    cmd->add_option("--profile", *profile, "where to store the profile (default: $XDG_CONFIG_HOME/handdrive/profile.json)");
    cmd->add_option("--start", o->startS, "seconds into the input where the sequence starts (default: 0; demo: 1)");
    cmd->add_flag("--mirrored", o->mirrored, "the input image is mirrored (selfie view)");
    cmd->add_option("--size", o->size, "resize frames to WxH first");
    cmd->add_option("--data-dir", *dataDir, "folder that holds assets/")->capture_default_str();
    cmd->footer(
        "The sequence (seconds from its start): 0-2.5 rest; 2.5-5.5 full left; 5.5-8.5 full right; 8.5-10.5 left hand raised;\n"
        "10.5-12.5 left hand at rest; 12.5-14.5 left hand lower (brake); 14.5-16.5 left hand lowest (reverse);\n"
        "16.5-18.5 left hand open at rest; 18.5-20.5 left fist. Turn calmly.");
    cmd->callback([o, dataDir, profile] {
        CalibrateOptions opts = *o;
        opts.dataDir = *dataDir;
        opts.profile = *profile;
        auto r = runCalibration(opts);
        if (!r) {
            std::fprintf(stderr, "%s\n", r.error().c_str());
            throw CLI::RuntimeError(1);
        }
        std::fputs(r->c_str(), stdout);
    });
}

}  // namespace hd
