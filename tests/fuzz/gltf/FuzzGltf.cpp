// Fuzz target: loadGltfFromMemory (.gltf text and .glb): tinygltf's parser and image decoding, then
// HandDrive's own checks of what it loaded (accessor bounds, indices, node links), then what the
// renderer and CarPoser do with an accepted model (node lookup by name, world matrices, bounds).
#include <cstddef>
#include <cstdint>
#include <string_view>

#include "render/GltfLoader.h"
#include "tests/fuzz/FuzzCheck.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    using namespace hd;
    const std::string_view bytes(reinterpret_cast<const char*>(data), size);
    auto m = loadGltfFromMemory(bytes, fuzz::kSource);
    if (!m) {
        fuzz::checkOneLineError(m.error());
        return 0;
    }
    for (const auto& w : m->warnings) fuzz::checkOneLineError(w);
    for (std::size_t i = 0; i < m->nodes.size(); ++i) {
        fuzz::check(m->findNode(m->nodes[i].name) >= 0, "every node is found by its name");
        (void)m->worldMatrix(static_cast<int>(i));
    }
    for (const char* name : {"wheel_fl", "wheel_fr", "wheel_rl", "wheel_rr", "steering_wheel"}) (void)m->findNode(name);
    glm::vec3 lo, hi;
    (void)m->bounds(lo, hi);
    (void)m->triangleCount();
    return 0;
}
