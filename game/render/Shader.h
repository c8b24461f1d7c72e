#pragma once
// Shader: a GLSL program built from `<dir>/<name>.vert` and `<dir>/<name>.frag`, loaded at run time.
// A compile error is reported as "<file>:<line>: <driver message>" (first error), a link error names
// both files. Uniform locations are cached by name.

#include <cstdint>
#include <expected>
#include <filesystem>
#include <string>
#include <string_view>
#include <unordered_map>

#include <glm/mat3x3.hpp>
#include <glm/mat4x4.hpp>

namespace hd {

/// Rewrites a driver's info log ("0:12(5): error: ..." from Mesa, "0(12) : error C0000: ..." from
/// NVIDIA) into "<file>:12: error: ..." lines. Pure; tested without GL.
std::string formatShaderLog(std::string_view file, std::string_view log);

class Shader {
public:
    static std::expected<Shader, std::string> load(const std::filesystem::path& dir, std::string_view name);
    /// Compiles from source text; `vertName`/`fragName` only label error messages.
    static std::expected<Shader, std::string> fromSource(std::string_view vertName, std::string_view vertSrc,
                                                         std::string_view fragName, std::string_view fragSrc);
    Shader() = default;
    Shader(Shader&& o) noexcept { *this = std::move(o); }
    Shader& operator=(Shader&& o) noexcept;
    ~Shader();

    void use() const;
    std::uint32_t id() const { return program_; }
    void set(const char* name, int v);
    void set(const char* name, float v);
    void set(const char* name, const glm::vec3& v);
    void set(const char* name, const glm::vec4& v);
    void set(const char* name, const glm::mat3& v);
    void set(const char* name, const glm::mat4& v);

private:
    int location(const char* name);
    std::uint32_t program_ = 0;
    std::unordered_map<std::string, int> locations_;
};

}  // namespace hd
