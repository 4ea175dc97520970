// The escaping functions every writer uses (escape.hpp). The expected strings are written from
// the formats' own rules: RFC 8259 (JSON strings), GitHub-flavoured Markdown's table cells, the
// WHATWG HTML comment syntax, POSIX sh single quotes.
#include <catch2/catch.hpp>

#include "escape.hpp"

TEST_CASE("json_string: valid UTF-8 kept, stray bytes as Latin-1 code points, controls escaped", "[escape]") {
    CHECK(levels::json_string("a\"b\\c") == "\"a\\\"b\\\\c\"");
    CHECK(levels::json_string("tab\there\nnew") == "\"tab\\u0009here\\u000anew\"");
    CHECK(levels::json_string("\x7f") == "\"\\u007f\"");
    // é in UTF-8 (C3 A9) is kept; é in Latin-1 (E9) alone is not UTF-8: \u00e9.
    CHECK(levels::json_string("caf\xC3\xA9") == "\"caf\xC3\xA9\"");
    CHECK(levels::json_string("caf\xE9") == "\"caf\\u00e9\"");
    // A lead byte without its continuation, an overlong form (C0 AF for '/'), a surrogate (ED A0 80).
    CHECK(levels::json_string("\xE2\x82") == "\"\\u00e2\\u0082\"");
    CHECK(levels::json_string("\xC0\xAF") == "\"\\u00c0\\u00af\"");
    CHECK(levels::json_string("\xED\xA0\x80") == "\"\\u00ed\\u00a0\\u0080\"");
    // A four-byte character (U+1F600) is valid.
    CHECK(levels::json_string("\xF0\x9F\x98\x80") == "\"\xF0\x9F\x98\x80\"");
}

TEST_CASE("markdown_cell: no new cell, no tag, one line", "[escape]") {
    CHECK(levels::markdown_cell("v|x") == "v\\|x");
    CHECK(levels::markdown_cell("<b>a & b</b>") == "&lt;b&gt;a &amp; b&lt;/b&gt;");
    CHECK(levels::markdown_cell("a\nb") == "a\\nb");
}

TEST_CASE("html_comment: nothing closes or opens a comment; options keep their dashes", "[escape]") {
    CHECK(levels::html_comment("rre --gci --var v") == "rre --gci --var v");
    CHECK(levels::html_comment("gen --> <b>x</b>") == "gen --&gt; <b>x</b>");
    CHECK(levels::html_comment("a --!> b") == "a --!&gt; b");
    CHECK(levels::html_comment("a <!-- b") == "a &lt;!-- b");
    CHECK(levels::html_comment(">x") == "&gt;x");
    CHECK(levels::html_comment("->x") == "-&gt;x");
    CHECK(levels::html_comment("x<!-") == "x&lt;!-");
    CHECK(levels::html_comment("file\nname") == "file\\nname");
}

TEST_CASE("html_text and latex_comment", "[escape]") {
    CHECK(levels::html_text("<a href=\"x\">T's & U</a>") == "&lt;a href=&quot;x&quot;&gt;T&#39;s &amp; U&lt;/a&gt;");
    CHECK(levels::latex_comment("x\n\\input{evil}.txt") == "x\\n\\input{evil}.txt");
}

// The expected strings follow the TeXbook's list of special characters (\ { } $ & # ^ _ % ~),
// written by hand: \textbackslash{}, \^{} and \~{} for the three without a one-character escape.
TEST_CASE("latex_escape: every TeX special character, and |, < and > from math", "[escape]") {
    CHECK(levels::latex_escape("psi_mid 50%") == "psi\\_mid 50\\%");
    CHECK(levels::latex_escape("a&b#c$d{e}") == "a\\&b\\#c\\$d\\{e\\}");
    CHECK(levels::latex_escape("x^2~y\\z") == "x\\^{}2\\~{}y\\textbackslash{}z");
    CHECK(levels::latex_escape("|p| < 1 > 0") == "$|$p$|$ $<$ 1 $>$ 0");
    CHECK(levels::latex_escape("\\input{evil}") == "\\textbackslash{}input\\{evil\\}");
}

TEST_CASE("shell_word: pasted back into sh, the same word", "[escape]") {
    CHECK(levels::shell_word("psi_mid") == "psi_mid");
    CHECK(levels::shell_word("data/solver/case1_cubic.txt") == "data/solver/case1_cubic.txt");
    CHECK(levels::shell_word("T [K]") == "'T [K]'");
    CHECK(levels::shell_word("it's") == "'it'\\''s'");
    CHECK(levels::shell_word("") == "''");
    CHECK(levels::shell_word("$HOME") == "'$HOME'");
    CHECK(levels::shell_word("a\\,b") == "'a\\,b'");
}
