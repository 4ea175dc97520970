// Escaping for every output format the project writes, in one place: each writer quotes its text
// through these functions and no other, so that a file name, a column name or a copied comment
// line cannot add a cell, end a comment or run as code in any of them.
#pragma once

#include <string>
#include <string_view>

namespace levels {

// Text in LaTeX, the escape of every generated .tex file (rre --gci, the tables, the ledger, the
// numbers, the benchmark's report): TeX's special characters escaped, and |, < and > taken from
// math mode, since OT1 text fonts have no such glyphs and print others in their place.
std::string latex_escape(const std::string& text);

// A JSON string literal, quotes included. Valid UTF-8 is kept as it is; a byte that is not part of
// a valid UTF-8 sequence is taken as Latin-1 and written as \u00XX, so that the result is always
// valid JSON (RFC 8259) whatever bytes a file name or a comment holds. Control characters as \uXXXX.
std::string json_string(std::string_view text);

// A cell of a GitHub-flavoured Markdown table: one line (without_line_breaks), '|' as '\|' (which
// GFM needs inside code spans too), and '<' '>' '&' as HTML entities so that no tag is formed.
std::string markdown_cell(std::string_view text);

// Text inside an HTML (or Markdown) comment <!-- ... -->: one line, and the '>' of "-->" or "--!>"
// (and a leading ">" or "->") and the '<' of "<!--" as entities, so that nothing in it ends the
// comment or opens another; "--" alone stays (HTML allows it), so that options read as written.
std::string html_comment(std::string_view text);

// Text in HTML element content or a double-quoted attribute: & < > " ' as entities, line breaks
// kept as they are (the caller decides where lines go).
std::string html_text(std::string_view text);

// A LaTeX comment line's text ("% " + latex_comment(x)): one line, so that nothing after a newline
// in a file name becomes live LaTeX.
std::string latex_comment(std::string_view text);

// An argument of a shell command line, written so that it can be pasted back as it is: unchanged
// when it holds only characters no shell treats specially, else in single quotes ('\'' for a
// quote), with control characters written as in one_line (the command then names the file in a
// readable form; such names are best renamed).
std::string shell_word(std::string_view text);

}  // namespace levels
