#include "common/TextFile.h"

#include <filesystem>
#include <fstream>
#include <string>

#include <gtest/gtest.h>

namespace hd {
namespace {

TEST(TextFile, ReadsEveryByte) {
    const auto path = std::filesystem::temp_directory_path() / "handdrive_textfile_test.txt";
    const std::string bytes = std::string("line one\r\nline two\n") + '\0' + "after a NUL";
    {
        std::ofstream out(path, std::ios::binary);
        out << bytes;
    }
    const auto text = readTextFile(path, "cannot open the test file");
    ASSERT_TRUE(text) << text.error();
    EXPECT_EQ(*text, bytes);
    std::filesystem::remove(path);
}

TEST(TextFile, MissingFileIsOneLineNamingIt) {
    const auto text = readTextFile("/no/such/dir/track.json", "cannot open the track file");
    ASSERT_FALSE(text);
    EXPECT_EQ(text.error(), "/no/such/dir/track.json: cannot open the track file");
}

}  // namespace
}  // namespace hd
