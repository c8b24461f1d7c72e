#pragma once
// PedalZones: the left hand's height picks one of the paper's four pedal zones (Fig. 6): raised =
// Forward, then Neutral, Brake, and lowered = Reverse. Heights are in face radii below the face
// centre (BodyFrame.h), so they do not depend on how far the person sits from the camera.
//
// Hysteresis: to leave a zone the hand must pass the border by `hysteresisFaceRadii`, so a hand
// resting on a border does not flicker between two zones.
//
// Depth: inside Forward the throttle grows with how far the hand is raised past the
// Forward|Neutral border (minThrottle at the border, full throttle `forwardFullDepthFaceRadii`
// above it); inside Brake the brake grows from minBrake at the Neutral|Brake border to full at the
// Brake|Reverse border. The simulation gives the zones their meaning (sim/PedalLogic.h).

#include <array>

#include "sim/Controls.h"

namespace hd {

struct PedalZoneSettings {
    /// Borders between the zones, face radii below the face centre, strictly increasing:
    /// Forward|Neutral, Neutral|Brake, Brake|Reverse. Defaults: midway between the heights the
    /// project's synthetic driver holds for each zone, in the tracker's face radii (2.32, 3.79,
    /// 4.74 and 5.51; see SteeringWheel.h for the unit).
    std::array<float, 3> bordersFaceRadii{3.06f, 4.27f, 5.13f};
    float hysteresisFaceRadii = 0.16f;  ///< how far past a border the hand must go to change zone
    float forwardFullDepthFaceRadii = 0.74f;  ///< raise past the border for full throttle (the generator's raised hand)
    float minThrottle = 0.2f;           ///< throttle just inside Forward, 0..1
    float minBrake = 0.3f;              ///< brake just inside Brake, 0..1
};

/// The zone's pedal values: what goes into Controls besides the zone itself.
struct PedalChoice {
    PedalZone zone = PedalZone::Neutral;
    float throttle = 0.0f;  ///< 0..1 (Forward and Reverse)
    float brake = 0.0f;     ///< 0..1 (Brake)
    float depth = 0.0f;     ///< 0..1 depth into Forward or Brake, 0 elsewhere
};

/// Zone of a height with the plain borders (no hysteresis).
PedalZone zoneAt(float heightFaceRadii, const PedalZoneSettings& settings);
/// Pedal values of `zone` for the hand at this height.
PedalChoice pedalsFor(PedalZone zone, float heightFaceRadii, const PedalZoneSettings& settings);
/// The hand height that gives `choice.zone` with `choice.depth` (the centre of Neutral and
/// Reverse): what a driver does to get these pedals. Used by the demo driver.
float heightFor(PedalZone zone, float depth, const PedalZoneSettings& settings);

class PedalZones {
public:
    explicit PedalZones(PedalZoneSettings settings = {}) : settings_(settings) {}

    /// One measurement of the pedal hand's height, face radii below the face centre.
    PedalChoice update(float heightFaceRadii);
    /// The current zone; Neutral before the first measurement.
    PedalZone zone() const { return zone_; }
    /// Forgets the hysteresis state: the next height picks its zone with the plain borders.
    void reset() { primed_ = false; zone_ = PedalZone::Neutral; }
    const PedalZoneSettings& settings() const { return settings_; }

private:
    PedalZoneSettings settings_;
    bool primed_ = false;
    PedalZone zone_ = PedalZone::Neutral;
};

}  // namespace hd
