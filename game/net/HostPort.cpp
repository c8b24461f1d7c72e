#include "net/HostPort.h"

#include <charconv>

namespace hd {

std::string HostPort::text() const {
    const bool v6 = host.find(':') != std::string::npos;
    std::string out;
    if (v6) out += '[';
    out += host;
    if (v6) out += ']';
    out += ':';
    out += std::to_string(port);
    return out;
}

std::expected<std::uint16_t, std::string> parsePort(std::string_view text) {
    unsigned value = 0;
    const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), value);
    if (text.empty() || ec != std::errc{} || end != text.data() + text.size() || value < 1 || value > 65535)
        return std::unexpected("port '" + std::string(text) + "' is not a number 1..65535");
    return static_cast<std::uint16_t>(value);
}

std::expected<HostPort, std::string> parseHostPort(std::string_view text) {
    const auto bad = [&](std::string_view why) {
        // Appended piece by piece: GCC 12 at -O3 warns (-Wrestrict, a false positive) on a chain of +.
        std::string line = "'";
        line.append(text).append("': ").append(why).append(" (expected HOST:PORT, e.g. localhost:9000)");
        return std::unexpected(std::move(line));
    };
    HostPort hp;
    std::string_view portText;
    if (!text.empty() && text.front() == '[') {
        const auto close = text.find(']');
        if (close == std::string_view::npos || close + 1 >= text.size() || text[close + 1] != ':') return bad("no port");
        hp.host = std::string(text.substr(1, close - 1));
        portText = text.substr(close + 2);
    } else {
        const auto colon = text.rfind(':');
        if (colon == std::string_view::npos) return bad("no port");
        hp.host = std::string(text.substr(0, colon));
        portText = text.substr(colon + 1);
        if (hp.host.find(':') != std::string::npos) return bad("an IPv6 address needs brackets");
    }
    if (hp.host.empty()) return bad("no host");
    auto port = parsePort(portText);
    if (!port) return bad(port.error());
    hp.port = *port;
    return hp;
}

}  // namespace hd
