// handdrive-synth: writes a synthetic driver video and its ground-truth CSV.
//
//   handdrive-synth --scenario steering --size 640x480 --seed 1 --out steering.avi --truth steering.csv
//   handdrive-synth --perform drive.csv --size 320x240 --out drive.avi --truth-controls drive-controls.csv

#include <cmath>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <memory>
#include <optional>

#include <CLI/CLI.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <opencv2/videoio.hpp>

#include "synth/Scenario.h"
#include "synth/SyntheticDriver.h"
#include "tools/synth/PerformedDrive.h"
#include "tools/synth/SizeArg.h"
#include "tools/synth/TelemetryCsv.h"
#include "tools/synth/ToolCli.h"
#include "tracker/MotionCsv.h"

namespace {

/// Marks the ground truth on a frame: right hand red, left hand blue, face green (with its roll);
/// dashed-looking thin circles for occluded parts.
void drawTruth(cv::Mat& img, const hd::MotionFrame& t) {
    const cv::Scalar colours[3] = {{0, 0, 255}, {255, 0, 0}, {0, 200, 0}};
    for (hd::PartId id : hd::kAllParts) {
        const hd::PartEstimate& p = t[id];
        const cv::Point c(cvRound(p.x), cvRound(p.y));
        const auto& col = colours[static_cast<int>(id)];
        const int thickness = p.state == hd::TrackState::Tracking ? 2 : 1;
        cv::circle(img, c, std::max(2, cvRound(p.radius)), col, thickness, cv::LINE_AA);
        cv::drawMarker(img, c, col, cv::MARKER_CROSS, 6, 1);
        if (id == hd::PartId::Face) {
            const double a = p.rollDeg * CV_PI / 180.0;
            const cv::Point up(cvRound(-std::sin(a) * p.radius), cvRound(-std::cos(a) * p.radius));
            cv::line(img, c, c + up, col, 1, cv::LINE_AA);
        } else if (p.shape != hd::HandShape::Unknown) {
            cv::putText(img, p.shape == hd::HandShape::Open ? "open" : "fist", c + cv::Point(cvRound(p.radius), 0),
                        cv::FONT_HERSHEY_SIMPLEX, 0.35, col);
        }
    }
}

constexpr std::string_view kTool = "handdrive-synth";

int fail(const std::string& message) { return hd::tools::failWith(kTool, message); }

}  // namespace

