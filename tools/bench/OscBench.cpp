// osc_bench (net, issue 10): HandDrive's OSC over loopback, the whole process pinned to one core.
//
// 1. Latency: a sender sends a frame bundle (with controls) every 10 ms; a simulation thread runs
//    a real Simulation at 240 Hz in real time and reads the receiver's newest controls at the start
//    of each tick, as the network drive does. Send -> kept by the receiver, and send -> first tick
//    that applied them (which adds the wait for the next tick, up to 1/240 s).
// 2. Throughput: bundles sent at a fixed rate for 1 s each; the highest rate whose every bundle was
//    accepted (none lost in the kernel, none rate-limited) is the rate held without loss. The
//    receiver's rate limit is lifted here so that it measures what the thread can take.
//
//   build/tools/bench/osc_bench [--packets 1000] [--rates 1000,2000,5000,10000,20000,50000,100000]

#include <CLI/CLI.hpp>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cstdio>
#include <mutex>
#include <sstream>
#include <thread>
#include <vector>

#include <sched.h>

#include "net/OscEncode.h"
#include "net/OscReceiver.h"
#include "net/OscSender.h"
#include "sim/Simulation.h"

namespace {

using Clock = hd::NetClock;
using namespace std::chrono_literals;

double ms(Clock::duration d) { return std::chrono::duration<double, std::milli>(d).count(); }

double quantile(std::vector<double> v, double q) {
    if (v.empty()) return 0.0;
    std::sort(v.begin(), v.end());
    return v[static_cast<std::size_t>(q * static_cast<double>(v.size() - 1))];
}

hd::OscFrame frame(float steer) {
    hd::OscFrame f;
    f.imageWidth = 640;
    f.imageHeight = 480;
    for (hd::PartId p : hd::kAllParts) f.motion[p].part = p;
    hd::Controls c;
    c.steer = steer;
    c.zone = hd::PedalZone::Forward;
    f.controls = c;
    f.car = hd::OscCarState{};
    return f;
}

}  // namespace

