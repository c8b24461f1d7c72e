#pragma once
// printable: text from a data file as an error message may quote it. A key, a name or a CSV field
// may hold any byte, "\n" included; control characters are shown as \xNN so that the message stays
// the one line every loader promises.

#include <string>
#include <string_view>

namespace hd {

/// `text` with every control character (below 0x20, and 0x7f) written as \xNN.
std::string printable(std::string_view text);

}  // namespace hd
