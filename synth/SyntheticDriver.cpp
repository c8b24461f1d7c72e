#include "synth/SyntheticDriver.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <filesystem>
#include <numbers>
#include <vector>

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "synth/Palette.h"

namespace hd::synth {

bool layer::isSkin(std::uint8_t v) {
    if (v == kNeck || v == kEar || v == kFace || v == kFaceShade || v == kFaceLight) return true;
    for (std::uint8_t base : {kRightArm, kLeftArm})
        if (v == base + kForearm || v == base + kForearmShade || v == base + kHand || v == base + kHandShade ||
            v == base + kUpperArm || v == base + kUpperArmShade)
            return true;
    return false;
}

// ---------------------------------------------------------------------------------------------
// Drawing primitives on the layer map. Everything is drawn with 4 fractional bits (shift = 4) so
// slow motions move edges by sub-pixel steps; the layer map itself is hard-edged and exact, the
// colour image gets its anti-aliasing from a small blur afterwards.
// ---------------------------------------------------------------------------------------------
namespace {

constexpr int kShift = 4;
constexpr double kOne = 1 << kShift;

cv::Point fixedPoint(cv::Point2d p) { return {cvRound(p.x * kOne), cvRound(p.y * kOne)}; }

cv::Point2d unit(cv::Point2d v) {
    const double n = std::hypot(v.x, v.y);
    return n > 1e-12 ? v * (1.0 / n) : cv::Point2d(0.0, -1.0);
}

cv::Point2d rotateCcw(cv::Point2d v, double deg) {
    // Counter-clockwise as seen in the image (y points down).
    const double a = deg * std::numbers::pi / 180.0;
    const double c = std::cos(a), s = std::sin(a);
    return {v.x * c + v.y * s, -v.x * s + v.y * c};
}

void fillEllipse(cv::Mat& img, cv::Point2d centre, cv::Point2d axes, double ccwDeg, std::uint8_t id, int startDeg = 0,
                 int endDeg = 360) {
    const cv::Size ax(std::max(1, cvRound(axes.x * kOne)), std::max(1, cvRound(axes.y * kOne)));
    // cv::ellipse's angle turns clockwise in the image.
    cv::ellipse(img, fixedPoint(centre), ax, -ccwDeg, startDeg, endDeg, cv::Scalar(id), cv::FILLED, cv::LINE_8, kShift);
}

/// A tapered capsule from a (radius ra) to b (radius rb): two discs joined by their tangent quad.
void capsule(cv::Mat& img, cv::Point2d a, cv::Point2d b, double ra, double rb, std::uint8_t id) {
    const cv::Point2d d = unit(b - a);
    const cv::Point2d n(-d.y, d.x);
    const std::array<cv::Point, 4> quad = {fixedPoint(a + n * ra), fixedPoint(b + n * rb), fixedPoint(b - n * rb),
                                           fixedPoint(a - n * ra)};
    cv::fillConvexPoly(img, quad.data(), 4, cv::Scalar(id), cv::LINE_8, kShift);
    cv::circle(img, fixedPoint(a), std::max(1, cvRound(ra * kOne)), cv::Scalar(id), cv::FILLED, cv::LINE_8, kShift);
    cv::circle(img, fixedPoint(b), std::max(1, cvRound(rb * kOne)), cv::Scalar(id), cv::FILLED, cv::LINE_8, kShift);
}

void fillPolygon(cv::Mat& img, const std::vector<cv::Point2d>& pts, std::uint8_t id) {
    std::vector<cv::Point> fp;
    fp.reserve(pts.size());
    for (const auto& p : pts) fp.push_back(fixedPoint(p));
    const cv::Point* data = fp.data();
    const int n = static_cast<int>(fp.size());
    cv::fillPoly(img, &data, &n, 1, cv::Scalar(id), cv::LINE_8, kShift);
}

int countLayers(const cv::Mat& layers, cv::Rect roi, std::uint8_t lo, std::uint8_t hi) {
    roi &= cv::Rect(0, 0, layers.cols, layers.rows);
    if (roi.empty()) return 0;
    cv::Mat in;
    cv::inRange(layers(roi), cv::Scalar(lo), cv::Scalar(hi), in);
    return cv::countNonZero(in);
}

cv::Vec3b scaled(cv::Vec3b c, double k) {
    return {cv::saturate_cast<uchar>(c[0] * k), cv::saturate_cast<uchar>(c[1] * k), cv::saturate_cast<uchar>(c[2] * k)};
}

cv::Vec3b mix(cv::Vec3b a, cv::Vec3b b, double t) {
    return {cv::saturate_cast<uchar>(a[0] * (1 - t) + b[0] * t), cv::saturate_cast<uchar>(a[1] * (1 - t) + b[1] * t),
            cv::saturate_cast<uchar>(a[2] * (1 - t) + b[2] * t)};
}

/// Rejects colours a skin detector would accept (YCrCb chroma box around all skin tones), so the
/// clutter tests the tracker's edges and shapes rather than being another hand.
bool skinLike(cv::Vec3b bgr) {
    cv::Mat px(1, 1, CV_8UC3, cv::Scalar(bgr[0], bgr[1], bgr[2])), ycc;
    cv::cvtColor(px, ycc, cv::COLOR_BGR2YCrCb);
    const cv::Vec3b v = ycc.at<cv::Vec3b>(0, 0);
    return v[1] >= 133 && v[1] <= 180 && v[2] >= 77 && v[2] <= 130 && v[0] > 30;
}

}  // namespace

// ---------------------------------------------------------------------------------------------
// State
// ---------------------------------------------------------------------------------------------
struct SyntheticDriver::Impl {
    SynthConfig config;
    std::string error;
    std::string warning;
    std::optional<Scenario> scenario;
    std::int64_t frameCount = 0;
    std::int64_t position = 0;

