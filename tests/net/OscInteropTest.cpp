// Interoperability with the real OSC tools (liblo-tools), through the executable as a user runs it:
// `oscdump` receives what `handdrive --osc` sends, and every line it prints parses as the README's
// address table says (the table is read from README.md itself); `oscsend` drives the car of
// `handdrive drive --input osc:PORT` (steer and zone reach the simulation's telemetry), and its
// silence triggers the failsafe. Skipped where the tools are not installed.
//
// Timing: only generous waits for packets (a tool started before the other, silence of seconds).

#include <gtest/gtest.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include <arpa/inet.h>
#include <netinet/in.h>
#include <sys/socket.h>
#include <unistd.h>

#include "common/CliRun.h"

namespace hd {
namespace {

namespace fs = std::filesystem;
using namespace std::chrono_literals;

bool haveTool(const char* name) { return std::system((std::string("command -v ") + name + " >/dev/null 2>&1").c_str()) == 0; }

fs::path outDir() {
    const fs::path d = fs::temp_directory_path() / ("handdrive_osc_interop_" + std::to_string(::getpid()));
    fs::create_directories(d);
    return d;
}

/// The README's "OSC address space v1" table: address -> type tags.
std::map<std::string, std::string> readmeTable() {
    std::ifstream in(fs::path(HANDDRIVE_SOURCE_DIR) / "README.md");
    std::map<std::string, std::string> table;
    std::string line;
    bool inSection = false;
    while (std::getline(in, line)) {
        if (line.rfind("## ", 0) == 0 || line.rfind("### ", 0) == 0) inSection = line.find("OSC address space v1") != std::string::npos;
        if (!inSection || line.rfind("| `/", 0) != 0) continue;
        // | `/handdrive/frame` | `iidii` | ...
        const auto a0 = line.find('`') + 1, a1 = line.find('`', a0);
        const auto t0 = line.find('`', a1 + 1) + 1, t1 = line.find('`', t0);
        table[line.substr(a0, a1 - a0)] = line.substr(t0, t1 - t0);
    }
    return table;
}

/// Starts `oscdump PORT` in the background for at most `seconds`, its output line-buffered into
/// `dump`; returns the id of its `timeout` wrapper (0 on failure) for stopDump.
long startDump(int port, const fs::path& dump, int seconds) {
    const fs::path pid = dump.string() + ".pid";
    const std::string cmd = "timeout " + std::to_string(seconds) + " stdbuf -oL oscdump " + std::to_string(port) + " > " + dump.string() +
                            " 2>&1 & echo $! > " + pid.string();
    if (std::system(cmd.c_str()) != 0) return 0;
    long id = 0;
    std::ifstream(pid) >> id;
    return id;
}

/// Stops the oscdump started by startDump (timeout passes the signal on), so its port is free again.
void stopDump(long id) {
    if (id > 0) std::system(("kill " + std::to_string(id) + " 2>/dev/null").c_str());
}

/// Splits an oscdump line: "TIMETAG /address tags arg arg ..." (strings quoted, no spaces in ours).
std::vector<std::string> words(const std::string& line) {
    std::istringstream s(line);
    std::vector<std::string> w;
    for (std::string x; s >> x;) w.push_back(x);
    return w;
}

/// Reads oscdump's output and checks every line against the README's table; counts per address.
std::map<std::string, int> checkDump(const fs::path& dump, const std::map<std::string, std::string>& table) {
    std::ifstream in(dump);
    std::map<std::string, int> seen;
    std::string line;
    int lines = 0;
    while (std::getline(in, line)) {
        const auto w = words(line);
        if (w.size() < 3) {
            ADD_FAILURE() << "not an oscdump line: " << line;
            continue;
        }
        const auto it = table.find(w[1]);
        if (it == table.end()) {
            ADD_FAILURE() << "oscdump saw an address the README does not list: " << line;
            continue;
        }
        EXPECT_EQ(w[2], it->second) << line;
        EXPECT_EQ(w.size(), 3 + it->second.size()) << "argument count differs from the type tags: " << line;
        for (std::size_t k = 0; k < it->second.size() && 3 + k < w.size(); ++k) {
            const std::string& v = w[3 + k];
            if (it->second[k] == 's') {
                EXPECT_TRUE(v.size() >= 2 && v.front() == '"' && v.back() == '"') << line;
            } else {
                char* end = nullptr;
                std::strtod(v.c_str(), &end);
                EXPECT_EQ(*end, '\0') << "not a number: " << v << " in " << line;
            }
        }
        ++seen[w[1]];
        ++lines;
    }
    std::printf("oscdump printed %d lines:", lines);
    for (const auto& [address, n] : seen) std::printf(" %s x%d", address.c_str(), n);
    std::printf("\n");
    return seen;
}

TEST(OscInterop, OscdumpReceivesWhatHandDriveSendsAsTheReadmeTableSays) {
    if (!haveTool("oscdump") || !haveTool("stdbuf")) GTEST_SKIP() << "oscdump (liblo-tools) is not installed";
    const auto table = readmeTable();
    ASSERT_GE(table.size(), 6u) << "README.md has no 'OSC address space v1' table";
    const fs::path dump = outDir() / "oscdump.txt";
    const int port = 39411;
    // oscdump block-buffers into a file; -oL makes it write each line as it comes. At most 30 s,
    // long enough for the drive below to start and finish.
    const long dumper = startDump(port, dump, 30);
    ASSERT_GT(dumper, 0);
    std::this_thread::sleep_for(1s);
    const auto run = test::runCli(HANDDRIVE_EXE, "drive --headless --input demo --duration 2 --osc localhost:" + std::to_string(port) +
                                                     " --data-dir " HANDDRIVE_SOURCE_DIR);
    ASSERT_EQ(WEXITSTATUS(run.status), 0) << run.output;
    EXPECT_NE(run.output.find("OSC: sending each frame to"), std::string::npos) << run.output;
    std::this_thread::sleep_for(1s);
    stopDump(dumper);
    auto seen = checkDump(dump, table);
    // 2 s of the demo at its 30 fps: one bundle per frame, three parts each.
    EXPECT_GE(seen["/handdrive/frame"], 30);
    EXPECT_EQ(seen["/handdrive/part"], 3 * seen["/handdrive/frame"]);
    EXPECT_EQ(seen["/handdrive/face"], seen["/handdrive/frame"]);
    EXPECT_EQ(seen["/handdrive/controls"], seen["/handdrive/frame"]);
    EXPECT_EQ(seen["/handdrive/car"], seen["/handdrive/frame"]);
}

// The live pipeline's threads (a window, xvfb) send from the tracking thread.
TEST(OscInterop, OscdumpReceivesWhatTheWindowedGameSends) {
    if (!haveTool("oscdump") || !haveTool("stdbuf") || !haveTool("xvfb-run")) GTEST_SKIP() << "oscdump or xvfb-run is not installed";
    const auto table = readmeTable();
    const fs::path dump = outDir() / "oscdump_play.txt";
    const int port = 39415;
    const long dumper = startDump(port, dump, 60);
    ASSERT_GT(dumper, 0);
    std::this_thread::sleep_for(1s);
    const auto run = test::runCli(HANDDRIVE_WINDOW_TEST_ENVIRONMENT " xvfb-run -a " HANDDRIVE_EXE, "play --input demo --max-frames 40 --width 320 --height 180 --no-vsync --osc localhost:" +
                                                                 std::to_string(port) + " --data-dir " HANDDRIVE_SOURCE_DIR);
    ASSERT_EQ(WEXITSTATUS(run.status), 0) << run.output;
    std::this_thread::sleep_for(1s);
    stopDump(dumper);
    auto seen = checkDump(dump, table);
    EXPECT_GE(seen["/handdrive/frame"], 1) << run.output;
    EXPECT_EQ(seen["/handdrive/part"], 3 * seen["/handdrive/frame"]);
    EXPECT_EQ(seen["/handdrive/car"], seen["/handdrive/frame"]);
}

TEST(OscInterop, OscsendDrivesTheCarAndItsSilenceTriggersTheFailsafe) {
    if (!haveTool("oscsend")) GTEST_SKIP() << "oscsend (liblo-tools) is not installed";
    const fs::path telemetry = outDir() / "oscsend_drive.csv";
    const int port = 39412;
    // oscsend for 2 s from 0.5 s after the start, then silence for the rest of the 5 s drive.
    std::thread sender([&] {
        std::this_thread::sleep_for(500ms);
        for (int i = 0; i < 40; ++i) {
            std::system(("oscsend localhost " + std::to_string(port) + " /handdrive/controls fsff 0.3 forward 0 0").c_str());
            std::this_thread::sleep_for(50ms);
        }
    });
    const auto run = test::runCli(HANDDRIVE_EXE, "drive --headless --input osc:" + std::to_string(port) + " --duration 5 --telemetry " +
                                                     telemetry.string() + " --telemetry-interval 0.05 --data-dir " HANDDRIVE_SOURCE_DIR);
    sender.join();
    std::printf("%s", run.output.c_str());
    ASSERT_EQ(WEXITSTATUS(run.status), 0) << run.output;
    EXPECT_NE(run.output.find("OSC: listening on UDP 127.0.0.1:" + std::to_string(port)), std::string::npos);
    EXPECT_NE(run.output.find("network: no packets for"), std::string::npos);
    // Telemetry: t,x,y,z,yaw_deg,speed_kmh,steer,throttle,brake,zone,...
    std::ifstream in(telemetry);
    std::string line;
    std::getline(in, line);
    bool steered = false, braked = false;
    double steeredAt = -1.0;
    while (std::getline(in, line)) {
        std::vector<std::string> f;
        std::stringstream s(line);
        for (std::string x; std::getline(s, x, ',');) f.push_back(x);
        ASSERT_GE(f.size(), 10u);
        const double t = std::stod(f[0]), steer = std::stod(f[6]);
        if (!steered && f[9] == "forward" && std::abs(steer - 0.3) < 1e-3) {
            steered = true;
            steeredAt = t;
        }
        if (steered && f[9] == "brake" && t > steeredAt) braked = true;
    }
    EXPECT_TRUE(steered) << "steer 0.3 in zone forward never reached the simulation";
    EXPECT_TRUE(braked) << "the silence after oscsend stopped never braked";
}

TEST(OscCli, APortInUseIsOneLineNamingIt) {
    // Hold the port the way another receiver would.
    const int fd = ::socket(AF_INET, SOCK_DGRAM, 0);
    ASSERT_GE(fd, 0);
    sockaddr_in a{};
    a.sin_family = AF_INET;
    a.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
    a.sin_port = htons(39413);
    ASSERT_EQ(::bind(fd, reinterpret_cast<const sockaddr*>(&a), sizeof a), 0);
    const auto run = test::runCli(HANDDRIVE_EXE, "drive --headless --input osc:39413 --duration 1 --data-dir " HANDDRIVE_SOURCE_DIR);
    ::close(fd);
    EXPECT_EQ(WEXITSTATUS(run.status), 2);
    EXPECT_EQ(run.output, "drive: --input osc:39413: UDP port 39413 on 127.0.0.1:39413 is already in use (another receiver? pick another port)\n");
}

TEST(OscCli, AHostThatDoesNotResolveIsOneLineNamingIt) {
    const auto run = test::runCli(HANDDRIVE_EXE, "drive --headless --autopilot --duration 1 --osc nosuch.invalid:9000 --data-dir " HANDDRIVE_SOURCE_DIR);
    EXPECT_EQ(WEXITSTATUS(run.status), 2);
    EXPECT_EQ(run.output.rfind("drive: --osc: host 'nosuch.invalid' in nosuch.invalid:9000 does not resolve: ", 0), 0u) << run.output;
    EXPECT_EQ(test::countLines(run.output), 1) << run.output;
}

TEST(OscCli, AnOscInputThatIsNotAPortIsOneLine) {
    const auto run = test::runCli(HANDDRIVE_EXE, "drive --headless --input osc:nine --duration 1 --data-dir " HANDDRIVE_SOURCE_DIR);
    EXPECT_EQ(WEXITSTATUS(run.status), 2);
    EXPECT_EQ(run.output, "drive: --input 'osc:nine': expected osc:PORT with PORT a UDP port 1..65535\n");
}

}  // namespace
}  // namespace hd
