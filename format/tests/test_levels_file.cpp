#include <catch2/catch.hpp>

#include <sstream>

#include "levels_file.hpp"
#include "precision.hpp"

using levels::InputError;
using levels::read_levels;

namespace {
levels::LevelsTable parse(const std::string& text) {
    std::istringstream in(text);
    return read_levels(in, "t.levels");
}
std::string error_of(const std::string& text) {
    try {
        parse(text);
    } catch (const InputError& error) {
        return error.where_and_what();
    }
    return "no error";
}
}  // namespace

TEST_CASE("a well-formed levels file is read with comments, columns and rows", "[levels_file]") {
    const auto table = parse("# gen\n# columns: Np h v\n8 0.125 1.5\n\n16 0.0625 1.25\n");
    CHECK(table.comments == std::vector<std::string>{" gen"});
    CHECK(table.columns == std::vector<std::string>{"Np", "h", "v"});
    REQUIRE(table.rows.size() == 2);
    CHECK(table.row_lines == std::vector<long>{3, 5});
    const auto v = table.column<levels::float128>("v");
    CHECK(v[1] == levels::float128(5) / 4);
}

TEST_CASE("structural problems name the file and the line", "[levels_file]") {
    CHECK(error_of("") == "t.levels: empty input: expected a levels file");
    CHECK(error_of("# columns: a b\n") == "t.levels: header but no data rows");
    CHECK(error_of("# hello\n") == "t.levels: no header line naming the columns");
    CHECK(error_of("a b\n") == "t.levels: header but no data rows");
    CHECK(error_of("1 2\n") == "t.levels:1: a row of numbers where the header should be (start the table with a "
                                "line naming the columns, e.g. 'Np h psi_mid')");
    CHECK(error_of("a b\n# columns: a b\n1 2\n") == "t.levels:2: a second header ('# columns:' line)");
    CHECK(error_of("a b\n1 \"2\n") == "t.levels:2: a quoted cell is not closed (add the closing \")");
    CHECK(error_of("a a\n1 2\n") == "t.levels:1: column 'a' named twice");
    CHECK(error_of("# columns: a b c\n1 2 3\n4 5\n") == "t.levels:3: expected 3 columns, got 2");
    CHECK(error_of("# columns: a a\n1 2\n") == "t.levels:1: column 'a' named twice");
}

TEST_CASE("bad cells are reported when their column is read", "[levels_file]") {
    const auto table = parse("# columns: a b\n1 2\n3 nan\n");
    try {
        (void)table.column<double>("b");
        FAIL("expected an InputError");
    } catch (const InputError& error) {
        CHECK(error.where_and_what() == "t.levels:3: column 'b': 'nan': nan or inf is not allowed");
    }
    try {
        (void)table.column<double>("c");
        FAIL("expected an InputError");
    } catch (const InputError& error) {
        CHECK(error.where_and_what() == "t.levels: no column 'c' (columns are: a b)");
    }
}

TEST_CASE("a plain header line names the columns, as pandas, R and gnuplot expect", "[levels_file]") {
    const auto table = parse("# gen\n# note\nNp h v\n8 0.125 1.5\n16 0.0625 1.25\n");
    CHECK(table.comments == std::vector<std::string>{" gen", " note"});
    CHECK(table.columns == std::vector<std::string>{"Np", "h", "v"});
    CHECK(table.row_lines == std::vector<long>{4, 5});
}

TEST_CASE("quoted cells hold blanks, and a doubled quote stands for one", "[levels_file]") {
    const auto table = parse("id reason\nT1 \"a b\"\nT2 \"say \"\"x\"\"\"\nT3 \"\"\n");
    REQUIRE(table.rows.size() == 3);
    CHECK(table.rows[0][1] == "a b");
    CHECK(table.rows[1][1] == "say \"x\"");
    CHECK(table.rows[2][1] == "");
}

TEST_CASE("the writer produces what the reader reads", "[levels_file]") {
    levels::LevelsWriter writer("solver --case I; type float128; digits 36", {"Np", "h"});
    writer.row({"8", levels::format_real(levels::float128(1) / 8)});
    CHECK(writer.text() ==
          "# solver --case I; type float128; digits 36\nNp h\n8 1.25000000000000000000000000000000000e-01\n");
    const auto table = parse(writer.text());
    CHECK(table.column<levels::float128>("h")[0] == levels::float128(1) / 8);
}

TEST_CASE("cells with blanks or quotes are written quoted and read back unchanged", "[levels_file]") {
    levels::LevelsWriter writer("ledger", {"id", "reason"});
    writer.comment("a note");
    writer.row({"T1", "the paper's value, \"x\" 3"});
    writer.row({"T2", "NA"});
    CHECK(writer.text() == "# ledger\n# a note\nid reason\nT1 \"the paper's value, \"\"x\"\" 3\"\nT2 NA\n");
    const auto table = parse(writer.text());
    CHECK(table.rows[0][1] == "the paper's value, \"x\" 3");
    CHECK(table.comments == std::vector<std::string>{" ledger", " a note"});
}

TEST_CASE("csv and json carry the same cells", "[levels_file]") {
    levels::LevelsWriter writer("gen", {"Np", "v", "note"});
    writer.comment("c");
    writer.row({"8", "1.5e+00", "a,b"});
    writer.row({"16", "NA", "x"});
    CHECK(writer.render(levels::TableFormat::csv) == "# gen\n# c\nNp,v,note\n8,1.5e+00,\"a,b\"\n16,NA,x\n");
    // Records, one per row, each with the provenance and comments; NA is null.
    CHECK(writer.render(levels::TableFormat::json) ==
          "[\n  {\"#provenance\": \"gen\", \"#comments\": [\"c\"], \"Np\": \"8\", \"v\": \"1.5e+00\", \"note\": \"a,b\"},\n"
          "  {\"#provenance\": \"gen\", \"#comments\": [\"c\"], \"Np\": \"16\", \"v\": null, \"note\": \"x\"}\n]\n");
    // In a name column, NA is a name.
    levels::LevelsWriter named("gen", {"note"});
    named.name_columns({"note"});
    named.row({"NA"});
    CHECK(named.render(levels::TableFormat::json) == "[\n  {\"#provenance\": \"gen\", \"#comments\": [], \"note\": \"NA\"}\n]\n");
    CHECK(levels::parse_table_format("json") == levels::TableFormat::json);
    CHECK(!levels::parse_table_format("xml"));
}
