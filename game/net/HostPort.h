#pragma once
// HostPort: "HOST:PORT" as given to --osc, and the port of "osc:PORT".

#include <cstdint>
#include <expected>
#include <string>
#include <string_view>

namespace hd {

struct HostPort {
    std::string host;        ///< a name or a numeric address (IPv6 in brackets: "[::1]:9000")
    std::uint16_t port = 0;  ///< 1..65535
    std::string text() const;  ///< "host:port" (IPv6 in brackets)
};

/// "localhost:9000", "192.168.1.20:9000", "[::1]:9000". One-line error naming the text.
std::expected<HostPort, std::string> parseHostPort(std::string_view text);
/// "9000" -> 9000; one-line error for anything but 1..65535.
std::expected<std::uint16_t, std::string> parsePort(std::string_view text);

}  // namespace hd
