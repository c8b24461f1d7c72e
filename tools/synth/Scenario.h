#pragma once
// Scenario: a named, scripted motion of the synthetic driver. A pure function of time (and of
// the seed, for `drive`): the same scenario gives the same pose at the same time, always.

#include <array>
#include <cstdint>
#include <expected>
#include <functional>
#include <string>
#include <vector>

#include <opencv2/core/types.hpp>

#include "tools/synth/BodyModel.h"

namespace hd::synth {

/// Everything that moves, at one instant. Positions in body units (see BodyModel.h).
struct Pose {
    std::array<cv::Point2d, 2> palm{};          ///< palm centres, [kRight], [kLeft]
    std::array<double, 2> openness{1.0, 1.0};   ///< 1 = open hand ("paper"), 0 = fist ("stone"); between = changing
    std::array<double, 2> handScale{1.0, 1.0};  ///< extra size of each hand (held nearer the camera), 1 = none
    double headRollDeg = 0.0;                   ///< in-plane head rotation about the neck, degrees, + = counter-clockwise in the image
    double scale = 1.0;                         ///< whole-body depth scale (nearer the camera > 1)
    bool rightArmInFront = true;                ///< draw order of the two arms when they overlap
};

/// What a performing driver is asked to do (Scenario::perform): the wheel angle the right hand
/// holds and where the left hand is, in the body's own terms.
struct DriverCommand {
    double wheelAngleDeg = 0.0;   ///< + = turning right (steeringPalm); the right hand grips the rim
    double pedalHandY = 0.73;     ///< left palm height, body units (BodyLayout::pedalY: the zones' centres)
    double rightOpenness = 0.0;   ///< 0 = fist (gripping the wheel), 1 = open
    double leftOpenness = 1.0;
};

class Scenario {
public:
    /// A driver performing commands that come from outside (a drive being driven, an autopilot
    /// through the demo driver): the pose at time t is `commands(t)` on top of the rest pose, with
    /// the same small idle sway as every scenario. `durationS` > 0.
    static Scenario perform(std::function<DriverCommand(double)> commands, double durationS, const BodyLayout& body = {});

    /// Builds a scenario by name (see names()) for a body of the given proportions; the error
    /// names the scenario and lists the valid ones.
    static std::expected<Scenario, std::string> make(const std::string& name, std::uint64_t seed = 1,
                                                     const BodyLayout& body = {});
    /// All scenario names, in a stable order.
    static const std::vector<std::string>& names();

    /// The scenario's name, as given to make().
    const std::string& name() const { return name_; }
    /// Natural length of the scripted motion, seconds (longer clips loop the script).
    double durationS() const { return durationS_; }
    /// The pose at time t, seconds from the start (t beyond durationS() wraps around).
    Pose at(double t) const;
    /// The proportions the poses refer to.
    const BodyLayout& body() const { return body_; }

private:
    Scenario() = default;
    std::string name_;
    double durationS_ = 0.0;
    BodyLayout body_;
    std::function<Pose(double)> script_;
};

}  // namespace hd::synth
