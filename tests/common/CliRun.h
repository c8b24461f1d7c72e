#pragma once
// CliRun: runs one of the project's command-line programs for an end-to-end test and captures what
// it printed (stdout and stderr together) and its exit status.

#include <array>
#include <cstdio>
#include <string>

#include <sys/wait.h>

namespace hd::test {

struct CliRun {
    int status = -1;     ///< exit status as pclose() returns it (use WEXITSTATUS for the code)
    std::string output;  ///< stdout and stderr, interleaved
};

inline CliRun runCli(const std::string& exe, const std::string& args) {
    CliRun r;
    FILE* p = popen((exe + " " + args + " 2>&1").c_str(), "r");
    if (!p) return r;
    std::array<char, 512> buf{};
    while (std::fgets(buf.data(), buf.size(), p)) r.output += buf.data();
    r.status = pclose(p);
    return r;
}

/// Number of lines in a program's output ("one clear line" checks).
inline int countLines(const std::string& s) {
    int n = 0;
    for (char c : s) n += c == '\n';
    return n;
}

}  // namespace hd::test
