#include "common/JsonFile.h"

#include <algorithm>
#include <cstddef>
#include <cstdio>
#include <iterator>
#include <utility>
#include <vector>

#include "common/TextFile.h"

namespace hd {

namespace {

using json = nlohmann::json;

// A SAX handler that builds the document itself, so that it sees every key as it arrives (to reject
// duplicates, which nlohmann's own DOM builder overwrites) and knows the path of the value being
// read when the lexer fails (nlohmann's messages give only a byte position).
class StrictBuilder final : public nlohmann::json_sax<json> {
public:
    StrictBuilder(std::string_view text, const std::string& source, const char* const& furthest)
        : text_(text), source_(source), furthest_(furthest) {}

    bool null() override { return put(json(nullptr)); }
    bool boolean(bool v) override { return put(json(v)); }
    bool number_integer(number_integer_t v) override { return put(json(v)); }
    bool number_unsigned(number_unsigned_t v) override { return put(json(v)); }
    bool number_float(number_float_t v, const string_t&) override { return put(json(v)); }
    bool string(string_t& v) override { return put(json(std::move(v))); }
    bool binary(binary_t&) override { return fail(0, "binary values are not JSON (expected text JSON)"); }
    bool start_object(std::size_t) override { return open(json::object()); }
    bool start_array(std::size_t) override { return open(json::array()); }
    bool end_object() override { return close(); }
    bool end_array() override { return close(); }

    bool key(string_t& k) override {
        Frame& top = frames_.back();
        if (top.value->contains(k)) {
            // Name the object that holds the key, then the key.
            top.key.clear();
            return fail(lastRead(), "field " + quotedKey(k) + " appears twice (expected each field once)");
        }
        top.key = k;
        (*top.value)[k] = nullptr;  // placeholder: the next put() fills it, and a repeat is seen above
        return true;
    }

    bool parse_error(std::size_t position, const std::string& lastToken, const nlohmann::detail::exception& ex) override {
        // 406: the lexer read a number whose value overflows; point at its first character.
        if (ex.id == 406)
            return fail(position - std::min(position, lastToken.size()), lastToken + " does not fit a double (expected a finite number)");
        // nlohmann: "[json.exception.parse_error.101] parse error at line 1, column 5: syntax error while ..."
        std::string what = ex.what();
        if (const auto col = what.find("column "); col != std::string::npos)
            if (const auto colon = what.find(": ", col); colon != std::string::npos) what = what.substr(colon + 2);
        if (const auto bracket = what.find("] "); what.rfind("[json.exception", 0) == 0 && bracket != std::string::npos)
            what = what.substr(bracket + 2);
        // `position` counts the byte the lexer stopped on; point at that byte, not after it.
        return fail(position - std::min<std::size_t>(position, 1), "not valid JSON: " + what);
    }

    json takeRoot() { return std::move(root_); }
    const std::string& error() const { return error_; }

private:
    struct Frame {
        json* value = nullptr;
        std::string key;  // objects: the key whose value is being read
    };

    bool put(json v) {
        if (frames_.empty()) {
            root_ = std::move(v);
            return true;
        }
        Frame& top = frames_.back();
        if (top.value->is_array()) top.value->push_back(std::move(v));
        else (*top.value)[top.key] = std::move(v);
        return true;
    }

    bool open(json empty) {
        if (frames_.size() >= kMaxJsonDepth)
            return fail(lastRead(), "nested deeper than " + std::to_string(kMaxJsonDepth) + " levels (expected a flat data file)");
        put(std::move(empty));
        json* child = &root_;
        if (!frames_.empty()) {
            Frame& top = frames_.back();
            child = top.value->is_array() ? &top.value->back() : &(*top.value)[top.key];
        }
        frames_.push_back({child, {}});
        return true;
    }

    bool close() {
        frames_.pop_back();
        return true;
    }

    // The last byte the lexer has read: the closing quote of a repeated key, the '[' or '{' too deep.
    std::size_t lastRead() const {
        const auto n = static_cast<std::size_t>(furthest_ - text_.data());
        return n - std::min<std::size_t>(n, 1);
    }

