#include "render/GltfLoader.h"

#include <cstring>
#include <fstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "render/GltfWriter.h"
#include "render/MeshBuilder.h"

namespace hd {
namespace {

namespace fs = std::filesystem;

const fs::path kSource = HANDDRIVE_SOURCE_DIR;

fs::path tempDir() {
    const fs::path d = fs::temp_directory_path() / ("handdrive_gltf_" + std::to_string(::testing::UnitTest::GetInstance()->random_seed()) +
                                                   "_" + ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::create_directories(d);
    return d;
}

void writeFile(const fs::path& p, const std::string& text) {
    std::ofstream f(p, std::ios::binary);
    f << text;
}

// One triangle: 3 float3 positions (36 bytes) then 3 uint16 indices (6 bytes, padded to 8).
std::string triangleBin() {
    const float pos[9] = {0, 0, 0, 1, 0, 0, 0, 1, 0};
    const std::uint16_t idx[4] = {0, 1, 2, 0};
    std::string s(44, '\0');
    std::memcpy(s.data(), pos, 36);
    std::memcpy(s.data() + 36, idx, 8);
    return s;
}

std::string base64(const std::string& in) {
    static const char* t = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
    std::string out;
    std::size_t i = 0;
    for (; i + 2 < in.size(); i += 3) {
        const unsigned v = (unsigned char)in[i] << 16 | (unsigned char)in[i + 1] << 8 | (unsigned char)in[i + 2];
        out += {t[v >> 18], t[(v >> 12) & 63], t[(v >> 6) & 63], t[v & 63]};
    }
    if (i + 1 == in.size()) {
        const unsigned v = (unsigned char)in[i] << 16;
        out += {t[v >> 18], t[(v >> 12) & 63], '=', '='};
    } else if (i + 2 == in.size()) {
        const unsigned v = (unsigned char)in[i] << 16 | (unsigned char)in[i + 1] << 8;
        out += {t[v >> 18], t[(v >> 12) & 63], t[(v >> 6) & 63], '='};
    }
    return out;
}

// A minimal valid glTF with the given buffer uri, position-accessor count and extra top-level JSON.
std::string triangleGltf(const std::string& uri, int positionCount = 3, const std::string& extra = "",
                         const std::string& material = "") {
    return R"({"asset":{"version":"2.0"},"scene":0,"scenes":[{"nodes":[0]}],
      "nodes":[{"name":"tri","mesh":0,"translation":[1,2,3]}],
      "meshes":[{"name":"m","primitives":[{"attributes":{"POSITION":0},"indices":1)" +
           std::string(material.empty() ? "" : ",\"material\":0") + R"(}]}],
      "buffers":[{"uri":")" + uri + R"(","byteLength":44}],
      "bufferViews":[{"buffer":0,"byteOffset":0,"byteLength":36},{"buffer":0,"byteOffset":36,"byteLength":6}],
      "accessors":[{"bufferView":0,"componentType":5126,"count":)" + std::to_string(positionCount) +
           R"(,"type":"VEC3","min":[0,0,0],"max":[1,1,0]},
                   {"bufferView":1,"componentType":5123,"count":3,"type":"SCALAR"}])" +
           material + extra + "}";
}

TEST(GltfLoader, ExternalBufferLoadsMeshAndNode) {
    const fs::path d = tempDir();
    writeFile(d / "tri.bin", triangleBin());
    writeFile(d / "tri.gltf", triangleGltf("tri.bin"));
    auto m = loadGltf(d / "tri.gltf");
    ASSERT_TRUE(m) << m.error();
    ASSERT_EQ(m->meshes.size(), 1u);
    const auto& p = m->meshes[0].primitives.at(0);
    EXPECT_EQ(p.positions.size(), 3u);
    EXPECT_EQ(p.indices, (std::vector<std::uint32_t>{0, 1, 2}));
    EXPECT_EQ(p.normals.size(), 3u);  // computed: the file has none
    EXPECT_NEAR(p.normals[0].z, 1.0f, 1e-6f);
    EXPECT_EQ(m->nodes.at(0).translation, glm::vec3(1, 2, 3));
    EXPECT_EQ(m->roots, std::vector<int>{0});
}

TEST(GltfLoader, EmbeddedBufferLoads) {
    const fs::path d = tempDir();
    writeFile(d / "tri.gltf", triangleGltf("data:application/octet-stream;base64," + base64(triangleBin())));
    auto m = loadGltf(d / "tri.gltf");
    ASSERT_TRUE(m) << m.error();
    EXPECT_EQ(m->triangleCount(), 1u);
}

TEST(GltfLoader, InvalidJsonIsOneLineError) {
    const fs::path d = tempDir();
    writeFile(d / "bad.gltf", "{\"asset\": {\"version\": \"2.0\"}, \"nodes\": [ {");
    auto m = loadGltf(d / "bad.gltf");
    ASSERT_FALSE(m);
    EXPECT_NE(m.error().find("bad.gltf"), std::string::npos) << m.error();
    EXPECT_EQ(m.error().find('\n'), std::string::npos) << m.error();
}

TEST(GltfLoader, MissingFileAndMissingBuffer) {
    const fs::path d = tempDir();
    auto none = loadGltf(d / "nothing.glb");
    ASSERT_FALSE(none);
    EXPECT_NE(none.error().find("no such file"), std::string::npos);
    writeFile(d / "tri.gltf", triangleGltf("gone.bin"));
    auto m = loadGltf(d / "tri.gltf");
    ASSERT_FALSE(m);
    EXPECT_NE(m.error().find("gone.bin"), std::string::npos) << m.error();
    EXPECT_EQ(m.error().find('\n'), std::string::npos) << m.error();
}

TEST(GltfLoader, AccessorOutOfBoundsIsRejected) {
    const fs::path d = tempDir();
    writeFile(d / "tri.bin", triangleBin());
    writeFile(d / "tri.gltf", triangleGltf("tri.bin", 1000));
    auto m = loadGltf(d / "tri.gltf");
    ASSERT_FALSE(m);
    EXPECT_NE(m.error().find("out of bounds"), std::string::npos) << m.error();
    EXPECT_NE(m.error().find("tri.gltf"), std::string::npos) << m.error();
}

TEST(GltfLoader, RequiredUnsupportedExtensionFailsOptionalIsWarned) {
    const fs::path d = tempDir();
    writeFile(d / "tri.bin", triangleBin());
    writeFile(d / "req.gltf", triangleGltf("tri.bin", 3, R"(,"extensionsUsed":["KHR_draco_mesh_compression"],"extensionsRequired":["KHR_draco_mesh_compression"])"));
    auto r = loadGltf(d / "req.gltf");
    ASSERT_FALSE(r);
    EXPECT_NE(r.error().find("requires unsupported extension KHR_draco_mesh_compression"), std::string::npos) << r.error();
    writeFile(d / "opt.gltf", triangleGltf("tri.bin", 3, R"(,"extensionsUsed":["KHR_materials_clearcoat"])"));
    auto o = loadGltf(d / "opt.gltf");
    ASSERT_TRUE(o) << o.error();
    ASSERT_EQ(o->warnings.size(), 1u);
    EXPECT_NE(o->warnings[0].find("KHR_materials_clearcoat"), std::string::npos);
}

TEST(GltfLoader, MissingTextureDegradesWithWarningOrFailsWhenStrict) {
    const fs::path d = tempDir();
    writeFile(d / "tri.bin", triangleBin());
    const std::string mat = R"(,"materials":[{"pbrMetallicRoughness":{"baseColorFactor":[0.5,0.25,1,1],"baseColorTexture":{"index":0}}}],
      "textures":[{"source":0}],"images":[{"uri":"missing.png"}])";
    writeFile(d / "tex.gltf", triangleGltf("tri.bin", 3, "", mat));
    auto m = loadGltf(d / "tex.gltf");
    ASSERT_TRUE(m) << m.error();
    ASSERT_EQ(m->materials.size(), 1u);
    EXPECT_EQ(m->materials[0].baseColorTexture, -1);
    EXPECT_EQ(m->materials[0].baseColor, glm::vec4(0.5f, 0.25f, 1.0f, 1.0f));
    ASSERT_FALSE(m->warnings.empty());
    EXPECT_NE(m->warnings[0].find("missing.png"), std::string::npos) << m->warnings[0];
    GltfLoadOptions strict;
    strict.missingTextureIsError = true;
    auto s = loadGltf(d / "tex.gltf", strict);
    ASSERT_FALSE(s);
    EXPECT_NE(s.error().find("missing.png"), std::string::npos) << s.error();
}

TEST(GltfLoader, IndexOutOfRangeAndBadReferencesAreRejected) {
    const fs::path d = tempDir();
    std::string bin = triangleBin();
    bin[38] = 9;  // second index = 9, only 3 vertices
    writeFile(d / "tri.bin", bin);
    writeFile(d / "idx.gltf", triangleGltf("tri.bin"));
    auto m = loadGltf(d / "idx.gltf");
    ASSERT_FALSE(m);
    EXPECT_NE(m.error().find("out of range"), std::string::npos) << m.error();
}

TEST(GltfLoader, TruncatedGlbIsRejected) {
    const fs::path d = tempDir();
    writeFile(d / "cut.glb", std::string("glTF\x02\x00\x00\x00\xff\x00\x00\x00", 12));
    auto m = loadGltf(d / "cut.glb");
    ASSERT_FALSE(m);
    EXPECT_EQ(m.error().find('\n'), std::string::npos);
}

TEST(GltfLoader, WriterRoundTripsGlbAndGltfWithTexture) {
    ModelData src;
    ImageData img;
    img.width = 2;
    img.height = 2;
    img.rgba = {255, 0, 0, 255, 0, 255, 0, 255, 0, 0, 255, 255, 255, 255, 255, 255};
    src.images.push_back(img);
    const int mat = addMaterial(src, "checker", {1.0f, 0.5f, 0.5f, 1.0f}, 0.0f, 0.5f, glm::vec3(0.0f), false, 0);
    Mesh mesh;
    MeshPrimitive p;
    p.material = mat;
    addBox(p, glm::mat4(1.0f), glm::vec3(0.5f));
    mesh.primitives.push_back(p);
    src.meshes.push_back(mesh);
    const int root = addNode(src, "root", -1, glm::vec3(0.0f));
    addNode(src, "child", root, glm::vec3(0.0f, 1.0f, 0.0f), 0);
    const fs::path d = tempDir();
    for (const char* name : {"box.glb", "box.gltf"}) {
        ASSERT_TRUE(writeGltf(src, d / name));
        auto back = loadGltf(d / name);
        ASSERT_TRUE(back) << back.error();
        EXPECT_EQ(back->triangleCount(), 12u);
        ASSERT_EQ(back->images.size(), 1u);
        EXPECT_EQ(back->images[0].rgba, img.rgba);
        EXPECT_EQ(back->materials.at(0).baseColorTexture, 0);
        const int child = back->findNode("child");
        ASSERT_GE(child, 0);
        EXPECT_EQ(back->nodes[static_cast<std::size_t>(child)].parent, back->findNode("root"));
        EXPECT_TRUE(back->warnings.empty());
    }
}

// Every committed asset loads cleanly (no errors, no warnings) and has geometry.
TEST(GltfLoader, EveryCommittedAssetLoads) {
    int count = 0;
    for (const auto& e : fs::recursive_directory_iterator(kSource / "assets")) {
        const auto ext = e.path().extension();
        if (ext != ".glb" && ext != ".gltf") continue;
        auto m = loadGltf(e.path());
        ASSERT_TRUE(m) << m.error();
        EXPECT_TRUE(m->warnings.empty()) << e.path() << ": " << m->warnings.front();
        EXPECT_GT(m->triangleCount(), 100u) << e.path();
        ++count;
    }
    EXPECT_GE(count, 1);
}

TEST(GltfLoader, CarHasAnimatedNodesWhereTheSimulationExpects) {
    auto m = loadGltf(kSource / "assets/models/car.glb");
    ASSERT_TRUE(m) << m.error();
    for (const char* n : {"wheel_fl", "wheel_fr", "wheel_rl", "wheel_rr", "steering_wheel", "body"})
        EXPECT_GE(m->findNode(n), 0) << n;
    // Wheel centres: left wheels on +X, front wheels on +Z, resting 0.316 m above the ground with the
    // centre of mass 0.55 m up (CarSettings).
    const auto wfl = glm::vec3(m->worldMatrix(m->findNode("wheel_fl"))[3]);
    const auto wrr = glm::vec3(m->worldMatrix(m->findNode("wheel_rr"))[3]);
    EXPECT_GT(wfl.x, 0.5f);
    EXPECT_GT(wfl.z, 0.5f);
    EXPECT_LT(wrr.x, -0.5f);
    EXPECT_LT(wrr.z, -0.5f);
    EXPECT_NEAR(wfl.y, 0.316f - 0.55f, 1e-4f);
    glm::vec3 lo, hi;
    ASSERT_TRUE(m->bounds(lo, hi));
    EXPECT_NEAR(lo.y, -0.55f, 0.01f);        // tyres touch the ground
    EXPECT_NEAR(hi.z - lo.z, 4.3f, 0.1f);    // about the collision box length
}

}  // namespace
}  // namespace hd

namespace hd {
namespace {

std::string readBytes(const std::filesystem::path& p) {
    std::ifstream f(p, std::ios::binary);
    return std::string(std::istreambuf_iterator<char>(f), {});
}

const std::filesystem::path kFuzzCorpus = std::filesystem::path(HANDDRIVE_SOURCE_DIR) / "tests/fuzz/gltf/corpus";

// loadGltfFromMemory is what tests/fuzz/gltf fuzzes; its seeds load as they do from a file.
TEST(GltfFromMemory, LoadsTheFuzzSeedsLikeTheFileLoader) {
    for (const char* name : {"quad.glb", "quad_embedded.gltf", "quad_no_image.gltf"}) {
        const auto path = kFuzzCorpus / name;
        auto mem = loadGltfFromMemory(readBytes(path), name);
        ASSERT_TRUE(mem) << mem.error();
        auto file = loadGltf(path);
        ASSERT_TRUE(file) << file.error();
        EXPECT_EQ(mem->triangleCount(), 2u) << name;
        EXPECT_EQ(mem->triangleCount(), file->triangleCount()) << name;
        EXPECT_EQ(mem->findNode("wheel_fl"), 1) << name;
        EXPECT_EQ(mem->nodes.size(), file->nodes.size()) << name;
    }
    auto textured = loadGltfFromMemory(readBytes(kFuzzCorpus / "quad_embedded.gltf"), "quad_embedded.gltf");
    ASSERT_TRUE(textured);
    ASSERT_EQ(textured->images.size(), 1u);
    EXPECT_EQ(textured->images[0].width, 2);
}

TEST(GltfFromMemory, TheLoadersOwnChecksApply) {
    auto oob = loadGltfFromMemory(readBytes(kFuzzCorpus / "accessor_out_of_bounds.gltf"), "m.gltf");
    ASSERT_FALSE(oob);
    EXPECT_NE(oob.error().find("m.gltf: mesh 0 ('quad') primitive 0: POSITION accessor 0 (1000 elements"), std::string::npos) << oob.error();
    auto cycle = loadGltfFromMemory(readBytes(kFuzzCorpus / "node_cycle.gltf"), "m.gltf");
    ASSERT_FALSE(cycle);
    EXPECT_NE(cycle.error().find("m.gltf: node"), std::string::npos) << cycle.error();
    auto empty = loadGltfFromMemory("", "m.gltf");
    ASSERT_FALSE(empty);
    EXPECT_EQ(empty.error().find('\n'), std::string::npos) << empty.error();
    EXPECT_EQ(empty.error().rfind("m.gltf: ", 0), 0u) << empty.error();
}

// A node transform of 1e300 became an infinite float translation; a name with "\n" broke the
// one-line message (corpus: regression_huge_translation.gltf).
TEST(GltfFromMemory, ANodeTransformThatDoesNotFitAFloatIsRefusedInOneLine) {
    auto r = loadGltfFromMemory(readBytes(kFuzzCorpus / "regression_huge_translation.gltf"), "m.gltf");
    ASSERT_FALSE(r);
    EXPECT_EQ(r.error(), "m.gltf: node 1 ('wheel\\x0afl') has a transform that is not finite as a float");
}

// tinygltf quotes a missing buffer's URI in its error, and a URI with "\r" in it broke the one-line
// message (corpus: regression_cr_in_uri.gltf; found by CI's brief fuzz run).
TEST(GltfFromMemory, AParserErrorQuotingAUriWithACarriageReturnStaysOneLine) {
    auto r = loadGltfFromMemory(readBytes(kFuzzCorpus / "regression_cr_in_uri.gltf"), "m.gltf");
    ASSERT_FALSE(r);
    EXPECT_EQ(r.error().rfind("m.gltf: ", 0), 0u) << r.error();
    EXPECT_EQ(r.error().find_first_of("\r\n"), std::string::npos) << r.error();
    EXPECT_NE(r.error().find("missing\\x0d.bin"), std::string::npos) << r.error();
}

TEST(GltfFromMemory, ExternalFilesAreNotRead) {
    // A buffer in an external file (here one that exists beside the test) is not looked up from memory.
    std::string text = readBytes(kFuzzCorpus / "quad_no_image.gltf");
    const auto at = text.find("data:application/octet-stream;base64,");
    ASSERT_NE(at, std::string::npos);
    const auto end = text.find('"', at);
    text.replace(at, end - at, (kFuzzCorpus / "quad.glb").string());
    auto r = loadGltfFromMemory(text, "m.gltf");
    ASSERT_FALSE(r);
    EXPECT_EQ(r.error().rfind("m.gltf: ", 0), 0u) << r.error();
    EXPECT_EQ(r.error().find('\n'), std::string::npos) << r.error();
}

}  // namespace
}  // namespace hd
