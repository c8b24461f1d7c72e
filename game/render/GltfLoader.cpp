#include "render/GltfLoader.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <limits>
#include <set>

#include <glm/gtc/type_ptr.hpp>
#include <glm/gtx/matrix_decompose.hpp>

#include <tiny_gltf.h>

#include "common/Printable.h"

namespace hd {

namespace {

// ---------------------------------------------------------------------------------------------
// Accessor reading with explicit bounds checks. tinygltf 2.7 does not check that an accessor fits
// inside its buffer view, so a malicious or truncated file would read out of bounds without these.
// ---------------------------------------------------------------------------------------------
struct AccessorView {
    const std::uint8_t* data = nullptr;
    std::size_t count = 0;
    std::size_t stride = 0;
    int componentType = 0;
    int components = 0;
    bool normalized = false;
};

std::expected<AccessorView, std::string> viewAccessor(const tinygltf::Model& m, int index, const char* what) {
    const std::string where = std::string(what) + " accessor " + std::to_string(index);
    if (index < 0 || index >= static_cast<int>(m.accessors.size()))
        return std::unexpected(where + " does not exist (file has " + std::to_string(m.accessors.size()) + ")");
    const auto& a = m.accessors[static_cast<std::size_t>(index)];
    if (a.sparse.isSparse) return std::unexpected(where + " is sparse, which is not supported");
    if (a.bufferView < 0 || a.bufferView >= static_cast<int>(m.bufferViews.size()))
        return std::unexpected(where + " has no valid bufferView");
    const auto& bv = m.bufferViews[static_cast<std::size_t>(a.bufferView)];
    if (bv.buffer < 0 || bv.buffer >= static_cast<int>(m.buffers.size()))
        return std::unexpected(where + ": bufferView " + std::to_string(a.bufferView) + " names a missing buffer");
    const auto& buf = m.buffers[static_cast<std::size_t>(bv.buffer)];
    const int comps = tinygltf::GetNumComponentsInType(static_cast<std::uint32_t>(a.type));
    const int compSize = tinygltf::GetComponentSizeInBytes(static_cast<std::uint32_t>(a.componentType));
    if (comps <= 0 || compSize <= 0) return std::unexpected(where + " has an unknown type or component type");
    const std::size_t elem = static_cast<std::size_t>(comps) * static_cast<std::size_t>(compSize);
    const std::size_t stride = bv.byteStride ? bv.byteStride : elem;
    if (bv.byteOffset + bv.byteLength > buf.data.size())
        return std::unexpected(where + ": bufferView " + std::to_string(a.bufferView) + " (offset " +
                               std::to_string(bv.byteOffset) + ", length " + std::to_string(bv.byteLength) +
                               ") is out of bounds of buffer " + std::to_string(bv.buffer) + " (" +
                               std::to_string(buf.data.size()) + " bytes)");
    if (a.count > 0 && a.byteOffset + stride * (a.count - 1) + elem > bv.byteLength)
        return std::unexpected(where + " (" + std::to_string(a.count) + " elements at offset " +
                               std::to_string(a.byteOffset) + ") is out of bounds of bufferView " +
                               std::to_string(a.bufferView) + " (" + std::to_string(bv.byteLength) + " bytes)");
    AccessorView v;
    v.data = buf.data.data() + bv.byteOffset + a.byteOffset;
    v.count = a.count;
    v.stride = stride;
    v.componentType = a.componentType;
    v.components = comps;
    v.normalized = a.normalized;
    return v;
}

float readComponent(const std::uint8_t* p, int type, bool normalized) {
    switch (type) {
        case TINYGLTF_COMPONENT_TYPE_FLOAT: {
            float f;
            std::memcpy(&f, p, 4);
            return f;
        }
        case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE: return normalized ? p[0] / 255.0f : p[0];
        case TINYGLTF_COMPONENT_TYPE_BYTE: {
            const auto s = static_cast<std::int8_t>(p[0]);
            return normalized ? std::max(s / 127.0f, -1.0f) : s;
        }
        case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT: {
            std::uint16_t u;
            std::memcpy(&u, p, 2);
            return normalized ? u / 65535.0f : u;
        }
        case TINYGLTF_COMPONENT_TYPE_SHORT: {
            std::int16_t s;
            std::memcpy(&s, p, 2);
            return normalized ? std::max(s / 32767.0f, -1.0f) : s;
        }
        default: return 0.0f;
    }
}

template <int N>
std::expected<std::vector<glm::vec<N, float>>, std::string> readVec(const tinygltf::Model& m, int index, const char* what) {
    auto v = viewAccessor(m, index, what);
    if (!v) return std::unexpected(v.error());
    if (v->components != N)
        return std::unexpected(std::string(what) + " accessor " + std::to_string(index) + " has " +
                               std::to_string(v->components) + " components, expected " + std::to_string(N));
    if (v->componentType == TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT || v->componentType == TINYGLTF_COMPONENT_TYPE_DOUBLE)
        return std::unexpected(std::string(what) + " accessor " + std::to_string(index) + " has an unsupported component type");
    const int cs = tinygltf::GetComponentSizeInBytes(static_cast<std::uint32_t>(v->componentType));
    std::vector<glm::vec<N, float>> out(v->count);
    for (std::size_t i = 0; i < v->count; ++i) {
        const std::uint8_t* p = v->data + i * v->stride;
        for (int c = 0; c < N; ++c) {
            const float f = readComponent(p + c * cs, v->componentType, v->normalized);
            if (!std::isfinite(f))
                return std::unexpected(std::string(what) + " accessor " + std::to_string(index) + " contains NaN or inf");
            out[i][c] = f;
        }
    }
    return out;
}

std::expected<std::vector<std::uint32_t>, std::string> readIndices(const tinygltf::Model& m, int index) {
    auto v = viewAccessor(m, index, "index");
    if (!v) return std::unexpected(v.error());
    if (v->components != 1) return std::unexpected("index accessor " + std::to_string(index) + " is not SCALAR");
    std::vector<std::uint32_t> out(v->count);
    for (std::size_t i = 0; i < v->count; ++i) {
        const std::uint8_t* p = v->data + i * v->stride;
        switch (v->componentType) {
            case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE: out[i] = p[0]; break;
            case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT: {
                std::uint16_t u;
                std::memcpy(&u, p, 2);
                out[i] = u;
                break;
            }
            case TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT: std::memcpy(&out[i], p, 4); break;
            default: return std::unexpected("index accessor " + std::to_string(index) + " has a non-unsigned component type");
        }
    }
    return out;
}

void computeNormals(MeshPrimitive& p) {
    p.normals.assign(p.positions.size(), glm::vec3(0.0f));
    for (std::size_t i = 0; i + 2 < p.indices.size(); i += 3) {
        const auto a = p.indices[i], b = p.indices[i + 1], c = p.indices[i + 2];
        const glm::vec3 n = glm::cross(p.positions[b] - p.positions[a], p.positions[c] - p.positions[a]);
        p.normals[a] += n;
        p.normals[b] += n;
        p.normals[c] += n;
    }
    for (auto& n : p.normals) {
        const float l = glm::length(n);
        n = l > 0.0f ? n / l : glm::vec3(0, 1, 0);
    }
}

// tinygltf joins its messages with "\n"; the first one is the cause. It may quote a URI or name
// from the file, which may hold any byte ("\r" included), so it is made printable too.
std::string firstLine(std::string s) {
    while (!s.empty() && (s.back() == '\n' || s.back() == '\r' || s.back() == ' ')) s.pop_back();
    const auto nl = s.find('\n');
    if (nl != std::string::npos) s = s.substr(0, nl);
    return printable(s);
}

// ---------------------------------------------------------------------------------------------
// Conversion of each glTF section
// ---------------------------------------------------------------------------------------------
std::expected<void, std::string> convertImages(const tinygltf::Model& m, ModelData& out, const GltfLoadOptions& opt) {
    for (std::size_t i = 0; i < m.images.size(); ++i) {
        const auto& im = m.images[i];
        ImageData d;
        d.name = im.name.empty() ? im.uri : im.name;
        if (im.image.empty() || im.width <= 0 || im.height <= 0 || im.bits != 8 || im.component < 1 || im.component > 4) {
            const std::string what = "texture image " + std::to_string(i) + " ('" + (im.uri.empty() ? im.name : im.uri) +
                                     "') could not be loaded";
            if (opt.missingTextureIsError) return std::unexpected(what);
            out.warnings.push_back(what + "; using the base colour only");
            out.images.push_back(std::move(d));  // keeps indices aligned; empty = not usable
            continue;
        }
        const std::size_t px = static_cast<std::size_t>(im.width) * static_cast<std::size_t>(im.height);
        if (im.image.size() < px * static_cast<std::size_t>(im.component))
            return std::unexpected("texture image " + std::to_string(i) + " has fewer bytes than its size says");
        d.width = im.width;
        d.height = im.height;
        d.rgba.resize(px * 4);
        for (std::size_t p = 0; p < px; ++p) {
            const std::uint8_t* s = &im.image[p * static_cast<std::size_t>(im.component)];
            std::uint8_t* t = &d.rgba[p * 4];
            switch (im.component) {
                case 1: t[0] = t[1] = t[2] = s[0]; t[3] = 255; break;
                case 2: t[0] = t[1] = t[2] = s[0]; t[3] = s[1]; break;
                case 3: t[0] = s[0]; t[1] = s[1]; t[2] = s[2]; t[3] = 255; break;
                default: std::memcpy(t, s, 4); break;
            }
        }
        out.images.push_back(std::move(d));
    }
    return {};
}

std::expected<void, std::string> convertMaterials(const tinygltf::Model& m, ModelData& out) {
    for (std::size_t i = 0; i < m.materials.size(); ++i) {
        const auto& mat = m.materials[i];
        Material d;
        d.name = mat.name;
        const auto& pbr = mat.pbrMetallicRoughness;
        for (int c = 0; c < 4 && c < static_cast<int>(pbr.baseColorFactor.size()); ++c)
            d.baseColor[c] = static_cast<float>(pbr.baseColorFactor[static_cast<std::size_t>(c)]);
        for (int c = 0; c < 3 && c < static_cast<int>(mat.emissiveFactor.size()); ++c)
            d.emissive[c] = static_cast<float>(mat.emissiveFactor[static_cast<std::size_t>(c)]);
        d.metallic = static_cast<float>(pbr.metallicFactor);
        d.roughness = static_cast<float>(pbr.roughnessFactor);
        d.blend = mat.alphaMode == "BLEND";
        if (pbr.baseColorTexture.index >= 0) {
            const int t = pbr.baseColorTexture.index;
            if (t >= static_cast<int>(m.textures.size()))
                return std::unexpected("material " + std::to_string(i) + " names texture " + std::to_string(t) + ", which does not exist");
            const int src = m.textures[static_cast<std::size_t>(t)].source;
            if (src < 0 || src >= static_cast<int>(out.images.size()))
                return std::unexpected("texture " + std::to_string(t) + " names image " + std::to_string(src) + ", which does not exist");
            if (!out.images[static_cast<std::size_t>(src)].rgba.empty()) d.baseColorTexture = src;
            if (pbr.baseColorTexture.texCoord != 0)
                out.warnings.push_back("material '" + mat.name + "' uses TEXCOORD_" +
                                       std::to_string(pbr.baseColorTexture.texCoord) + "; using TEXCOORD_0");
        }
        if (mat.normalTexture.index >= 0)
            out.warnings.push_back("material '" + mat.name + "': normal map skipped (not supported)");
        out.materials.push_back(std::move(d));
    }
    return {};
}

std::expected<void, std::string> convertMeshes(const tinygltf::Model& m, ModelData& out) {
    for (std::size_t mi = 0; mi < m.meshes.size(); ++mi) {
        const auto& mesh = m.meshes[mi];
        Mesh d;
        d.name = mesh.name;
        for (std::size_t pi = 0; pi < mesh.primitives.size(); ++pi) {
            const auto& prim = mesh.primitives[pi];
            const std::string where = "mesh " + std::to_string(mi) + " ('" + mesh.name + "') primitive " + std::to_string(pi);
            if (prim.mode != TINYGLTF_MODE_TRIANGLES && prim.mode != -1) {
                out.warnings.push_back(where + ": mode " + std::to_string(prim.mode) + " skipped (only triangles are drawn)");
                continue;
            }
            const auto pos = prim.attributes.find("POSITION");
            if (pos == prim.attributes.end()) return std::unexpected(where + " has no POSITION attribute");
            MeshPrimitive p;
            auto positions = readVec<3>(m, pos->second, "POSITION");
            if (!positions) return std::unexpected(where + ": " + positions.error());
            p.positions = std::move(*positions);
            if (prim.indices >= 0) {
                auto idx = readIndices(m, prim.indices);
                if (!idx) return std::unexpected(where + ": " + idx.error());
                p.indices = std::move(*idx);
            } else {
                p.indices.resize(p.positions.size());
                for (std::size_t i = 0; i < p.indices.size(); ++i) p.indices[i] = static_cast<std::uint32_t>(i);
            }
            if (p.indices.size() % 3 != 0) return std::unexpected(where + ": index count is not a multiple of 3");
            for (auto i : p.indices)
                if (i >= p.positions.size())
                    return std::unexpected(where + ": index " + std::to_string(i) + " is out of range (" +
                                           std::to_string(p.positions.size()) + " vertices)");
            if (auto n = prim.attributes.find("NORMAL"); n != prim.attributes.end()) {
                auto normals = readVec<3>(m, n->second, "NORMAL");
                if (!normals) return std::unexpected(where + ": " + normals.error());
                if (normals->size() != p.positions.size()) return std::unexpected(where + ": NORMAL count differs from POSITION count");
                p.normals = std::move(*normals);
            } else {
                computeNormals(p);
            }
            if (auto t = prim.attributes.find("TEXCOORD_0"); t != prim.attributes.end()) {
                auto uvs = readVec<2>(m, t->second, "TEXCOORD_0");
                if (!uvs) return std::unexpected(where + ": " + uvs.error());
                if (uvs->size() != p.positions.size()) return std::unexpected(where + ": TEXCOORD_0 count differs from POSITION count");
                p.uvs = std::move(*uvs);
            } else {
                p.uvs.assign(p.positions.size(), glm::vec2(0.0f));
            }
            if (prim.material >= static_cast<int>(out.materials.size()))
                return std::unexpected(where + " names material " + std::to_string(prim.material) + ", which does not exist");
            p.material = prim.material;
            d.primitives.push_back(std::move(p));
        }
        out.meshes.push_back(std::move(d));
    }
    return {};
}

std::expected<void, std::string> convertNodes(const tinygltf::Model& m, ModelData& out) {
    const int n = static_cast<int>(m.nodes.size());
    out.nodes.resize(m.nodes.size());
    for (int i = 0; i < n; ++i) {
        const auto& src = m.nodes[static_cast<std::size_t>(i)];
        Node& d = out.nodes[static_cast<std::size_t>(i)];
        d.name = src.name;
        if (src.mesh >= static_cast<int>(out.meshes.size()))
            return std::unexpected("node " + std::to_string(i) + " names mesh " + std::to_string(src.mesh) + ", which does not exist");
        d.mesh = src.mesh;
        // The transform is stored as floats: a 1e300 or NaN there would put the node at infinity.
        for (const std::vector<double>* v : {&src.matrix, &src.translation, &src.rotation, &src.scale})
            for (double x : *v)
                if (!(std::abs(x) <= static_cast<double>(std::numeric_limits<float>::max())))
                    return std::unexpected("node " + std::to_string(i) + " ('" + src.name +
                                           "') has a transform that is not finite as a float");
        if (src.matrix.size() == 16) {
            glm::dmat4 dm = glm::make_mat4(src.matrix.data());
            glm::vec3 skew;
            glm::vec4 persp;
            if (!glm::decompose(glm::mat4(dm), d.scale, d.rotation, d.translation, skew, persp))
                return std::unexpected("node " + std::to_string(i) + " has a matrix that cannot be decomposed");
        } else {
            if (src.translation.size() == 3) d.translation = glm::vec3(glm::make_vec3(src.translation.data()));
            if (src.rotation.size() == 4)
                d.rotation = glm::quat(static_cast<float>(src.rotation[3]), static_cast<float>(src.rotation[0]),
                                       static_cast<float>(src.rotation[1]), static_cast<float>(src.rotation[2]));
            if (src.scale.size() == 3) d.scale = glm::vec3(glm::make_vec3(src.scale.data()));
        }
        for (int c : src.children) {
            if (c < 0 || c >= n) return std::unexpected("node " + std::to_string(i) + " has child " + std::to_string(c) + ", which does not exist");
            auto& child = out.nodes[static_cast<std::size_t>(c)];
            if (child.parent >= 0 || c == i)
                return std::unexpected("node " + std::to_string(c) + " has more than one parent (the hierarchy must be a tree)");
            child.parent = i;
            d.children.push_back(c);
        }
    }
    // A parent chain that loops never reaches a root: detect it.
    for (int i = 0; i < n; ++i) {
        int p = i;
        for (int steps = 0; p >= 0; ++steps) {
            if (steps > n) return std::unexpected("node " + std::to_string(i) + " is part of a parent cycle");
            p = out.nodes[static_cast<std::size_t>(p)].parent;
        }
    }
    const int sceneIndex = m.defaultScene >= 0 ? m.defaultScene : 0;
    if (sceneIndex < static_cast<int>(m.scenes.size())) {
        for (int r : m.scenes[static_cast<std::size_t>(sceneIndex)].nodes) {
            if (r < 0 || r >= n) return std::unexpected("scene names node " + std::to_string(r) + ", which does not exist");
            if (out.nodes[static_cast<std::size_t>(r)].parent < 0) out.roots.push_back(r);
        }
    } else {
        for (int i = 0; i < n; ++i)
            if (out.nodes[static_cast<std::size_t>(i)].parent < 0) out.roots.push_back(i);
    }
    return {};
}

bool isBinary(std::string_view bytes) { return bytes.size() >= 4 && std::memcmp(bytes.data(), "glTF", 4) == 0; }

bool isBinaryFile(const std::filesystem::path& path) {
    std::ifstream f(path, std::ios::binary);
    char magic[4] = {};
    f.read(magic, 4);
    return f.gcount() == 4 && isBinary(std::string_view(magic, 4));
}

// In-memory loads have no directory: a file's external buffers and images are reported missing
// rather than looked up relative to wherever the process happens to run.
bool noFileExists(const std::string&, void*) { return false; }
std::string keepPath(const std::string& path, void*) { return path; }
bool noFileRead(std::vector<unsigned char>*, std::string* err, const std::string& path, void*) {
    if (err) *err += "external file '" + path + "' is not read when loading from memory\n";
    return false;
}
bool noFileWrite(std::string*, const std::string&, const std::vector<unsigned char>&, void*) { return false; }

// HandDrive's own checks of what tinygltf loaded (extensions, accessors, indices, node links), the
// same for a file and for bytes in memory.
std::expected<ModelData, std::string> convertModel(const tinygltf::Model& model, const std::string& file,
                                                   const GltfLoadOptions& options) {
    // Extensions we understand enough to draw correctly; anything else that is *required* fails.
    static const std::set<std::string> kSupported = {"KHR_materials_emissive_strength"};
    ModelData out;
    for (const auto& ext : model.extensionsRequired)
        if (!kSupported.count(ext)) return std::unexpected(printable(file + ": requires unsupported extension " + ext));
    for (const auto& ext : model.extensionsUsed)
        if (!kSupported.count(ext)) out.warnings.push_back("optional extension " + ext + " is ignored");

    auto fail = [&](const std::string& e) { return std::unexpected(printable(file + ": " + e)); };
    if (auto r = convertImages(model, out, options); !r) return fail(r.error());
    if (auto r = convertMaterials(model, out); !r) return fail(r.error());
    if (auto r = convertMeshes(model, out); !r) return fail(r.error());
    if (auto r = convertNodes(model, out); !r) return fail(r.error());
    for (auto& w : out.warnings) w = printable(file + ": " + w);
    return out;
}

std::expected<ModelData, std::string> finishLoad(bool ok, const std::string& err, const std::string& warn,
                                                 const tinygltf::Model& model, const std::string& file,
                                                 const GltfLoadOptions& options) {
    if (!ok) {
        std::string reason = firstLine(err.empty() ? warn : err);
        if (reason.empty()) reason = "not a valid glTF 2.0 file";
        return std::unexpected(file + ": " + reason);
    }
    return convertModel(model, file, options);
}

}  // namespace

std::expected<ModelData, std::string> loadGltf(const std::filesystem::path& path, const GltfLoadOptions& options) {
    const std::string file = path.string();
    std::error_code ec;
    if (!std::filesystem::is_regular_file(path, ec)) return std::unexpected(file + ": no such file");
    try {
        tinygltf::Model model;
        tinygltf::TinyGLTF ctx;
        std::string err, warn;
        const bool ok = isBinaryFile(path) ? ctx.LoadBinaryFromFile(&model, &err, &warn, file)
                                           : ctx.LoadASCIIFromFile(&model, &err, &warn, file);
        return finishLoad(ok, err, warn, model, file, options);
    } catch (const std::exception& e) {
        return std::unexpected(file + ": " + firstLine(e.what()));
    }
}

std::expected<ModelData, std::string> loadGltfFromMemory(std::string_view bytes, const std::string& source,
                                                         const GltfLoadOptions& options) {
    if (bytes.size() > std::numeric_limits<unsigned int>::max())
        return std::unexpected(source + ": larger than 4 GiB (expected a glTF file tinygltf can index)");
    try {
        tinygltf::Model model;
        tinygltf::TinyGLTF ctx;
        ctx.SetFsCallbacks({&noFileExists, &keepPath, &noFileRead, &noFileWrite, nullptr});
        std::string err, warn;
        const auto n = static_cast<unsigned int>(bytes.size());
        const bool ok = isBinary(bytes)
                            ? ctx.LoadBinaryFromMemory(&model, &err, &warn, reinterpret_cast<const unsigned char*>(bytes.data()), n, "")
                            : ctx.LoadASCIIFromString(&model, &err, &warn, bytes.data(), n, "");
        return finishLoad(ok, err, warn, model, source, options);
    } catch (const std::exception& e) {
        return std::unexpected(source + ": " + firstLine(e.what()));
    }
}

}  // namespace hd
