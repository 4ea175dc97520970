// The structured option values every program shares: ranges A:B, bindings KEY=FILE, whole
// numbers. Each accepted text and its parts are read off the text itself.
#include <catch2/catch.hpp>

#include <string>
#include <utility>

#include "errors.hpp"
#include "options.hpp"

TEST_CASE("parse_range reads A:B with two whole numbers and nothing else", "[cli]") {
    CHECK(cli::parse_range("--levels", "3:16") == std::pair<long, long>{3, 16});
    CHECK(cli::parse_range("--levels", "0:0") == std::pair<long, long>{0, 0});
    // The order of A and B is the caller's rule (the solver names the case in its message).
    CHECK(cli::parse_range("--levels", "16:3") == std::pair<long, long>{16, 3});
    for (const char* bad : {"3", "3:", ":16", "3:16:20", "-3:16", "+3:16", "3: 16", " 3:16", "3.0:16", "3:1e1", "a:b",
                            "", "3:99999999999999999999"}) {
        INFO("'" << bad << "'");
        CHECK_THROWS_AS(cli::parse_range("--levels", bad), levels::UsageError);
    }
    try {
        cli::parse_range("--steady-levels", "3-16");
        FAIL("no error");
    } catch (const levels::UsageError& error) {
        CHECK(std::string(error.what()).find("--steady-levels '3-16'") != std::string::npos);
    }
}

TEST_CASE("parse_binding splits KEY=FILE at the first '='", "[cli]") {
    CHECK(cli::parse_binding("--rre", "I:mid:known=data/x.txt", "KEY=FILE") ==
          std::pair<std::string, std::string>{"I:mid:known", "data/x.txt"});
    // A file name may hold '=' itself; only the first one separates.
    CHECK(cli::parse_binding("--input", "a=b=c", "NAME=FILE") == std::pair<std::string, std::string>{"a", "b=c"});
    for (const char* bad : {"=x", "a=", "a", ""}) {
        INFO("'" << bad << "'");
        CHECK_THROWS_AS(cli::parse_binding("--input", bad, "NAME=FILE"), levels::UsageError);
    }
    try {
        cli::parse_binding("--run", "levels.txt", "LEVELS=TIMING");
        FAIL("no error");
    } catch (const levels::UsageError& error) {
        CHECK(std::string(error.what()) == "--run 'levels.txt': expected LEVELS=TIMING");
    }
}

TEST_CASE("parse_integer is end-checked and bounded", "[cli]") {
    CHECK(cli::parse_integer("--max-m", "12", 0, 20) == 12);
    CHECK(cli::parse_integer("--offset", "-3", -5, 5) == -3);
    for (const char* bad : {"12x", "1e3", "", " 1", "21"}) {
        INFO("'" << bad << "'");
        CHECK_THROWS_AS(cli::parse_integer("--max-m", bad, 0, 20), levels::UsageError);
    }
}