int main(int argc, char** argv) {
    CLI::App app("HandDrive OSC loopback benchmark");
    int packets = 1000;
    std::string ratesText = "1000,2000,5000,10000,20000,50000,100000";
    app.add_option("--packets", packets, "bundles for the latency run (one every 10 ms)");
    app.add_option("--rates", ratesText, "send rates for the throughput run, packets/s");
    CLI11_PARSE(app, argc, argv);

    cpu_set_t one;
    CPU_ZERO(&one);
    CPU_SET(sched_getcpu(), &one);
    const bool pinned = sched_setaffinity(0, sizeof one, &one) == 0;

    // ---- 1. latency ---------------------------------------------------------------------------
    hd::OscReceiverSettings rs;
    rs.port = 0;
    auto receiver = hd::OscReceiver::open(rs);
    if (!receiver) {
        std::fprintf(stderr, "osc_bench: %s\n", receiver.error().c_str());
        return 1;
    }
    auto sender = hd::OscSender::open(hd::HostPort{"127.0.0.1", (*receiver)->port()});
    if (!sender) {
        std::fprintf(stderr, "osc_bench: %s\n", sender.error().c_str());
        return 1;
    }
    std::vector<Clock::time_point> sentAt(static_cast<std::size_t>(packets));
    std::vector<double> toKept, toApplied;
    std::atomic<bool> done{false};
    std::thread sim([&] {
        hd::Simulation s(nullptr);
        const auto dt = std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(s.dt()));
        auto due = Clock::now();
        std::uint64_t seen = 0;
        hd::Controls c;
        while (!done) {
            std::this_thread::sleep_until(due);
            due += dt;
            const auto tickAt = Clock::now();
            if (auto r = (*receiver)->latestControls(); r && r->serial != seen && r->sequence) {
                seen = r->serial;
                c = r->value;
                const std::size_t i = *r->sequence;
                if (i < sentAt.size()) {
                    toKept.push_back(ms(r->receivedAt - sentAt[i]));
                    toApplied.push_back(ms(tickAt - sentAt[i]));
                }
            }
            s.step(c);
        }
    });
    auto next = Clock::now() + 100ms;
    for (int i = 0; i < packets; ++i) {
        std::this_thread::sleep_until(next);
        next += 10ms;
        sentAt[static_cast<std::size_t>(i)] = Clock::now();
        (*sender)->sendFrame(frame(static_cast<float>(i % 100) / 100.0f));
    }
    std::this_thread::sleep_for(50ms);
    done = true;
    sim.join();

    std::string load = "?";
    if (std::FILE* f = std::fopen("/proc/loadavg", "r")) {
        char buf[64] = {};
        if (std::fgets(buf, sizeof buf, f)) load = std::string(buf).substr(0, std::string(buf).find(' '));
        std::fclose(f);
    }
    std::printf("HandDrive OSC over loopback, %s (sender, receiver thread and simulation share it); load average %s on %u cores\n\n",
                pinned ? "the process pinned to one core" : "NOT pinned (sched_setaffinity failed)", load.c_str(), std::thread::hardware_concurrency());
    std::printf("| latency (%d bundles, one every 10 ms, 240 Hz simulation) | median ms | p95 ms | max ms |\n|---|---|---|---|\n", packets);
    std::printf("| send -> kept by the receiver thread | %.3f | %.3f | %.3f |\n", quantile(toKept, 0.5), quantile(toKept, 0.95), quantile(toKept, 1.0));
    std::printf("| send -> controls applied in a simulation tick | %.3f | %.3f | %.3f |\n", quantile(toApplied, 0.5), quantile(toApplied, 0.95),
                quantile(toApplied, 1.0));
    std::printf("(%zu of %d bundles reached a tick)\n\n", toApplied.size(), packets);
    receiver->reset();  // close the latency run's receiver before the next

    // ---- 2. throughput ------------------------------------------------------------------------
    std::vector<double> rates;
    {
        std::stringstream s(ratesText);
        for (std::string x; std::getline(s, x, ',');) rates.push_back(std::stod(x));
    }
    std::printf("| send rate, bundles/s (1 s each) | sent | accepted | lost | of which rate-limited |\n|---|---|---|---|---|\n");
    double held = 0.0;
    for (double rate : rates) {
        hd::OscReceiverSettings ts;
        ts.port = 0;
        ts.maxPacketsPerS = 1e9;  // measure the thread, not the limit
        auto r = hd::OscReceiver::open(ts);
        auto t = hd::OscSender::open(hd::HostPort{"127.0.0.1", r ? (*r)->port() : std::uint16_t{1}});
        if (!r || !t) return 1;
        const int n = static_cast<int>(rate);
        const auto start = Clock::now();
        const auto period = std::chrono::duration<double>(1.0 / rate);
        for (int i = 0; i < n; ++i) {
            // Paced in bursts of up to 1 ms, so that the sender's sleeps do not dominate.
            const auto due = start + std::chrono::duration_cast<Clock::duration>(period * i);
            if (due > Clock::now() + 1ms) std::this_thread::sleep_until(due);
            (*t)->sendFrame(frame(0.1f));
        }
        const auto until = Clock::now() + 2s;
        while (Clock::now() < until && (*r)->counters().accepted < static_cast<std::uint64_t>(n)) std::this_thread::sleep_for(5ms);
        std::this_thread::sleep_for(20ms);
        const hd::OscCounters c = (*r)->counters();
        const std::uint64_t lost = static_cast<std::uint64_t>(n) - std::min<std::uint64_t>(c.accepted, static_cast<std::uint64_t>(n));
        // Lost and not rate-limited: dropped by the kernel while the one core ran the sender.
        std::printf("| %.0f | %d | %llu | %llu | %llu |\n", rate, n, static_cast<unsigned long long>(c.accepted), static_cast<unsigned long long>(lost),
                    static_cast<unsigned long long>(c.rateLimited));
        if (lost == 0) held = std::max(held, rate);
    }
    std::printf("\nheld without loss on one core: %.0f bundles/s (each %zu bytes)\n", held,
                hd::serialise(hd::encodeFrameBundle(frame(0.1f)).get()).size());
    return 0;
}