int main(int argc, char** argv) {
    hd::synth::SynthConfig config;
    std::string size = "640x480", out, truthPath, sheetPath, background = "plain", codec = "mjpg", performPath, controlsPath;
    double duration = 0.0;
    bool list = false, markTruth = false;

    CLI::App app{"Synthetic driver videos with exact per-frame ground truth (HandDrive)"};
    auto* scenarioOpt = app.add_option("--scenario", config.scenario, "motion: steering, pedals, shapes, head_roll, depth, cross_hands, "
                                                  "cross_arms, hands_on_arms, hands_over_face, drive");
    app.add_option("--perform", performPath, "telemetry CSV of a drive (`handdrive drive --telemetry`): a person performs "
                                             "its controls, after 1 s at rest (video time = telemetry time + 1 s)")
        ->excludes(scenarioOpt);
    app.add_option("--truth-controls", controlsPath, "with --perform: per-frame CSV of what the person performs "
                                                     "(frame,time_s,wheel_deg,zone,depth,steer,throttle,brake)");
    app.add_option("--size", size, "frame size WxH, 160x120 .. 1280x720");
    app.add_option("--seed", config.seed, "random seed (clutter, clothing, noise, the drive mix)");
    auto* framesOpt = app.add_option("--frames", config.frames, "number of frames (default: the scenario's length)");
    app.add_option("--duration", duration, "length in seconds (instead of --frames)")->excludes(framesOpt);
    app.add_option("--fps", config.fps, "frames per second");
    app.add_option("--out", out, "video file (.avi: MJPG, or FFV1 with --codec ffv1; a %05d.png pattern writes PNGs)");
    app.add_option("--truth", truthPath, "ground-truth CSV (frame,time_s,part,x_px,y_px,z,radius_px,state,shape,roll_deg)");
    app.add_option("--skin", config.skin, "skin tone: light, medium, tan, brown, dark");
    app.add_option("--clothing", config.clothing, "blue, grey, red, green, black, white, skin, or auto");
    app.add_option("--background", background, "plain, cluttered, photo or skin");
    app.add_option("--photo-dir", config.photoDir, "where --background photo looks for *.jpg");
    app.add_option("--noise", config.noiseSigma, "sensor noise, standard deviation in grey levels");
    app.add_flag("--blur", config.motionBlur, "motion blur");
    app.add_option("--jpeg", config.jpegQuality, "JPEG artefacts at this quality (1..100)");
    app.add_flag("--lighting", config.lightingChanges, "slow lighting changes");
    app.add_flag("--exposure", config.exposureChanges, "automatic exposure: the gain jumps every 2.5 s and settles");
    app.add_option("--bystanders", config.bystanders, "other faces behind the driver, 0..2 (static figures)");
    app.add_flag("--vary-person", config.varyPerson, "a slightly different build and seat position from the seed");
    std::string sleeve = "long";
    app.add_flag("--mirrored", config.mirrored, "a selfie camera: flip the picture (and the truth) left-right");
    app.add_option("--face-height", config.faceHeightShare, "distance: the face's height as a share of the frame, 0.08..0.35 (0 = standard)");
    app.add_option("--sleeve", sleeve, "sleeve length: long (cuff at the elbow), elbow, short, none (bare arms)");
    app.add_option("--reach", config.armReach, "arms stretched towards the camera, 0..1 (0 = the upper arm hangs; 1 = straight arms, hands 1.3x larger)");
    app.add_option("--codec", codec, "mjpg (fast, lossy) or ffv1 (lossless)");
    app.add_option("--sheet", sheetPath, "also write a contact sheet (PNG) of 12 evenly spaced frames, for a quick look");
    app.add_flag("--draw-truth", markTruth, "draw the ground truth onto the written frames (for looking, not for tracking)");
    app.add_flag("--list", list, "print the scenario names and exit");
    if (auto rc = hd::tools::parseCommandLine(app, argc, argv, kTool)) return *rc;
    if (list) {
        for (const auto& n : hd::synth::Scenario::names()) std::cout << n << '\n';
        return 0;
    }

    const auto sz = hd::synth::parseSize(size);
    if (!sz) return fail(sz.error());
    config.width = sz->width;
    config.height = sz->height;
    const auto bg = hd::synth::parseBackground(background);
    if (!bg) return fail(bg.error());
    config.background = *bg;
    const auto sl = hd::synth::parseSleeve(sleeve);
    if (!sl) return fail(sl.error());
    config.sleeve = *sl;
    if (duration < 0.0 || !std::isfinite(duration)) return fail("--duration: expected a positive number of seconds");
    if (duration > 0.0) config.frames = std::max<std::int64_t>(1, std::llround(duration * config.fps));
    if (codec != "mjpg" && codec != "ffv1") return fail("--codec '" + codec + "': expected mjpg or ffv1");
    if (!controlsPath.empty() && performPath.empty()) return fail("--truth-controls: needs --perform TELEMETRY.csv");
    if (out.empty() && truthPath.empty() && sheetPath.empty() && controlsPath.empty())
        return fail("nothing to write: give --out VIDEO, --truth CSV, --truth-controls CSV and/or --sheet PNG");

    // --perform: the person follows the drive; each frame's command is set before it is rendered
    // (as the demo driver does), so the scenario just shows the current command.
    std::optional<hd::synth::PerformedDrive> performer;
    auto command = std::make_shared<hd::synth::DriverCommand>();
    std::optional<hd::synth::Scenario> scenario;
    if (!performPath.empty()) {
        auto drive = hd::synth::readTelemetryCsv(performPath);
        if (!drive) return fail(drive.error());
        performer.emplace(std::move(*drive));
        config.scenario = "perform";
        // Default length: the whole drive, its last row included.
        if (duration == 0.0 && framesOpt->count() == 0)
            config.frames = static_cast<std::int64_t>(std::floor(performer->durationS() * config.fps + 1e-9)) + 1;
        *command = performer->at(0.0).command;
        hd::synth::BodyLayout body = performer->settings().body;
        body.armReach = config.armReach;  // the named scenarios get it from the config; this one is built here
        scenario = hd::synth::Scenario::perform([command](double) { return *command; },
                                                static_cast<double>(config.frames) / config.fps + 1.0, body);
    }

    hd::synth::SyntheticDriver driver = scenario ? hd::synth::SyntheticDriver(config, std::move(*scenario))
                                                 : hd::synth::SyntheticDriver(config);
    if (!driver.ok()) return fail(driver.error());
    if (!driver.warning().empty()) std::cerr << "handdrive-synth: warning: " << driver.warning() << '\n';

    std::ofstream truth;
    if (!truthPath.empty()) {
        truth.open(truthPath);
        if (!truth) return fail(truthPath + ": cannot open for writing");
        hd::writeMotionCsvHeader(truth);
    }
    std::ofstream controls;
    if (!controlsPath.empty()) {
        controls.open(controlsPath, std::ios::binary | std::ios::trunc);
        if (!controls) return fail(controlsPath + ": cannot open for writing");
        controls << "frame,time_s,wheel_deg,zone,depth,steer,throttle,brake\n";
    }
    cv::VideoWriter video;
    if (!out.empty()) {
        const bool pngs = out.find('%') != std::string::npos;
        const int fourcc = pngs ? 0 : codec == "ffv1" ? cv::VideoWriter::fourcc('F', 'F', 'V', '1')
                                                       : cv::VideoWriter::fourcc('M', 'J', 'P', 'G');
        try {
            video.open(out, pngs ? cv::CAP_IMAGES : cv::CAP_FFMPEG, fourcc, config.fps, {config.width, config.height});
        } catch (const cv::Exception&) {
        }
        if (!video.isOpened()) return fail(out + ": cannot open the video for writing (expected a writable .avi path)");
    }

    // Contact sheet: 4 x 3 frames at half size, spread evenly over the clip.
    constexpr int kSheetCols = 4, kSheetRows = 3;
    cv::Mat sheet;
    if (!sheetPath.empty()) sheet = cv::Mat::zeros(kSheetRows * config.height / 2, kSheetCols * config.width / 2, CV_8UC3);
    const std::int64_t n = driver.frameCount();
    cv::Mat frame;
    hd::MotionFrame gt;
    for (;;) {
        const std::int64_t index = driver.position();
        if (!driver.ok() || index >= n) break;
        if (performer) {
            const hd::synth::PerformedFrame& p = performer->at(static_cast<double>(index) / config.fps);
            *command = p.command;
            if (controls.is_open()) {
                char row[200];
                const std::string_view zone = hd::toString(p.intent.zone);
                std::snprintf(row, sizeof row, "%lld,%.4f,%.3f,%.*s,%.4f,%.4f,%.4f,%.4f\n", static_cast<long long>(index),
                              p.videoTimeS, p.command.wheelAngleDeg, static_cast<int>(zone.size()), zone.data(),
                              static_cast<double>(p.intent.depth), static_cast<double>(p.controls.steer),
                              static_cast<double>(p.controls.throttle), static_cast<double>(p.controls.brake));
                controls << row;
            }
        }
        if (!driver.next(frame, gt)) break;
        if (markTruth) drawTruth(frame, gt);
        if (video.isOpened()) video.write(frame);
        if (truth.is_open()) hd::writeMotionCsvRows(truth, gt);
        if (!sheet.empty()) {
            for (int k = 0; k < kSheetCols * kSheetRows; ++k) {
                if (gt.frameIndex != k * (n - 1) / (kSheetCols * kSheetRows - 1)) continue;
                const cv::Rect cell((k % kSheetCols) * config.width / 2, (k / kSheetCols) * config.height / 2,
                                    config.width / 2, config.height / 2);
                cv::resize(frame, sheet(cell), cell.size(), 0, 0, cv::INTER_AREA);
                cv::putText(sheet, std::to_string(gt.frameIndex), cell.tl() + cv::Point(4, 14), cv::FONT_HERSHEY_SIMPLEX,
                            0.4, cv::Scalar(0, 0, 255));
            }
        }
    }
    if (!sheet.empty()) {
        bool written = false;
        try {
            written = cv::imwrite(sheetPath, sheet);
        } catch (const cv::Exception&) {
        }
        if (!written) return fail(sheetPath + ": cannot write the contact sheet (expected a writable .png path)");
    }
    if (!driver.ok()) return fail(driver.error());
    if (truth.is_open()) {
        truth.flush();
        if (!truth) return fail(truthPath + ": write failed");
    }
    if (controls.is_open()) {
        controls.flush();
        if (!controls) return fail(controlsPath + ": write failed");
    }
    std::cout << "handdrive-synth: " << driver.frameCount() << " frames of '" << config.scenario << "' at " << config.width
              << "x" << config.height << (out.empty() ? "" : " -> " + out) << (truthPath.empty() ? "" : ", truth -> " + truthPath)
              << (controlsPath.empty() ? "" : ", controls -> " + controlsPath)
              << '\n';
    return 0;
}
