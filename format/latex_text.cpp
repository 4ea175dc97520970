#include "latex_text.hpp"

namespace levels {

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
            // OT1 text fonts have no |, < or > (they print other glyphs): take them from math
            case '|': out += "$|$"; break;
            case '<': out += "$<$"; break;
            case '>': out += "$>$"; break;
            default: out += c;
        }
    }
    return out;
}

}  // namespace levels
