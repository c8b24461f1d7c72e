#include "sim/CarSettingsFile.h"

#include <cmath>
#include <numbers>
#include <sstream>

#include <nlohmann/json.hpp>

#include "common/JsonFile.h"
#include "common/TextFile.h"

namespace hd {

namespace {

struct ScalarField {
    const char* key;
    float CarSettings::*member;
    float lo, hi;     // accepted range, in the file's unit
    float toSi = 1.0f; // file unit -> the struct's unit
};

constexpr float kDeg = std::numbers::pi_v<float> / 180.0f;

// Ranges are generous (anything a road car could have) but keep the physics well-posed.
const ScalarField kScalars[] = {
    {"mass_kg", &CarSettings::massKg, 500, 4000},
    {"wheelbase_m", &CarSettings::wheelbaseM, 1.5f, 4.5f},
    {"track_width_m", &CarSettings::trackWidthM, 1.0f, 2.2f},
    {"front_weight_fraction", &CarSettings::frontWeightFraction, 0.3f, 0.7f},
    {"cog_height_m", &CarSettings::cogHeightM, 0.3f, 1.2f},
    {"body_length_m", &CarSettings::bodyLengthM, 2.5f, 6.0f},
    {"body_width_m", &CarSettings::bodyWidthM, 1.3f, 2.5f},
    {"body_ground_clearance_m", &CarSettings::bodyGroundClearanceM, 0.05f, 0.4f},
    {"wheel_radius_m", &CarSettings::wheelRadiusM, 0.2f, 0.5f},
    {"suspension_rest_m", &CarSettings::suspensionRestM, 0.2f, 0.8f},
    {"suspension_travel_m", &CarSettings::suspensionTravelM, 0.05f, 0.5f},
    {"spring_hz", &CarSettings::springHz, 0.8f, 3.0f},
    {"damper_ratio_compression", &CarSettings::damperRatioCompression, 0.1f, 1.5f},
    {"damper_ratio_rebound", &CarSettings::damperRatioRebound, 0.1f, 1.5f},
    {"roll_influence", &CarSettings::rollInfluence, 0.0f, 1.0f},
    {"max_suspension_force_n", &CarSettings::maxSuspensionForceN, 5000, 200000},
    {"steer_lock_deg", &CarSettings::steerLockRad, 10, 50, kDeg},
    {"steer_rate_per_s", &CarSettings::steerRatePerS, 0.5f, 20},
    {"idle_rpm", &CarSettings::idleRpm, 400, 1500},
    {"launch_rpm", &CarSettings::launchRpm, 800, 5000},
    {"redline_rpm", &CarSettings::redlineRpm, 3000, 12000},
    {"reverse_ratio", &CarSettings::reverseRatio, 1, 6},
    {"final_drive", &CarSettings::finalDrive, 1.5f, 7},
    {"drivetrain_efficiency", &CarSettings::drivetrainEfficiency, 0.5f, 1.0f},
    {"engine_inertia_kg_m2", &CarSettings::engineInertiaKgM2, 0.01f, 2.0f},
    {"wheel_inertia_kg_m2", &CarSettings::wheelInertiaKgM2, 0.1f, 5.0f},
    {"upshift_rpm_full", &CarSettings::upshiftRpmFull, 1500, 12000},
    {"upshift_rpm_light", &CarSettings::upshiftRpmLight, 1000, 12000},
    {"downshift_rpm_full", &CarSettings::downshiftRpmFull, 800, 12000},
    {"downshift_rpm_light", &CarSettings::downshiftRpmLight, 600, 12000},
    {"min_shift_interval_s", &CarSettings::minShiftIntervalS, 0, 5},
    {"shift_time_s", &CarSettings::shiftTimeS, 0, 2},
    {"engine_brake_nm", &CarSettings::engineBrakeNm, 0, 200},
    {"reverse_speed_cap_kmh", &CarSettings::reverseSpeedCapMps, 2, 60, 1.0f / 3.6f},
    {"max_brake_force_n", &CarSettings::maxBrakeForceN, 1000, 60000},
    {"brake_front_fraction", &CarSettings::brakeFrontFraction, 0.3f, 0.9f},
    {"abs_slip_margin", &CarSettings::absSlipMargin, 0.5f, 1.0f},
    {"drag_coefficient", &CarSettings::dragCoefficient, 0.1f, 1.5f},
    {"frontal_area_m2", &CarSettings::frontalAreaM2, 1.0f, 6.0f},
    {"air_density", &CarSettings::airDensity, 0.5f, 1.5f},
};

std::string fmt(double v) {
    std::ostringstream o;
    o << v;
    return o.str();
}

}  // namespace

std::vector<std::string> carSettingsKeys() {
    std::vector<std::string> keys;
    for (const auto& f : kScalars) keys.emplace_back(f.key);
    keys.emplace_back("torque_curve");
    keys.emplace_back("gear_ratios");
    return keys;
}

std::expected<CarSettings, std::string> loadCarSettings(const std::filesystem::path& file) {
    const auto text = readTextFile(file, "cannot open the car file");
    if (!text) return std::unexpected(text.error());
    return parseCarSettings(*text, file.string());
}

std::expected<CarSettings, std::string> parseCarSettings(std::string_view text, std::string_view source,
                                                         const CarSettings& base) {
    using nlohmann::json;
    const std::string src(source);
    auto fail = [&](const std::string& why) { return std::unexpected(src + ": " + why); };
    auto parsed = parseJson(text, src);
    if (!parsed) return std::unexpected(parsed.error());
    const json& j = *parsed;
    if (!j.is_object()) return fail("expected a JSON object of car settings");
    CarSettings s = base;
    for (auto it = j.begin(); it != j.end(); ++it) {
        const std::string& key = it.key();
        const json& v = it.value();
        bool known = false;
        for (const auto& f : kScalars) {
            if (key != f.key) continue;
            known = true;
            if (!v.is_number()) return fail("field '" + key + "': expected a number");
            const double x = v.get<double>();
            if (!std::isfinite(x) || x < f.lo || x > f.hi)
                return fail("field '" + key + "': expected " + fmt(f.lo) + ".." + fmt(f.hi) + ", got " + fmt(x));
            s.*f.member = static_cast<float>(x) * f.toSi;
        }
        if (key == "torque_curve") {
            known = true;
            if (!v.is_array() || v.size() < 2) return fail("field 'torque_curve': expected at least 2 [rpm, N m] pairs");
            s.torqueCurve.clear();
            for (std::size_t i = 0; i < v.size(); ++i) {
                const json& p = v[i];
                const std::string at = "field 'torque_curve[" + std::to_string(i) + "]': ";
                if (!p.is_array() || p.size() != 2 || !p[0].is_number() || !p[1].is_number())
                    return fail(at + "expected [rpm, N m]");
                const double rpm = p[0].get<double>(), nm = p[1].get<double>();
                if (!(rpm > (i ? s.torqueCurve.back().rpm : 0.0f)) || rpm > 15000 || !(nm >= 0 && nm <= 2000))
                    return fail(at + "expected increasing rpm up to 15000 and 0..2000 N m");
                s.torqueCurve.push_back({static_cast<float>(rpm), static_cast<float>(nm)});
            }
        } else if (key == "gear_ratios") {
            known = true;
            if (!v.is_array() || v.empty() || v.size() > 10) return fail("field 'gear_ratios': expected 1..10 ratios");
            s.gearRatios.clear();
            for (std::size_t i = 0; i < v.size(); ++i) {
                if (!v[i].is_number()) return fail("field 'gear_ratios[" + std::to_string(i) + "]': expected a number");
                const double r = v[i].get<double>();
                if (!(r > 0.3 && r < 8.0) || (i && r >= s.gearRatios.back()))
                    return fail("field 'gear_ratios[" + std::to_string(i) + "]': expected decreasing ratios in 0.3..8");
                s.gearRatios.push_back(static_cast<float>(r));
            }
        }
        if (!known) return fail("unknown field " + quotedKey(key) + " (see carSettingsKeys() in game/sim/CarSettingsFile.h)");
    }
    if (s.cogHeightM <= s.bodyGroundClearanceM + 0.1f)
        return fail("field 'cog_height_m': expected at least 0.1 m above body_ground_clearance_m");
    return s;
}

}  // namespace hd
