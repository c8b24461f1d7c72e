// generate_track: builds the circuit scene from a track file (the same data the simulation drives on)
// and writes it as glTF 2.0 binary.
//   generate_track assets/tracks/default.json assets/models/track_default.glb

#include <cstdio>

#include "render/GltfWriter.h"
#include "render/TrackMesh.h"

int main(int argc, char** argv) {
    if (argc != 3) {
        std::fprintf(stderr, "usage: generate_track TRACK.json OUT.glb\n");
        return 2;
    }
    auto track = hd::Track::load(argv[1]);
    if (!track) {
        std::fprintf(stderr, "generate_track: %s\n", track.error().c_str());
        return 1;
    }
    const hd::ModelData model = hd::buildTrackModel(*track);
    if (auto r = hd::writeGltf(model, argv[2]); !r) {
        std::fprintf(stderr, "generate_track: %s\n", r.error().c_str());
        return 1;
    }
    std::printf("generate_track: wrote %s (%s, %.0f m, %zu rows, %zu triangles)\n", argv[2], track->name().c_str(),
                track->length(), hd::trackMeshRows(*track, {}).size(), model.triangleCount());
    return 0;
}
