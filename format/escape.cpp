#include "escape.hpp"

#include <cstdio>

#include "message_text.hpp"

namespace levels {

namespace {

// Length of the valid UTF-8 sequence at text[i] (1 to 4), or 0 if the bytes there are not one
// (overlong forms, surrogates and code points above U+10FFFF are invalid, RFC 3629).
std::size_t utf8_length(std::string_view text, std::size_t i) {
    const auto byte = [&](std::size_t k) { return static_cast<unsigned char>(text[k]); };
    const unsigned char lead = byte(i);
    if (lead < 0x80) return 1;
    std::size_t length = 0;
    unsigned long code = 0;
    if (lead >= 0xC2 && lead <= 0xDF) {
        length = 2;
        code = lead & 0x1F;
    } else if (lead >= 0xE0 && lead <= 0xEF) {
        length = 3;
        code = lead & 0x0F;
    } else if (lead >= 0xF0 && lead <= 0xF4) {
        length = 4;
        code = lead & 0x07;
    } else {
        return 0;
    }
    if (i + length > text.size()) return 0;
    for (std::size_t k = 1; k < length; ++k) {
        if ((byte(i + k) & 0xC0) != 0x80) return 0;
        code = (code << 6) | (byte(i + k) & 0x3F);
    }
    if ((length == 3 && code < 0x800) || (length == 4 && code < 0x10000) || code > 0x10FFFF ||
        (code >= 0xD800 && code <= 0xDFFF))
        return 0;
    return length;
}

std::string u_escape(unsigned value) {
    char buffer[8];
    std::snprintf(buffer, sizeof buffer, "\\u%04x", value);
    return buffer;
}

}  // namespace

std::string json_string(std::string_view text) {
    std::string out = "\"";
    out.reserve(text.size() + 2);
    for (std::size_t i = 0; i < text.size();) {
        const auto byte = static_cast<unsigned char>(text[i]);
        const std::size_t length = utf8_length(text, i);
        if (length == 0) {
            out += u_escape(byte);  // Latin-1 reading of a stray byte
            ++i;
        } else if (length > 1) {
            out.append(text.substr(i, length));
            i += length;
        } else {
            if (byte == '"' || byte == '\\') {
                out += '\\';
                out += static_cast<char>(byte);
            } else if (byte < 0x20 || byte == 0x7f) {
                out += u_escape(byte);
            } else {
                out += static_cast<char>(byte);
            }
            ++i;
        }
    }
    return out + "\"";
}

std::string markdown_cell(std::string_view text) {
    std::string out;
    for (const char c : without_line_breaks(text)) {
        switch (c) {
            case '|': out += "\\|"; break;
            case '<': out += "&lt;"; break;
            case '>': out += "&gt;"; break;
            case '&': out += "&amp;"; break;
            case '\t': out += ' '; break;
            default: out += c;
        }
    }
    return out;
}

std::string html_comment(std::string_view text) {
    // HTML (WHATWG, "comments"): the text must not contain "-->", "--!>" or "<!--", nor start with
    // ">" or "->", nor end with "<!-". Each such '>' or '<' becomes its entity; "--" alone is
    // allowed, so that a command line in the comment keeps its options as written.
    const std::string line = one_line(text);
    std::string out;
    for (std::size_t i = 0; i < line.size(); ++i) {
        const char c = line[i];
        const bool closes = c == '>' && (i == 0 || (i >= 2 && line.compare(i - 2, 2, "--") == 0) ||
                                         (i >= 3 && line.compare(i - 3, 3, "--!") == 0) ||
                                         (i == 1 && line[0] == '-'));
        const bool opens = c == '<' && (line.compare(i, 4, "<!--") == 0 || line.compare(i, std::string::npos, "<!-") == 0);
        if (closes)
            out += "&gt;";
        else if (opens)
            out += "&lt;";
        else
            out += c;
    }
    return out;
}

std::string html_text(std::string_view text) {
    std::string out;
    out.reserve(text.size());
    for (const char c : text) {
        switch (c) {
            case '&': out += "&amp;"; break;
            case '<': out += "&lt;"; break;
            case '>': out += "&gt;"; break;
            case '"': out += "&quot;"; break;
            case '\'': out += "&#39;"; break;
            default: out += c;
        }
    }
    return out;
}

std::string latex_comment(std::string_view text) { return one_line(text); }

std::string shell_word(std::string_view text) {
    const std::string line = one_line(text);
    const bool plain = !line.empty() && line.find_first_not_of("abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMNOPQRSTUVWXYZ"
                                                               "0123456789_-+=.,/:@%") == std::string::npos;
    if (plain) return line;
    std::string out = "'";
    for (const char c : line) {
        if (c == '\'')
            out += "'\\''";
        else
            out += c;
    }
    return out + "'";
}

std::string latex_escape(const std::string& text) {
    std::string out;
    for (const char c : text) {
        switch (c) {
            case '\\': out += "\\textbackslash{}"; break;
            case '_': out += "\\_"; break;
            case '%': out += "\\%"; break;
            case '&': out += "\\&"; break;
            case '#': out += "\\#"; break;
            case '$': out += "\\$"; break;
            case '{': out += "\\{"; break;
            case '}': out += "\\}"; break;
            case '^': out += "\\^{}"; break;
            case '~': out += "\\~{}"; break;
            case '|': out += "$|$"; break;
            case '<': out += "$<$"; break;
            case '>': out += "$>$"; break;
            default: out += c;
        }
    }
    return out;
}

}  // namespace levels
