#include "render/GltfWriter.h"

#include <cstring>

#include <tiny_gltf.h>

namespace hd {

namespace {

int appendView(tinygltf::Model& m, const void* data, std::size_t bytes, int target) {
    auto& buf = m.buffers[0].data;
    while (buf.size() % 4) buf.push_back(0);  // glTF requires 4-byte aligned accessors
    tinygltf::BufferView v;
    v.buffer = 0;
    v.byteOffset = buf.size();
    v.byteLength = bytes;
    v.target = target;
    const auto* p = static_cast<const std::uint8_t*>(data);
    buf.insert(buf.end(), p, p + bytes);
    m.bufferViews.push_back(v);
    return static_cast<int>(m.bufferViews.size() - 1);
}

template <typename T>
int appendAccessor(tinygltf::Model& m, const std::vector<T>& values, int type, int componentType, int target) {
    tinygltf::Accessor a;
    a.bufferView = appendView(m, values.data(), values.size() * sizeof(T), target);
    a.count = values.size();
    a.type = type;
    a.componentType = componentType;
    m.accessors.push_back(a);
    return static_cast<int>(m.accessors.size() - 1);
}

}  // namespace

std::expected<void, std::string> writeGltf(const ModelData& model, const std::filesystem::path& path) {
    tinygltf::Model m;
    m.asset.version = "2.0";
    m.asset.generator = "HandDrive tools/assets";
    m.buffers.resize(1);

    for (const auto& im : model.images) {
        tinygltf::Image t;
        t.name = im.name;
        t.width = im.width;
        t.height = im.height;
        t.component = 4;
        t.bits = 8;
        t.pixel_type = TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE;
        t.mimeType = "image/png";
        t.image = im.rgba;
        m.images.push_back(std::move(t));
        tinygltf::Texture tex;
        tex.source = static_cast<int>(m.images.size() - 1);
        tex.sampler = 0;
        m.textures.push_back(tex);
    }
    if (!model.images.empty()) {
        tinygltf::Sampler s;
        s.magFilter = TINYGLTF_TEXTURE_FILTER_LINEAR;
        s.minFilter = TINYGLTF_TEXTURE_FILTER_LINEAR_MIPMAP_LINEAR;
        s.wrapS = s.wrapT = TINYGLTF_TEXTURE_WRAP_REPEAT;
        m.samplers.push_back(s);
    }
    for (const auto& mat : model.materials) {
        tinygltf::Material t;
        t.name = mat.name;
        t.pbrMetallicRoughness.baseColorFactor = {mat.baseColor.r, mat.baseColor.g, mat.baseColor.b, mat.baseColor.a};
        t.pbrMetallicRoughness.metallicFactor = mat.metallic;
        t.pbrMetallicRoughness.roughnessFactor = mat.roughness;
        if (mat.baseColorTexture >= 0) t.pbrMetallicRoughness.baseColorTexture.index = mat.baseColorTexture;
        t.emissiveFactor = {mat.emissive.r, mat.emissive.g, mat.emissive.b};
        if (mat.blend) t.alphaMode = "BLEND";
        m.materials.push_back(std::move(t));
    }
    for (const auto& mesh : model.meshes) {
        tinygltf::Mesh t;
        t.name = mesh.name;
        for (const auto& p : mesh.primitives) {
            if (p.positions.empty()) continue;
            tinygltf::Primitive tp;
            tp.mode = TINYGLTF_MODE_TRIANGLES;
            tp.material = p.material;
            const int pos = appendAccessor(m, p.positions, TINYGLTF_TYPE_VEC3, TINYGLTF_COMPONENT_TYPE_FLOAT, TINYGLTF_TARGET_ARRAY_BUFFER);
            glm::vec3 lo = p.positions[0], hi = p.positions[0];
            for (const auto& v : p.positions) {
                lo = glm::min(lo, v);
                hi = glm::max(hi, v);
            }
            m.accessors[static_cast<std::size_t>(pos)].minValues = {lo.x, lo.y, lo.z};
            m.accessors[static_cast<std::size_t>(pos)].maxValues = {hi.x, hi.y, hi.z};
            tp.attributes["POSITION"] = pos;
            tp.attributes["NORMAL"] = appendAccessor(m, p.normals, TINYGLTF_TYPE_VEC3, TINYGLTF_COMPONENT_TYPE_FLOAT, TINYGLTF_TARGET_ARRAY_BUFFER);
            if (!p.uvs.empty())
                tp.attributes["TEXCOORD_0"] = appendAccessor(m, p.uvs, TINYGLTF_TYPE_VEC2, TINYGLTF_COMPONENT_TYPE_FLOAT, TINYGLTF_TARGET_ARRAY_BUFFER);
            if (p.positions.size() < 65536) {
                std::vector<std::uint16_t> idx(p.indices.begin(), p.indices.end());
                tp.indices = appendAccessor(m, idx, TINYGLTF_TYPE_SCALAR, TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT, TINYGLTF_TARGET_ELEMENT_ARRAY_BUFFER);
            } else {
                tp.indices = appendAccessor(m, p.indices, TINYGLTF_TYPE_SCALAR, TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT, TINYGLTF_TARGET_ELEMENT_ARRAY_BUFFER);
            }
            t.primitives.push_back(std::move(tp));
        }
        m.meshes.push_back(std::move(t));
    }
    for (const auto& n : model.nodes) {
        tinygltf::Node t;
        t.name = n.name;
        t.mesh = n.mesh;
        t.children = n.children;
        if (n.translation != glm::vec3(0.0f)) t.translation = {n.translation.x, n.translation.y, n.translation.z};
        if (n.rotation != glm::quat(1, 0, 0, 0)) t.rotation = {n.rotation.x, n.rotation.y, n.rotation.z, n.rotation.w};
        if (n.scale != glm::vec3(1.0f)) t.scale = {n.scale.x, n.scale.y, n.scale.z};
        m.nodes.push_back(std::move(t));
    }
    tinygltf::Scene scene;
    scene.nodes = model.roots;
    m.scenes.push_back(scene);
    m.defaultScene = 0;

    const bool binary = path.extension() != ".gltf";
    tinygltf::TinyGLTF ctx;
    bool ok = false;
    try {
        ok = ctx.WriteGltfSceneToFile(&m, path.string(), /*embedImages=*/true, /*embedBuffers=*/true,
                                      /*prettyPrint=*/!binary, binary);
    } catch (const std::exception& e) {
        return std::unexpected(path.string() + ": " + e.what());
    }
    if (!ok) return std::unexpected(path.string() + ": could not be written");
    return {};
}

}  // namespace hd
