#pragma once
// buildTrackModel: the circuit as a glTF scene, generated from the same Track the simulation drives
// on (game/sim/Track.h), so the asphalt you see is the ground under the tyres: asphalt with edge
// lines, red/white kerbs, grass, barriers at the barrier offset, a start/finish gantry with a
// chequered line, cones at the apexes, and trees and buildings beyond the barriers for a sense of speed.

#include <cstdint>

#include "render/ModelData.h"
#include "sim/Track.h"

namespace hd {

struct TrackSceneryOptions {
    std::uint32_t seed = 20261214;   ///< scenery placement (deterministic)
    int trees = 160;                 ///< tried placements; trees too close to the track are dropped
    int buildings = 14;
    float maxStraightStepM = 25.0f;  ///< mesh rows on straights at least this often
    float maxTurnStepRad = 0.025f;   ///< and wherever the heading turned this much since the last row
};

/// Rows of the cross-section mesh: sample indices kept so that the straight-line error stays small.
std::vector<std::size_t> trackMeshRows(const Track& track, const TrackSceneryOptions& options);

ModelData buildTrackModel(const Track& track, const TrackSceneryOptions& options = {});

}  // namespace hd
