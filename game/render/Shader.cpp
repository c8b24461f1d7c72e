#include "render/Shader.h"

#include <cctype>
#include <vector>

#include <epoxy/gl.h>
#include <glm/gtc/type_ptr.hpp>

#include "common/TextFile.h"

namespace hd {

std::string formatShaderLog(std::string_view file, std::string_view log) {
    std::string out;
    std::size_t pos = 0;
    while (pos < log.size()) {
        std::size_t end = log.find('\n', pos);
        if (end == std::string_view::npos) end = log.size();
        std::string_view line = log.substr(pos, end - pos);
        pos = end + 1;
        while (!line.empty() && (line.back() == '\r' || line.back() == ' ')) line.remove_suffix(1);
        if (line.empty()) continue;
        // Source-string number, then the line in either "N:L(C)" (Mesa) or "N(L)" (NVIDIA) form.
        std::size_t i = 0;
        while (i < line.size() && std::isdigit(static_cast<unsigned char>(line[i]))) ++i;
        std::string lineNo;
        std::size_t rest = 0;
        if (i > 0 && i < line.size() && line[i] == ':') {
            std::size_t j = i + 1;
            while (j < line.size() && std::isdigit(static_cast<unsigned char>(line[j]))) ++j;
            lineNo = std::string(line.substr(i + 1, j - i - 1));
            if (j < line.size() && line[j] == '(') j = line.find(')', j) == std::string_view::npos ? j : line.find(')', j) + 1;
            rest = j;
        } else if (i > 0 && i < line.size() && line[i] == '(') {
            const std::size_t close = line.find(')', i);
            if (close != std::string_view::npos) {
                lineNo = std::string(line.substr(i + 1, close - i - 1));
                rest = close + 1;
            }
        }
        std::string_view msg = line.substr(rest);
        while (!msg.empty() && (msg.front() == ':' || msg.front() == ' ')) msg.remove_prefix(1);
        if (!out.empty()) out += '\n';
        out += std::string(file) + ":" + (lineNo.empty() ? "" : lineNo + ":") + " " + std::string(lineNo.empty() ? line : msg);
    }
    return out;
}

namespace {

std::expected<std::uint32_t, std::string> compile(GLenum type, std::string_view name, std::string_view src) {
    const GLuint s = glCreateShader(type);
    const char* p = src.data();
    const auto len = static_cast<GLint>(src.size());
    glShaderSource(s, 1, &p, &len);
    glCompileShader(s);
    GLint ok = 0;
    glGetShaderiv(s, GL_COMPILE_STATUS, &ok);
    if (!ok) {
        GLint n = 0;
        glGetShaderiv(s, GL_INFO_LOG_LENGTH, &n);
        std::string log(static_cast<std::size_t>(std::max(n, 1)), '\0');
        glGetShaderInfoLog(s, n, nullptr, log.data());
        glDeleteShader(s);
        std::string msg = formatShaderLog(name, log.c_str());
        // The first error is the one to fix; later ones are usually consequences.
        if (auto nl = msg.find('\n'); nl != std::string::npos) msg = msg.substr(0, nl);
        return std::unexpected("shader compile error: " + (msg.empty() ? std::string(name) + ": (no driver message)" : msg));
    }
    return s;
}

std::expected<std::string, std::string> readText(const std::filesystem::path& p) {
    return readTextFile(p, "shader file not found (expected GLSL source; run from the repository or pass --data-dir)");
}

}  // namespace

std::expected<Shader, std::string> Shader::load(const std::filesystem::path& dir, std::string_view name) {
    const auto vp = dir / (std::string(name) + ".vert");
    const auto fp = dir / (std::string(name) + ".frag");
    auto vs = readText(vp);
    if (!vs) return std::unexpected(vs.error());
    auto fs = readText(fp);
    if (!fs) return std::unexpected(fs.error());
    return fromSource(vp.string(), *vs, fp.string(), *fs);
}

std::expected<Shader, std::string> Shader::fromSource(std::string_view vertName, std::string_view vertSrc,
                                                      std::string_view fragName, std::string_view fragSrc) {
    auto v = compile(GL_VERTEX_SHADER, vertName, vertSrc);
    if (!v) return std::unexpected(v.error());
    auto f = compile(GL_FRAGMENT_SHADER, fragName, fragSrc);
    if (!f) {
        glDeleteShader(*v);
        return std::unexpected(f.error());
    }
    const GLuint prog = glCreateProgram();
    glAttachShader(prog, *v);
    glAttachShader(prog, *f);
    glLinkProgram(prog);
    glDeleteShader(*v);
    glDeleteShader(*f);
    GLint ok = 0;
    glGetProgramiv(prog, GL_LINK_STATUS, &ok);
    if (!ok) {
        GLint n = 0;
        glGetProgramiv(prog, GL_INFO_LOG_LENGTH, &n);
        std::string log(static_cast<std::size_t>(std::max(n, 1)), '\0');
        glGetProgramInfoLog(prog, n, nullptr, log.data());
        glDeleteProgram(prog);
        std::string first = log.c_str();
        if (auto nl = first.find('\n'); nl != std::string::npos) first = first.substr(0, nl);
        return std::unexpected("shader link error: " + std::string(vertName) + " + " + std::string(fragName) + ": " + first);
    }
    Shader s;
    s.program_ = prog;
    return s;
}

Shader& Shader::operator=(Shader&& o) noexcept {
    if (this != &o) {
        if (program_) glDeleteProgram(program_);
        program_ = o.program_;
        locations_ = std::move(o.locations_);
        o.program_ = 0;
    }
    return *this;
}

Shader::~Shader() {
    if (program_) glDeleteProgram(program_);
}

void Shader::use() const { glUseProgram(program_); }

int Shader::location(const char* name) {
    auto it = locations_.find(name);
    if (it != locations_.end()) return it->second;
    const int loc = glGetUniformLocation(program_, name);
    locations_.emplace(name, loc);
    return loc;
}

void Shader::set(const char* n, int v) { glUniform1i(location(n), v); }
void Shader::set(const char* n, float v) { glUniform1f(location(n), v); }
void Shader::set(const char* n, const glm::vec3& v) { glUniform3fv(location(n), 1, glm::value_ptr(v)); }
void Shader::set(const char* n, const glm::vec4& v) { glUniform4fv(location(n), 1, glm::value_ptr(v)); }
void Shader::set(const char* n, const glm::mat3& v) { glUniformMatrix3fv(location(n), 1, GL_FALSE, glm::value_ptr(v)); }
void Shader::set(const char* n, const glm::mat4& v) { glUniformMatrix4fv(location(n), 1, GL_FALSE, glm::value_ptr(v)); }

}  // namespace hd
