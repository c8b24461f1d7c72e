#include "render/Shader.h"

#include <gtest/gtest.h>

namespace hd {
namespace {

TEST(ShaderLog, MesaFormatNamesFileAndLine) {
    EXPECT_EQ(formatShaderLog("shaders/scene.frag", "0:12(5): error: `foo' undeclared\n"),
              "shaders/scene.frag:12: error: `foo' undeclared");
}

TEST(ShaderLog, NvidiaFormatNamesFileAndLine) {
    EXPECT_EQ(formatShaderLog("a.vert", "0(7) : error C1008: undefined variable \"x\""),
              "a.vert:7: error C1008: undefined variable \"x\"");
}

TEST(ShaderLog, UnknownFormatIsKeptWhole) {
    EXPECT_EQ(formatShaderLog("a.vert", "something odd\n\nsecond"), "a.vert: something odd\na.vert: second");
    EXPECT_EQ(formatShaderLog("a.vert", ""), "");
}

}  // namespace
}  // namespace hd
