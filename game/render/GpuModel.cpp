#include "render/GpuModel.h"

#include <epoxy/gl.h>

namespace hd {

std::expected<std::unique_ptr<GpuModel>, std::string> GpuModel::upload(const ModelData& data) {
    std::unique_ptr<GpuModel> m(new GpuModel());
    m->nodes_ = data.nodes;
    m->roots_ = data.roots;
    m->materials_ = data.materials;
    m->inScene_.assign(data.nodes.size(), 0);
    {
        std::vector<int> stack(data.roots.begin(), data.roots.end());
        while (!stack.empty()) {
            const int n = stack.back();
            stack.pop_back();
            if (n < 0 || n >= static_cast<int>(data.nodes.size()) || m->inScene_[static_cast<std::size_t>(n)]) continue;
            m->inScene_[static_cast<std::size_t>(n)] = 1;
            for (int c : data.nodes[static_cast<std::size_t>(n)].children) stack.push_back(c);
        }
    }
    for (const auto& img : data.images) {
        GLuint tex = 0;
        if (!img.rgba.empty() && img.width > 0 && img.height > 0) {
            glGenTextures(1, &tex);
            glBindTexture(GL_TEXTURE_2D, tex);
            glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
            glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA8, img.width, img.height, 0, GL_RGBA, GL_UNSIGNED_BYTE, img.rgba.data());
            glGenerateMipmap(GL_TEXTURE_2D);
            glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR_MIPMAP_LINEAR);
            glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
            glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_REPEAT);
            glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_REPEAT);
        }
        m->textures_.push_back(tex);
    }
    // Interleaved position, normal, uv: 8 floats per vertex.
    for (const auto& mesh : data.meshes) {
        std::vector<Primitive> prims;
        for (const auto& p : mesh.primitives) {
            const std::size_t n = p.positions.size();
            if (n == 0 || p.indices.empty()) continue;
            if (p.normals.size() != n || p.uvs.size() != n)
                return std::unexpected("mesh '" + mesh.name + "': attribute counts differ; cannot upload");
            std::vector<float> v;
            v.reserve(n * 8);
            for (std::size_t i = 0; i < n; ++i) {
                v.insert(v.end(), {p.positions[i].x, p.positions[i].y, p.positions[i].z, p.normals[i].x, p.normals[i].y,
                                   p.normals[i].z, p.uvs[i].x, p.uvs[i].y});
            }
            Primitive g;
            g.indexCount = static_cast<int>(p.indices.size());
            g.material = p.material;
            glGenVertexArrays(1, &g.vao);
            glBindVertexArray(g.vao);
            glGenBuffers(1, &g.vbo);
            glBindBuffer(GL_ARRAY_BUFFER, g.vbo);
            glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(v.size() * sizeof(float)), v.data(), GL_STATIC_DRAW);
            glGenBuffers(1, &g.ibo);
            glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, g.ibo);
            glBufferData(GL_ELEMENT_ARRAY_BUFFER, static_cast<GLsizeiptr>(p.indices.size() * sizeof(std::uint32_t)),
                         p.indices.data(), GL_STATIC_DRAW);
            const GLsizei stride = 8 * sizeof(float);
            glEnableVertexAttribArray(0);
            glVertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, stride, nullptr);
            glEnableVertexAttribArray(1);
            glVertexAttribPointer(1, 3, GL_FLOAT, GL_FALSE, stride, reinterpret_cast<const void*>(3 * sizeof(float)));
            glEnableVertexAttribArray(2);
            glVertexAttribPointer(2, 2, GL_FLOAT, GL_FALSE, stride, reinterpret_cast<const void*>(6 * sizeof(float)));
            glBindVertexArray(0);
            prims.push_back(g);
        }
        m->meshes_.push_back(std::move(prims));
    }
    if (glGetError() == GL_OUT_OF_MEMORY) return std::unexpected("GPU upload: out of memory");
    return m;
}

GpuModel::~GpuModel() {
    for (auto& mesh : meshes_)
        for (auto& p : mesh) {
            glDeleteVertexArrays(1, &p.vao);
            glDeleteBuffers(1, &p.vbo);
            glDeleteBuffers(1, &p.ibo);
        }
    for (auto t : textures_)
        if (t) glDeleteTextures(1, &t);
}

std::uint32_t GpuModel::texture(int image) const {
    return image >= 0 && image < static_cast<int>(textures_.size()) ? textures_[static_cast<std::size_t>(image)] : 0;
}

int GpuModel::findNode(std::string_view name) const {
    for (std::size_t i = 0; i < nodes_.size(); ++i)
        if (nodes_[i].name == name) return static_cast<int>(i);
    return -1;
}

std::vector<glm::mat4> GpuModel::defaultLocals() const {
    std::vector<glm::mat4> out;
    out.reserve(nodes_.size());
    for (const auto& n : nodes_) out.push_back(n.localMatrix());
    return out;
}

void GpuModel::nodeMatrices(const glm::mat4& root, const std::vector<glm::mat4>* locals, std::vector<glm::mat4>& out) const {
    out.assign(nodes_.size(), glm::mat4(1.0f));
    const bool useLocals = locals && locals->size() == nodes_.size();
    // Depth-first from the roots; the loader guarantees a tree.
    std::vector<std::pair<int, glm::mat4>> stack;
    for (int r : roots_) stack.emplace_back(r, root);
    while (!stack.empty()) {
        auto [n, parent] = stack.back();
        stack.pop_back();
        const auto i = static_cast<std::size_t>(n);
        out[i] = parent * (useLocals ? (*locals)[i] : nodes_[i].localMatrix());
        for (int c : nodes_[i].children) stack.emplace_back(c, out[i]);
    }
}

}  // namespace hd