    // The path of the value being read: `[2].points[0]`, `keyboard.steer_rate`; empty at the top.
    std::string path() const {
        std::string p;
        // Deep paths keep their first and last levels: "[0][0][0]...[0][0]" says enough.
        constexpr std::size_t kEnds = 4;
        for (std::size_t i = 0; i < frames_.size(); ++i) {
            if (frames_.size() > 3 * kEnds && i >= kEnds && i + kEnds < frames_.size()) {
                if (i == kEnds) p += "...";
                continue;
            }
            const Frame& f = frames_[i];
            const bool top = i + 1 == frames_.size();
            if (f.value->is_array()) {
                // A frame below the top is inside its last element; the top is reading its next one.
                // (Appended piece by piece: GCC 12 warns falsely about "[" + std::to_string(n).)
                const std::size_t n = f.value->size();
                p += '[';
                p += std::to_string(top ? n : n - 1);
                p += ']';
            } else if (!f.key.empty()) {
                if (!p.empty()) p += '.';
                p += printable(f.key);
            }
        }
        return p;
    }

    bool fail(std::size_t position, const std::string& what) {
        // Byte position -> 1-based line and column, as an editor shows them.
        std::size_t line = 1, column = 1;
        const std::size_t end = std::min(position, text_.size());
        for (std::size_t i = 0; i < end; ++i) {
            if (text_[i] == '\n') {
                ++line;
                column = 1;
            } else {
                ++column;
            }
        }
        const std::string at = "line " + std::to_string(line) + ", column " + std::to_string(column);
        const std::string p = path();
        error_ = source_ + ": " + (p.empty() ? at : p + " (" + at + ")") + ": " + what;
        return false;
    }

    std::string_view text_;
    const std::string& source_;
    json root_;
    std::vector<Frame> frames_;
    const char* const& furthest_;  // the furthest byte the lexer has read (CountingIterator)
    std::string error_;
};

// Hands nlohmann the text byte by byte and remembers how far it got, so that errors the handler finds
// (a repeated key, too deep) have a line and column too: the SAX calls carry no position.
struct CountingIterator {
    using iterator_category = std::forward_iterator_tag;
    using value_type = char;
    using difference_type = std::ptrdiff_t;
    using pointer = const char*;
    using reference = const char&;

    const char* at = nullptr;
    const char** furthest = nullptr;

    reference operator*() const { return *at; }
    CountingIterator& operator++() {
        ++at;
        if (at > *furthest) *furthest = at;
        return *this;
    }
    CountingIterator operator++(int) {
        CountingIterator old = *this;
        ++*this;
        return old;
    }
    bool operator==(const CountingIterator& o) const { return at == o.at; }
};

}  // namespace

std::string quotedKey(std::string_view key) {
    std::string out(1, '\'');  // built in place: GCC 12 warns falsely (-Wrestrict) about "'" + std::string
    out += printable(key);
    out += '\'';
    return out;
}

std::expected<json, std::string> parseJson(std::string_view text, const std::string& source) {
    try {
        const char* furthest = text.data();
        StrictBuilder builder(text, source, furthest);
        const CountingIterator first{text.data(), &furthest};
        const CountingIterator last{text.data() + text.size(), &furthest};
        const bool ok = json::sax_parse(first, last, &builder, json::input_format_t::json,
                                        /*strict=*/true, /*ignore_comments=*/false);
        if (!ok) return std::unexpected(builder.error().empty() ? source + ": not valid JSON" : builder.error());
        return builder.takeRoot();
    } catch (const std::exception& e) {
        // Only allocation failure can get here; say so in one line rather than let it escape.
        return std::unexpected(source + ": cannot be read as JSON (" + std::string(e.what()) + ")");
    }
}

std::expected<json, std::string> readJsonFile(const std::filesystem::path& file, std::string_view whyNot) {
    const auto text = readTextFile(file, whyNot);
    if (!text) return std::unexpected(text.error());
    return parseJson(*text, file.string());
}

}  // namespace hd