    std::array<cv::Vec3b, 256> colours{};  ///< colour of each layer value (0 = background image)
    cv::Mat background;                     ///< BGR, frame size
    std::vector<cv::Mat> noisePool;         ///< CV_16SC3 Gaussian noise images
    cv::Mat layers;                         ///< CV_8UC1
    cv::Mat colour, blurA, blurB;           ///< scratch
    cv::Mat handCanvas;                     ///< scratch: one hand drawn unclipped
    /// Per hand (right, left): the share of its pixels inside the frame, from the last renderLayers
    /// that counted pixels.
    std::array<double, 2> handInFrameShare{};
    std::array<ShapeTruth, 2> shapeTruth{};  ///< why each hand's truth shape is what it is
    Pose pose;                              ///< of the last rendered frame
    Pose firstPose;                         ///< pose at t = 0, the "calibration" sizes for z

    /// Distance (SynthConfig::faceHeightShare): the person is scaled by distanceK about the frame
    /// centre and moved down by distanceDy pixels; 1 and 0 for the standard distance.
    double distanceK = 1.0;
    double distanceDy = 0.0;

    void build();
    void makeBackground();
    /// SynthConfig::bystanders: static head-and-shoulders figures drawn into the background.
    void drawBystanders();
    /// Body units to image pixels at depth scale `scale`.
    cv::Point2d toImage(cv::Point2d q, double scale) const;
    void renderLayers(const Pose& p, std::array<int, 3>* ownPixels, std::array<int, 3>* visiblePixels);
    void colourise(double t, cv::Mat& out);
    void renderFrame(std::int64_t index, cv::Mat& out, MotionFrame& truth);
};

// ---------------------------------------------------------------------------------------------
// Set-up: colours, background, noise
// ---------------------------------------------------------------------------------------------
void SyntheticDriver::Impl::build() {
    if (scenario) {
        // A scenario handed in: the config's name does not matter, everything else must be valid.
        SynthConfig named = config;
        named.scenario = Scenario::names().front();
        if (auto v = validate(named); !v) {
            error = v.error();
            return;
        }
    } else {
        if (auto v = validate(config); !v) {
            error = v.error();
            return;
        }
        BodyLayout body = config.varyPerson ? variedBody(config.seed) : BodyLayout{};
        body.armReach = config.armReach;
        scenario = *Scenario::make(config.scenario, config.seed, body);
    }
    frameCount = config.frames > 0 ? config.frames
                                   : std::max<std::int64_t>(1, std::llround(scenario->durationS() * config.fps));
    cv::RNG rng(config.seed * 2654435761u + 1u);

    const cv::Vec3b skin = *skinTone(config.skin);
    const auto& clothNames = clothingNames();
    const std::string cloth =
        config.clothing == "auto" ? clothNames[static_cast<std::size_t>(rng.uniform(0, static_cast<int>(clothNames.size())))]
                                  : config.clothing;
    // Skin-coloured clothing (a beige or tan shirt): the person's own tone, a little lighter and
    // less saturated, well inside any skin detector's chroma range.
    const cv::Vec3b clothing = cloth == "skin" ? mix(skin, cv::Vec3b{200, 212, 225}, 0.3) : *clothingColour(cloth);
    static const std::array<cv::Vec3b, 4> kHairColours = {cv::Vec3b{22, 22, 26}, cv::Vec3b{28, 45, 80}, cv::Vec3b{70, 140, 190},
                                                    cv::Vec3b{140, 140, 145}};
    const cv::Vec3b hair = kHairColours[static_cast<std::size_t>(rng.uniform(0, 4))];
    const cv::Vec3b shade = scaled(skin, 0.78);

    using namespace layer;
    colours.fill({0, 0, 0});
    colours[kSeat] = {48, 44, 42};
    colours[kClothing] = clothing;
    colours[kClothingShade] = clothing[0] + clothing[1] + clothing[2] > 300 ? scaled(clothing, 0.75) : scaled(clothing, 0.6);
    colours[kNeck] = scaled(skin, 0.9);  // under the chin, less light
    colours[kHair] = hair;
    colours[kEar] = scaled(skin, 0.92);
    colours[kFace] = skin;
    colours[kFaceShade] = shade;
    colours[kFaceLight] = mix(skin, cv::Vec3b{235, 240, 250}, 0.30);
    // Eye whites sit in the socket's shadow: only part-way from the skin tone to white.
    colours[kEyeWhite] = mix(shade, cv::Vec3b{205, 208, 212}, 0.5);
    colours[kIris] = {36, 40, 46};
    colours[kBrow] = mix(hair, cv::Vec3b{20, 22, 28}, 0.5);  // brows stay darker than the skin, even for fair hair
    colours[kLips] = mix(scaled(skin, 0.75), cv::Vec3b{60, 50, 150}, 0.4);
    for (std::uint8_t base : {kRightArm, kLeftArm}) {
        colours[base + kSleeve] = clothing;
        colours[base + kForearm] = skin;
        colours[base + kForearmShade] = shade;
        colours[base + kHand] = skin;
        colours[base + kHandShade] = shade;
        colours[base + kUpperArm] = skin;
        colours[base + kUpperArmShade] = shade;
    }
    makeBackground();

    if (config.noiseSigma > 0.0) {
        cv::RNG noiseRng(config.seed * 40503u + 99u);
        for (int i = 0; i < 4; ++i) {
            cv::Mat n(config.height, config.width, CV_16SC3);
            noiseRng.fill(n, cv::RNG::NORMAL, 0.0, config.noiseSigma);
            noisePool.push_back(n);
        }
    }
    layers = cv::Mat::zeros(config.height, config.width, CV_8UC1);
    firstPose = scenario->at(0.0);
    if (config.faceHeightShare > 0.0) {
        const BodyLayout& b = scenario->body();
        distanceK = config.faceHeightShare / (2.0 * b.faceAxes.y * firstPose.scale);
        // Scaled about the frame centre; a near face would leave the frame at the top, so it is
        // moved down until the hair clears the top edge by 3 % of the frame.
        const double H = config.height;
        const double faceY = b.scalePivotY * H + (b.faceCentre.y - b.scalePivotY) * H * firstPose.scale;  // unscaled
        const double faceTop = H * 0.5 + distanceK * (faceY - H * 0.5) -
                               (b.faceAxes.y + 0.03) * H * firstPose.scale * distanceK;
        distanceDy = std::max(0.0, 0.03 * H - faceTop);
    }
    drawBystanders();  // needs the distance: they are sized and placed by the driver's face
}

void SyntheticDriver::Impl::drawBystanders() {
    if (config.bystanders <= 0) return;
    const BodyLayout& b = scenario->body();
    cv::RNG rng(config.seed * 7727u + 3u);
    const auto& tones = skinToneNames();
    const double W = config.width, H = config.height;
    // The driver's face in pixels (its centre and vertical semi-axis at the first frame).
    const cv::Point2d driverFace = toImage(b.faceCentre, firstPose.scale);
    const double driverFaceB = b.faceAxes.y * H * firstPose.scale * distanceK;
    for (int i = 0; i < config.bystanders; ++i) {
        const double k = rng.uniform(0.45, 0.7);
        const double fb = driverFaceB * k, fa = fb * b.faceAxes.x / b.faceAxes.y;
        // Beside the driver's head, left then right (the first one's side from the seed), clear
        // of the driver's shoulders.
        const int side = (i == 0 ? rng.uniform(0, 2) : 1 - (rng.uniform(0, 2))) * 2 - 1;
        const double dx = side * rng.uniform(3.2, 4.2) * driverFaceB;
        const cv::Point c(cvRound(std::clamp(driverFace.x + dx, 1.5 * fa, W - 1.5 * fa)),
                          cvRound(std::clamp(driverFace.y + rng.uniform(-0.6, 0.3) * driverFaceB, 1.5 * fb, H - 2.5 * fb)));
        const cv::Vec3b tone = *skinTone(tones[static_cast<std::size_t>(rng.uniform(0, static_cast<int>(tones.size())))]);
        const cv::Scalar skinCol(tone[0], tone[1], tone[2]), shadeCol = skinCol * 0.78;
        const cv::Scalar cloth(rng.uniform(30, 120), rng.uniform(30, 120), rng.uniform(30, 120));
        const auto sz = [](double a, double bb) { return cv::Size(std::max(1, cvRound(a)), std::max(1, cvRound(bb))); };
        // Shoulders and neck, then the head: hair, face, eyes, brows, mouth.
        cv::ellipse(background, c + cv::Point(0, cvRound(2.6 * fb)), sz(3.2 * fa, 1.4 * fb), 0, 180, 360, cloth, cv::FILLED, cv::LINE_AA);
        cv::rectangle(background, cv::Rect(c.x - cvRound(0.45 * fa), c.y + cvRound(0.6 * fb), std::max(1, cvRound(0.9 * fa)),
                                           std::max(1, cvRound(0.9 * fb))),
                      shadeCol, cv::FILLED, cv::LINE_AA);
        cv::ellipse(background, c - cv::Point(0, cvRound(0.15 * fb)), sz(1.12 * fa, 1.05 * fb), 0, 0, 360, cv::Scalar(30, 30, 35),
                    cv::FILLED, cv::LINE_AA);
        cv::ellipse(background, c + cv::Point(0, cvRound(0.08 * fb)), sz(fa, fb * 0.95), 0, 0, 360, skinCol, cv::FILLED, cv::LINE_AA);
        for (int e : {-1, 1}) {
            const cv::Point eye = c + cv::Point(cvRound(e * 0.42 * fa), -cvRound(0.1 * fb));
            cv::ellipse(background, eye, sz(0.2 * fa, 0.09 * fb), 0, 0, 360, cv::Scalar(200, 204, 208), cv::FILLED, cv::LINE_AA);
            cv::circle(background, eye, std::max(1, cvRound(0.08 * fa)), cv::Scalar(40, 40, 46), cv::FILLED, cv::LINE_AA);
            cv::line(background, eye + cv::Point(-cvRound(0.22 * fa), -cvRound(0.2 * fb)), eye + cv::Point(cvRound(0.22 * fa), -cvRound(0.22 * fb)),
                     cv::Scalar(30, 30, 36), std::max(1, cvRound(0.06 * fb)), cv::LINE_AA);
        }
        cv::ellipse(background, c + cv::Point(0, cvRound(0.5 * fb)), sz(0.32 * fa, 0.08 * fb), 0, 0, 360, shadeCol * 0.8, cv::FILLED,
                    cv::LINE_AA);
    }
}

cv::Point2d SyntheticDriver::Impl::toImage(cv::Point2d q, double scale) const {
    const BodyLayout& b = scenario->body();
    const double W = config.width, H = config.height;
    const double bodyPx = H * scale;
    const cv::Point2d p(W * 0.5 + (q.x + b.offsetX) * bodyPx, b.scalePivotY * H + (q.y - b.scalePivotY) * bodyPx);
    if (config.faceHeightShare <= 0.0) return p;  // the standard distance, bit for bit
    return {W * 0.5 + distanceK * (p.x - W * 0.5), H * 0.5 + distanceK * (p.y - H * 0.5) + distanceDy};
}

void SyntheticDriver::Impl::makeBackground() {
    const int w = config.width, h = config.height;
    cv::RNG rng(config.seed * 31u + 7u);
    static const std::array<cv::Vec3b, 4> kWalls = {cv::Vec3b{196, 198, 198}, cv::Vec3b{205, 190, 172},
                                                     cv::Vec3b{182, 200, 186}, cv::Vec3b{150, 150, 152}};
    const cv::Vec3b wall = kWalls[static_cast<std::size_t>(rng.uniform(0, 4))];
    background.create(h, w, CV_8UC3);
    // A wall lit from above: a gentle vertical gradient.
    for (int y = 0; y < h; ++y) background.row(y).setTo(cv::Scalar(wall * 1.0) * (1.06 - 0.16 * y / h));

    Background kind = config.background;
    if (kind == Background::Photo) {
        std::vector<std::filesystem::path> photos;
        std::error_code ec;
        for (const auto& e : std::filesystem::directory_iterator(config.photoDir, ec))
            if (e.path().extension() == ".jpg") photos.push_back(e.path());
        std::sort(photos.begin(), photos.end());
        // Prefer photographs of real scenes (rooms, buildings, streets) when they are there.
        static const std::array<const char*, 5> kScenes = {"home.jpg", "building.jpg", "leuvenA.jpg", "leuvenB.jpg",
                                                            "aero1.jpg"};
        std::vector<std::filesystem::path> scenes;
        for (const auto& p : photos)
            if (std::find(kScenes.begin(), kScenes.end(), p.filename().string()) != kScenes.end()) scenes.push_back(p);
        if (!scenes.empty()) photos = scenes;
        cv::Mat img;
        if (!photos.empty()) {
            const auto& path = photos[static_cast<std::size_t>(rng.uniform(0, static_cast<int>(photos.size())))];
            img = cv::imread(path.string(), cv::IMREAD_COLOR);
            if (img.empty()) warning = path.string() + ": cannot read the photograph, using the cluttered background";
        } else {
            warning = config.photoDir + ": no *.jpg photographs (install opencv-doc), using the cluttered background";
        }
        if (!img.empty()) {
            // Cover the frame, crop the centre, and defocus a little: the background is far away.
            const double k = std::max(double(w) / img.cols, double(h) / img.rows);
            cv::Mat big;
            cv::resize(img, big, cv::Size(), k, k, cv::INTER_AREA);
            big(cv::Rect((big.cols - w) / 2, (big.rows - h) / 2, w, h)).copyTo(background);
            const double sigma = 0.8 * h / 240.0;
            cv::GaussianBlur(background, background, cv::Size(), sigma);
            return;
        }
        kind = Background::Cluttered;
    }
    if (kind == Background::Skin) {
        // Wood panels, beige cushions, orange posters: every colour is one of the skin tones at
        // 0.55..1.25 of its lightness with a small hue jitter, so a skin-colour detector sees them
        // all. Large, static patches, some as big as a hand's whole reach.
        const auto& tones = skinToneNames();
        const double s = h / 480.0;
        for (int i = 0; i < 16; ++i) {
            const cv::Vec3b tone = *skinTone(tones[static_cast<std::size_t>(rng.uniform(0, static_cast<int>(tones.size())))]);
            const double k = rng.uniform(0.55, 1.25);
            const cv::Scalar col(std::clamp(tone[0] * k + rng.uniform(-8.0, 8.0), 0.0, 255.0),
                                 std::clamp(tone[1] * k + rng.uniform(-8.0, 8.0), 0.0, 255.0), std::clamp(tone[2] * k, 0.0, 255.0));
            const cv::Point p(rng.uniform(0, w), rng.uniform(0, h));
            if (rng.uniform(0, 3) == 0)
                cv::ellipse(background, p, cv::Size(cvRound(rng.uniform(30, 110) * s), cvRound(rng.uniform(30, 110) * s)),
                            rng.uniform(0.0, 180.0), 0, 360, col, cv::FILLED, cv::LINE_AA);
            else
                cv::rectangle(background, cv::Rect(p.x - cvRound(rng.uniform(30, 140) * s), p.y - cvRound(rng.uniform(30, 140) * s),
                                                   cvRound(rng.uniform(60, 280) * s), cvRound(rng.uniform(60, 280) * s)),
                              col, cv::FILLED, cv::LINE_AA);
        }
        return;
    }
    if (kind == Background::Cluttered) {
        auto randomColour = [&] {
            while (true) {
                cv::Vec3b c(static_cast<uchar>(rng.uniform(0, 256)), static_cast<uchar>(rng.uniform(0, 256)),
                            static_cast<uchar>(rng.uniform(0, 256)));
                if (!skinLike(c)) return c;
            }
        };
        const double s = h / 480.0;
        const int count = 45;
        for (int i = 0; i < count; ++i) {
            const cv::Vec3b c = randomColour();
            const cv::Scalar col(c[0], c[1], c[2]);
            const cv::Point p(rng.uniform(0, w), rng.uniform(0, h));
            switch (rng.uniform(0, 4)) {
                case 0: {  // posters, shelves, windows
                    const cv::Size sz(rng.uniform(20, 160), rng.uniform(15, 120));
                    cv::rectangle(background, cv::Rect(p, cv::Size(cvRound(sz.width * s), cvRound(sz.height * s))), col,
                                  cv::FILLED, cv::LINE_AA);
                    break;
                }
                case 1:
                    cv::circle(background, p, std::max(2, cvRound(rng.uniform(8, 50) * s)), col, cv::FILLED, cv::LINE_AA);
                    break;
                case 2: {  // cables, frames, door edges
                    const cv::Point q(p.x + rng.uniform(-200, 200), p.y + rng.uniform(-200, 200));
                    cv::line(background, p, q, col, std::max(1, cvRound(rng.uniform(1, 7) * s)), cv::LINE_AA);
                    break;
                }
                default: {
                    std::vector<cv::Point> tri = {p, {p.x + rng.uniform(-90, 90), p.y + rng.uniform(-90, 90)},
                                                  {p.x + rng.uniform(-90, 90), p.y + rng.uniform(-90, 90)}};
                    cv::fillConvexPoly(background, tri, col, cv::LINE_AA);
                }
            }
        }
    }
}

// ---------------------------------------------------------------------------------------------
// The layer map: back to front, seat, torso, neck, head, then the two arms (the one behind first).
// ---------------------------------------------------------------------------------------------
void SyntheticDriver::Impl::renderLayers(const Pose& p, std::array<int, 3>* ownPixels, std::array<int, 3>* visiblePixels) {
    using namespace layer;
    const BodyLayout& b = scenario->body();
    const double H = config.height;
    const double bodyPx = H * p.scale * distanceK;  // pixels per body unit
    auto px = [&](cv::Point2d q) { return toImage(q, p.scale); };
    layers.setTo(cv::Scalar(kBackground));

    // Seat back and headrest behind the person. The body's lower edge (1.2) is below the frame at
    // the standard distance; a far camera (faceHeightShare) would show it, so it goes further down.
    const double low = config.faceHeightShare > 0.0 ? 4.0 : 1.2;
    const double seatLow = config.faceHeightShare > 0.0 ? 0.33 + 0.03 * (low - 1.2) / 0.73 : 0.33;
    fillPolygon(layers, {px({-0.30, 0.47}), px({0.30, 0.47}), px({seatLow, low}), px({-seatLow, low})}, kSeat);

    // Torso in clothing, shoulders rounded.
    fillPolygon(layers,
                {px({-0.19, 0.465}), px({0.19, 0.465}), px({0.245, 0.56}), px({0.235, low}), px({-0.235, low}),
                 px({-0.245, 0.56})},
                kClothing);
    for (int side : {kRight, kLeft}) fillEllipse(layers, px(b.shoulder(side)), cv::Point2d(0.06, 0.05) * bodyPx, 0.0, kClothing);
    // Neck and a V neckline, with the collar's shade.
    capsule(layers, px({0.0, 0.36}), px({0.0, 0.48}), 0.040 * bodyPx, 0.042 * bodyPx, kNeck);
    fillPolygon(layers, {px({-0.048, 0.468}), px({0.048, 0.468}), px({0.0, 0.545})}, kClothingShade);
    fillPolygon(layers, {px({-0.036, 0.466}), px({0.036, 0.466}), px({0.0, 0.53})}, kNeck);
    // Torso folds.
    capsule(layers, px({-0.07, 0.86}), px({-0.05, 0.98}), 0.003 * bodyPx, 0.003 * bodyPx, kClothingShade);
    capsule(layers, px({0.08, 0.88}), px({0.06, 1.0}), 0.003 * bodyPx, 0.003 * bodyPx, kClothingShade);

    // Head, rolled about the neck pivot. Offsets in face coordinates (body units, unrolled).
    const double roll = p.headRollDeg;
    const cv::Point2d faceC = b.neckPivot + rotateCcw(b.faceCentre - b.neckPivot, roll);
    const double fa = b.faceAxes.x, fb = b.faceAxes.y;
    const double fs = fa / 0.075;  // feature offsets below are for a face 0.075 wide
    auto face = [&](double dx, double dy) { return px(faceC + rotateCcw(cv::Point2d(dx, dy) * fs, roll)); };
    fillEllipse(layers, face(0.0, -0.012), cv::Point2d(fa + 0.011, fb + 0.008) * bodyPx, roll, kHair);
    for (double s : {-1.0, 1.0}) fillEllipse(layers, face(s * (fa - 0.002) / fs, 0.004), cv::Point2d(0.014, 0.026) * (fs * bodyPx), roll, kEar);
    fillEllipse(layers, face(0.0, 0.0), cv::Point2d(fa, fb) * bodyPx, roll, kFaceShade);
    fillEllipse(layers, face(0.0, -0.002), cv::Point2d(fa - 0.004, fb - 0.005) * bodyPx, roll, kFace);
    fillEllipse(layers, face(0.0, -0.046), cv::Point2d(fa + 0.006, 0.064 * fs) * bodyPx, roll, kHair, 180, 360);
    // Light catches the cheeks and the nose bridge.
    for (double s : {-1.0, 1.0})
        fillEllipse(layers, face(s * 0.036, 0.014), cv::Point2d(0.018, 0.013) * (fs * bodyPx), roll, kFaceLight);
    capsule(layers, face(0.0, -0.030), face(0.002, 0.010), 0.006 * fs * bodyPx, 0.007 * fs * bodyPx, kFaceLight);
    for (double s : {-1.0, 1.0}) {
        // Eye sockets are in shadow: real faces (and face detectors) have dark bands at the eyes
        // with a lighter nose bridge between them.
        fillEllipse(layers, face(s * 0.030, -0.021), cv::Point2d(0.021, 0.013) * (fs * bodyPx), roll, kFaceShade);
        capsule(layers, face(s * 0.014, -0.037), face(s * 0.047, -0.041), 0.0055 * fs * bodyPx, 0.0035 * fs * bodyPx, kBrow);
        fillEllipse(layers, face(s * 0.030, -0.017), cv::Point2d(0.014, 0.0072) * (fs * bodyPx), roll, kEyeWhite);
        fillEllipse(layers, face(s * 0.029, -0.017), cv::Point2d(0.0075, 0.0072) * (fs * bodyPx), roll, kIris);
    }
    capsule(layers, face(0.0, -0.008), face(0.005, 0.022), 0.003 * fs * bodyPx, 0.006 * fs * bodyPx, kFaceShade);
    fillEllipse(layers, face(0.0, 0.027), cv::Point2d(0.013, 0.0045) * (fs * bodyPx), roll, kFaceShade);
    fillEllipse(layers, face(0.0, 0.052), cv::Point2d(0.023, 0.0085) * (fs * bodyPx), roll, kLips);

    const cv::Point2d facePx = px(faceC);
    const double faceReach = (fb + 0.02) * bodyPx;
    const cv::Rect faceRoi(cvFloor(facePx.x - faceReach), cvFloor(facePx.y - faceReach), cvCeil(2 * faceReach) + 1,
                           cvCeil(2 * faceReach) + 1);
    if (ownPixels) (*ownPixels)[2] = countLayers(layers, faceRoi, kFaceFirst, kFaceLast);

    // Arms: sleeve (upper arm), bare forearm with the cuff at the elbow, hand.
    std::array<cv::Rect, 2> handRoi;
    // Upper arms first: they hang at the body's plane, so any forearm or hand (held forward) is in
    // front of both sleeves.
    for (int side : {kRight, kLeft}) {
        const std::uint8_t base = side == kRight ? kRightArm : kLeftArm;
        const auto s = static_cast<std::size_t>(side);
        const ArmPose arm = poseArm(b, side, p.palm[s], p.handScale[s]);
        const cv::Point2d S = px(arm.shoulder), E = px(arm.elbow);
        if (config.sleeve == Sleeve::Long) {
            capsule(layers, S, E, (b.sleeveHalfWidth + 0.004) * bodyPx, (b.elbowHalfWidth + 0.012) * bodyPx, kClothingShade);
            capsule(layers, S, E, b.sleeveHalfWidth * bodyPx, (b.elbowHalfWidth + 0.008) * bodyPx, base + kSleeve);
            continue;
        }
        // Bare upper arm (a little slimmer than the sleeve over it would be), then the sleeve over
        // its top part: to just above the elbow, over the top 40 %, or none at all.
        const double armTop = b.sleeveHalfWidth * 0.8, armBottom = b.elbowHalfWidth + 0.002;
        capsule(layers, S, E, (armTop + 0.003) * bodyPx, (armBottom + 0.003) * bodyPx, base + kUpperArmShade);
        capsule(layers, S, E, armTop * bodyPx, armBottom * bodyPx, base + kUpperArm);
        if (config.sleeve == Sleeve::None) continue;
        const double reach = config.sleeve == Sleeve::Elbow ? 0.8 : 0.4;
        const cv::Point2d end = S + (E - S) * reach;
        const double endHalf = b.sleeveHalfWidth + (b.elbowHalfWidth + 0.008 - b.sleeveHalfWidth) * reach;
        capsule(layers, S, end, (b.sleeveHalfWidth + 0.004) * bodyPx, (endHalf + 0.004) * bodyPx, kClothingShade);
        capsule(layers, S, end, b.sleeveHalfWidth * bodyPx, endHalf * bodyPx, base + kSleeve);
    }
    auto drawArm = [&](int side) {
        const std::uint8_t base = side == kRight ? kRightArm : kLeftArm;
        const double hs = p.handScale[static_cast<std::size_t>(side)];
        const ArmPose arm = poseArm(b, side, p.palm[static_cast<std::size_t>(side)], hs);
        const cv::Point2d E = px(arm.elbow), Wr = px(arm.wrist), P = px(arm.palm);
        const double u = bodyPx * hs;  // pixels per body unit for the hand
        capsule(layers, E, Wr, (b.elbowHalfWidth + 0.003) * bodyPx, (b.wristHalfWidth + 0.003) * u, base + kForearmShade);
        capsule(layers, E, Wr, b.elbowHalfWidth * bodyPx, b.wristHalfWidth * u, base + kForearm);
        // The sleeve's cuff over the elbow (long sleeves only).
        if (config.sleeve == Sleeve::Long)
            fillEllipse(layers, E, cv::Point2d(b.elbowHalfWidth + 0.010, b.elbowHalfWidth + 0.010) * bodyPx, 0.0, base + kSleeve);

        // Hand: palm ellipse, then fingers (open) or a curled-finger bar and a folded thumb (fist).
        const double f = std::clamp(p.openness[static_cast<std::size_t>(side)], 0.0, 1.0);
        const cv::Point2d d = arm.handDir, n(-d.y, d.x);
        const double thumbSide = side == kRight ? 1.0 : -1.0;  // palm towards the camera: thumb towards the midline
        const std::uint8_t skin = base + kHand, shade = base + kHandShade;
        const double angle = std::atan2(-d.y, d.x) * 180.0 / std::numbers::pi;  // ccw in the image
        // The hand is drawn twice: into the layer map, and when its pixels are counted, once more
        // unclipped into a canvas around it, to see how much of it the frame's edge cuts off.
        auto drawHand = [&](cv::Mat& target, cv::Point2d Q) {
            const cv::Point2d palmAxes(b.palmAlong * u, b.palmAcross * u);
            const double hu = u * b.palmAcross / 0.034;  // finger and knuckle sizes below are for a 0.034 palm
            fillEllipse(target, Q, palmAxes + cv::Point2d(0.003, 0.003) * hu, angle, shade);
            fillEllipse(target, Q, palmAxes, angle, skin);
            if (f > 0.02) {
                // Fingers from little to index across the hand; the index finger is next to the thumb.
                static constexpr std::array<double, 4> kOffset = {-0.027, -0.009, 0.009, 0.027};
                static constexpr std::array<double, 4> kLength = {0.036, 0.045, 0.048, 0.044};
                for (std::size_t i = 0; i < 4; ++i) {
                    const double off = kOffset[i] * thumbSide;
                    const cv::Point2d base0 = Q + d * (0.020 * hu) + n * (off * hu);
                    const cv::Point2d dir = rotateCcw(d, -off / 0.027 * 9.0);
                    const cv::Point2d tip = base0 + dir * (kLength[i] * f * hu);
                    capsule(target, base0, tip, 0.0085 * hu, 0.0075 * hu, shade);
                    capsule(target, base0, tip, 0.0072 * hu, 0.0062 * hu, skin);
                }
            }
            if (f < 0.98) {
                // Curled fingers: a knuckle bar growing as the hand closes, with creases between fingers.
                const double k = 1.0 - f;
                const cv::Point2d barC = Q + d * (0.024 * hu);
                const cv::Point2d barAxes = cv::Point2d(0.021 * hu, 0.036 * hu) * std::sqrt(k);
                fillEllipse(target, barC, barAxes + cv::Point2d(0.003, 0.003) * hu, angle, shade);
                fillEllipse(target, barC, barAxes, angle, skin);
                if (f < 0.5)
                    for (double off : {-0.018, 0.0, 0.018})
                        capsule(target, Q + d * (0.014 * hu) + n * (off * hu), Q + d * (0.040 * hu) + n * (off * hu), 0.0022 * hu,
                                0.0022 * hu, shade);
            }
            if (f >= 0.5) {
                const cv::Point2d tb = Q + n * (thumbSide * 0.022 * hu) - d * (0.008 * hu);
                const cv::Point2d tdir = unit(d * 0.55 + n * (thumbSide * 0.85));
                const cv::Point2d tt = tb + tdir * (0.036 * (0.35 + 0.65 * f) * hu);
                capsule(target, tb, tt, 0.0100 * hu, 0.0088 * hu, shade);
                capsule(target, tb, tt, 0.0088 * hu, 0.0075 * hu, skin);
            } else {
                const cv::Point2d ta = Q + n * (thumbSide * 0.030 * hu) - d * (0.004 * hu);
                const cv::Point2d tb = Q - n * (thumbSide * 0.006 * hu) + d * (0.012 * hu);
                capsule(target, ta, tb, 0.0100 * hu, 0.0090 * hu, shade);
                capsule(target, ta, tb, 0.0085 * hu, 0.0075 * hu, skin);
            }
        };
        drawHand(layers, P);
        const double reach = 0.13 * u;
        handRoi[static_cast<std::size_t>(side)] =
            cv::Rect(cvFloor(P.x - reach), cvFloor(P.y - reach), cvCeil(2 * reach) + 1, cvCeil(2 * reach) + 1);
        if (ownPixels) {
            const cv::Rect roi = handRoi[static_cast<std::size_t>(side)];
            (*ownPixels)[static_cast<std::size_t>(side)] = countLayers(layers, roi, base + kHand, base + kHandShade);
            handCanvas.create(roi.size(), CV_8UC1);
            handCanvas.setTo(0);
            drawHand(handCanvas, P - cv::Point2d(roi.tl()));
            const int whole = cv::countNonZero(handCanvas);
            const cv::Rect inFrame = (roi & cv::Rect(0, 0, layers.cols, layers.rows)) - roi.tl();
            const int seen = inFrame.empty() ? 0 : cv::countNonZero(handCanvas(inFrame));
            handInFrameShare[static_cast<std::size_t>(side)] = whole > 0 ? double(seen) / whole : 0.0;
        }
    };
    if (p.rightArmInFront) {
        drawArm(kLeft);
        drawArm(kRight);
    } else {
        drawArm(kRight);
        drawArm(kLeft);
    }
    if (visiblePixels) {
        (*visiblePixels)[0] = countLayers(layers, handRoi[0], kRightArm + kHand, kRightArm + kHandShade);
        (*visiblePixels)[1] = countLayers(layers, handRoi[1], kLeftArm + kHand, kLeftArm + kHandShade);
        (*visiblePixels)[2] = countLayers(layers, faceRoi, kFaceFirst, kFaceLast);
    }
}

// ---------------------------------------------------------------------------------------------
// Colour: layer colours (or the background) times the light, then anti-aliasing.
// ---------------------------------------------------------------------------------------------
void SyntheticDriver::Impl::colourise(double t, cv::Mat& out) {
    const int w = config.width, h = config.height;
    // Brightness and a side light drift slowly (periods of several seconds, like clouds or a
    // passing street light); fixed-point 8.8 factors per column keep the loop integer.
    std::vector<int> gain(static_cast<std::size_t>(w), 256);
    const bool scaled = config.lightingChanges || config.exposureChanges;
    if (scaled) {
        double g = 1.0, side = 0.0;
        if (config.lightingChanges) {
            g = 1.0 + 0.22 * std::sin(2.0 * std::numbers::pi * t / 6.5);
            side = 0.30 * std::sin(2.0 * std::numbers::pi * t / 9.0 + 1.0);
        }
        if (config.exposureChanges) {
            // The jump of period k is drawn from the seed and k alone: frame i does not depend on
            // the frames rendered before it.
            constexpr double kPeriodS = 2.5, kSettleS = 0.7;
            const auto k = static_cast<std::uint64_t>(std::floor(t / kPeriodS));
            cv::RNG jump(config.seed * 0x9E3779B97F4A7C15ull + k * 7919u + 17u);
            const double target = jump.uniform(0.65, 1.4);
            g *= 1.0 + (target - 1.0) * std::exp(-(t - static_cast<double>(k) * kPeriodS) / kSettleS);
        }
        for (int x = 0; x < w; ++x)
            gain[static_cast<std::size_t>(x)] = std::clamp(cvRound(256.0 * g * (1.0 + side * (double(x) / w - 0.5))), 0, 640);
    }
    colour.create(h, w, CV_8UC3);
    for (int y = 0; y < h; ++y) {
        const uchar* lab = layers.ptr<uchar>(y);
        const cv::Vec3b* bg = background.ptr<cv::Vec3b>(y);
        cv::Vec3b* dst = colour.ptr<cv::Vec3b>(y);
        if (!scaled) {
            for (int x = 0; x < w; ++x) dst[x] = lab[x] ? colours[lab[x]] : bg[x];
        } else {
            for (int x = 0; x < w; ++x) {
                const cv::Vec3b c = lab[x] ? colours[lab[x]] : bg[x];
                const int g = gain[static_cast<std::size_t>(x)];
                dst[x] = {static_cast<uchar>(std::min(255, (c[0] * g) >> 8)), static_cast<uchar>(std::min(255, (c[1] * g) >> 8)),
                          static_cast<uchar>(std::min(255, (c[2] * g) >> 8))};
            }
        }
    }
    // Optics: a slight blur so edges are not aliased staircases (a real lens is never this sharp).
    cv::GaussianBlur(colour, out, cv::Size(3, 3), 0.7);
}

void SyntheticDriver::Impl::renderFrame(std::int64_t index, cv::Mat& out, MotionFrame& truth) {
    const double dt = 1.0 / config.fps;
    const double t = static_cast<double>(index) * dt;
    out.release();  // never write into a buffer the caller may still hold from the previous frame
    if (config.motionBlur) {
        // Shutter open for 2/3 of the frame interval: average three sub-frames around t; the
        // middle one is the ground truth.
        renderLayers(scenario->at(std::max(0.0, t - dt / 3.0)), nullptr, nullptr);
        colourise(t, blurA);
        renderLayers(scenario->at(t + dt / 3.0), nullptr, nullptr);
        colourise(t, blurB);
        cv::addWeighted(blurA, 0.5, blurB, 0.5, 0.0, blurA);
    }
    pose = scenario->at(t);
    std::array<int, 3> own{}, visible{};
    renderLayers(pose, &own, &visible);
    colourise(t, out);
    if (config.motionBlur) cv::addWeighted(out, 1.0 / 3.0, blurA, 2.0 / 3.0, 0.0, out);
    if (config.mirrored) {
        // The camera flips the picture before its noise and compression, as a selfie camera does.
        cv::flip(out, out, 1);
        cv::flip(layers, layers, 1);
    }
    if (!noisePool.empty()) {
        const std::uint64_t pick = (static_cast<std::uint64_t>(index) * 2654435761u + config.seed) % noisePool.size();
        cv::add(out, noisePool[pick], out, cv::noArray(), CV_8UC3);
    }
    if (config.jpegQuality > 0) {
        std::vector<uchar> buf;
        cv::imencode(".jpg", out, buf, {cv::IMWRITE_JPEG_QUALITY, config.jpegQuality});
        out = cv::imdecode(buf, cv::IMREAD_COLOR);
    }

    // Ground truth.
    const BodyLayout& b = scenario->body();
    const double W = config.width, H = config.height;
    const double bodyPx = H * pose.scale * distanceK;
    auto px = [&](cv::Point2d q) { return toImage(q, pose.scale); };
    truth = MotionFrame{};
    truth.frameIndex = index;
    truth.timeS = t;
    for (int side : {kRight, kLeft}) {
        const auto s = static_cast<std::size_t>(side);
        PartEstimate& e = truth.parts[s];
        e.part = side == kRight ? PartId::RightHand : PartId::LeftHand;
        const ArmPose arm = poseArm(b, side, pose.palm[s], pose.handScale[s]);
        const cv::Point2d P = px(arm.palm);
        e.x = static_cast<float>(P.x);
        e.y = static_cast<float>(P.y);
        e.radius = static_cast<float>(b.palmRadius() * bodyPx * pose.handScale[s]);
        e.z = static_cast<float>(pose.scale * pose.handScale[s] / (firstPose.scale * firstPose.handScale[s]));
        const bool inside = P.x >= 0 && P.y >= 0 && P.x < W && P.y < H;
        const double frac = own[s] > 0 ? double(visible[s]) / own[s] : 0.0;
        e.state = !inside || own[s] == 0 ? TrackState::Lost
                  : frac < kOccludedVisibleFraction ? TrackState::Occluded
                                                    : TrackState::Tracking;
        e.confidence = static_cast<float>(std::clamp(frac, 0.0, 1.0));
        const double f = pose.openness[s];
        ShapeTruth& why = shapeTruth[s];
        why = own[s] == 0 ? ShapeTruth::NotInView
              : f > 0.0 && f < 1.0 ? ShapeTruth::Transition
              : frac < 1.0 - kShapeHiddenFraction ? ShapeTruth::Hidden
              : handInFrameShare[s] < 1.0 - kShapeClippedFraction ? ShapeTruth::Clipped
                                                                   : ShapeTruth::Known;
        e.shape = why != ShapeTruth::Known ? HandShape::Unknown : f >= 1.0 ? HandShape::Open : HandShape::Fist;
        // Support rings up the forearm, wrist to elbow, for drawing and for chain-model tests.
        const cv::Point2d Wr = px(arm.wrist), E = px(arm.elbow);
        for (int k = 1; k <= 3; ++k) {
            const double u = k / 3.0;
            const cv::Point2d c = Wr + (E - Wr) * u;
            const double r = (b.wristHalfWidth * pose.handScale[s] * (1 - u) + b.elbowHalfWidth * u) * bodyPx;
            truth.chains[s].push_back({static_cast<float>(c.x), static_cast<float>(c.y), static_cast<float>(r)});
        }
    }
    PartEstimate& fe = truth[PartId::Face];
    fe.part = PartId::Face;
    const cv::Point2d faceC = px(b.neckPivot + rotateCcw(b.faceCentre - b.neckPivot, pose.headRollDeg));
    fe.x = static_cast<float>(faceC.x);
    fe.y = static_cast<float>(faceC.y);
    fe.radius = static_cast<float>(0.5 * (b.faceAxes.x + b.faceAxes.y) * bodyPx);
    fe.z = static_cast<float>(pose.scale / firstPose.scale);
    const double ff = own[2] > 0 ? double(visible[2]) / own[2] : 0.0;
    fe.state = own[2] == 0 ? TrackState::Lost : ff < kOccludedVisibleFraction ? TrackState::Occluded : TrackState::Tracking;
    fe.confidence = static_cast<float>(std::clamp(ff, 0.0, 1.0));
    fe.rollDeg = static_cast<float>(pose.headRollDeg);
    if (config.mirrored) {
        // Pixel column i shows what column W-1-i showed; a roll to the image's left becomes one to its right.
        for (PartEstimate& e : truth.parts) e.x = static_cast<float>(W - 1.0 - e.x);
        for (auto& chain : truth.chains)
            for (auto& ring : chain) ring.x = static_cast<float>(W - 1.0 - ring.x);
        fe.rollDeg = -fe.rollDeg;
    }
}

// ---------------------------------------------------------------------------------------------
// Public API
// ---------------------------------------------------------------------------------------------
SyntheticDriver::SyntheticDriver(const SynthConfig& config) : impl_(std::make_unique<Impl>()) {
    impl_->config = config;
    try {
        impl_->build();
    } catch (const cv::Exception& e) {
        impl_->error = std::string("synthetic driver: OpenCV error while setting up: ") + e.what();
    }
}
SyntheticDriver::SyntheticDriver(const SynthConfig& config, Scenario scenario) : impl_(std::make_unique<Impl>()) {
    impl_->config = config;
    impl_->scenario = std::move(scenario);
    try {
        impl_->build();
    } catch (const cv::Exception& e) {
        impl_->error = std::string("synthetic driver: OpenCV error while setting up: ") + e.what();
    }
}
SyntheticDriver::~SyntheticDriver() = default;
SyntheticDriver::SyntheticDriver(SyntheticDriver&&) noexcept = default;
SyntheticDriver& SyntheticDriver::operator=(SyntheticDriver&&) noexcept = default;

bool SyntheticDriver::ok() const { return impl_->error.empty(); }
const std::string& SyntheticDriver::error() const { return impl_->error; }
const std::string& SyntheticDriver::warning() const { return impl_->warning; }
const SynthConfig& SyntheticDriver::config() const { return impl_->config; }
std::int64_t SyntheticDriver::frameCount() const { return ok() ? impl_->frameCount : 0; }
std::int64_t SyntheticDriver::position() const { return impl_->position; }
void SyntheticDriver::rewind() { impl_->position = 0; }
const cv::Mat& SyntheticDriver::lastLayers() const { return impl_->layers; }
const std::array<ShapeTruth, 2>& SyntheticDriver::lastShapeTruth() const { return impl_->shapeTruth; }
const Pose& SyntheticDriver::lastPose() const { return impl_->pose; }

bool SyntheticDriver::next(cv::Mat& frame, MotionFrame& truth) {
    if (!render(impl_->position, frame, truth)) return false;
    ++impl_->position;
    return true;
}

bool SyntheticDriver::render(std::int64_t index, cv::Mat& frame, MotionFrame& truth) {
    if (!ok() || index < 0 || index >= impl_->frameCount) return false;
    try {
        impl_->renderFrame(index, frame, truth);
    } catch (const cv::Exception& e) {
        impl_->error = std::string("synthetic driver: OpenCV error while rendering: ") + e.what();
        return false;
    }
    return true;
}

}  // namespace hd::synth
