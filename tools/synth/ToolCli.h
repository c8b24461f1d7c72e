#pragma once
// ToolCli: the command-line conventions shared by the project's tools (handdrive-synth,
// handdrive-score, the tracker benchmarks): errors are one line "tool: message" on stderr with
// exit status 2, and --help prints the usage with status 0.

#include <iostream>
#include <optional>
#include <string>
#include <string_view>

#include <CLI/CLI.hpp>

namespace hd::tools {

/// Prints "tool: message" on stderr and returns the exit status for bad input (2).
inline int failWith(std::string_view tool, const std::string& message) {
    std::cerr << tool << ": " << message << '\n';
    return 2;
}

/// Parses the command line. Returns the exit status to return at once (help printed, or a one-line
/// error), or std::nullopt when the tool should go on.
inline std::optional<int> parseCommandLine(CLI::App& app, int argc, char** argv, std::string_view tool) {
    try {
        app.parse(argc, argv);
    } catch (const CLI::CallForHelp& e) {
        return app.exit(e);
    } catch (const CLI::ParseError& e) {
        return failWith(tool, std::string(e.what()) + " (see --help)");
    }
    return std::nullopt;
}

}  // namespace hd::tools
