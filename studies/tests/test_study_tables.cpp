// The tables study_summary writes (study_tables.hpp), on a small triangle written by hand: every
// expected cell is read off the rows below, or computed another way (the Crank-Nicolson floor in
// long double from its closed form).
#include <catch2/catch.hpp>

#include <cmath>
#include <string>
#include <vector>

#include "errors.hpp"
#include "pipeline.hpp"
#include "study_tables.hpp"

namespace {

// Two levels of an rre output: the smallest |E| is 1e-3 at Np 8 and 4e-9 at Np 16; the ok cells
// have p_E 2.1 (m = 0, Np 16) and 3.9 (m = 1, Np 16); the one roundoff cell is Np 16, m = 2.
const char* table_sample =
    "# rre --var psi_mid --orders known --p0 2 --dp 2 --exact-column exact_mid x.txt; type float128; digits 36\n"
    "Np h m value p_U psi_inf U error abs_error p_E diagnosis\n"
    "8 1.25e-01 0 1.0 NA NA NA 1e-3 1e-3 NA NA\n"
    "16 6.25e-02 0 1.0 2.0 NA NA 2.5e-4 2.5e-4 2.1 ok\n"
    "16 6.25e-02 1 1.0 NA NA NA 1e-6 1e-6 3.9 ok\n"
    "16 6.25e-02 2 1.0 NA NA NA 4e-9 4e-9 NA roundoff\n";

// The value of `key` in a key/value table's text, read off its row.
std::string value_of(const std::string& text, const std::string& key) {
    const std::size_t at = text.find("\n" + key + " ");
    if (at == std::string::npos) return "(no such key)";
    const std::size_t start = text.find_first_not_of(' ', at + 1 + key.size());
    return text.substr(start, text.find('\n', start) - start);
}

std::vector<studies::LabelledTriangle> sample_triangles() {
    return {{"a", "a.txt", studies_test::triangle_of(studies_test::parse_levels(table_sample, "a.txt"))}};
}

}  // namespace

TEST_CASE("study tables: floors and cells are the triangle's rows", "[studies][tables]") {
    const auto triangles = sample_triangles();
    CHECK(studies::floors_table("study_summary floors a=a.txt", triangles).text() ==
          "# study_summary floors a=a.txt\n"
          "# per level, the smallest |E| over every extrapolation m (the best the level offers)\n"
          "Np  a\n"
          "8   1.000000e-03\n"
          "16  4.000000e-09\n");
    const std::string column1 = studies::cells_table("p", triangles, false, 1).text();
    CHECK(column1 == "# p\n"
                     "label  m  Np  abs_error     p_E           p_U  diagnosis\n"
                     "a      1  16  1.000000e-06  3.900000e+00  NA   ok\n");
    CHECK_THROWS_AS(studies::cells_table("p", triangles, true, 32), levels::InputError);
}

TEST_CASE("study tables: orders and the triangle summary", "[studies][tables]") {
    const auto triangles = sample_triangles();
    // m = 0: the only ok p_E is 2.1; m = 1: 3.9; m = 2 has no ok cell.
    const std::string orders = studies::orders_table("p", triangles, 2, 2).text();
    CHECK(orders.find("0  2.000000e+00  2.100000e+00\n") != std::string::npos);
    CHECK(orders.find("1  4.000000e+00  3.900000e+00\n") != std::string::npos);
    const std::string summary = studies::triangles_table("p", triangles, 2, 2).text();
    CHECK(value_of(summary, "a-onset-Np") == "16");
    CHECK(value_of(summary, "a-onset-m") == "2");
    CHECK(value_of(summary, "a-floor") == "1.000000e-06");  // the smallest |E| diagnosed ok
    CHECK(value_of(summary, "a-cells") == "4");
    CHECK(value_of(summary, "a-n-roundoff") == "1");
    CHECK(value_of(summary, "a-n-ok") == "2");
}

TEST_CASE("study tables: the Crank-Nicolson floor is |e^{-pi^2} - R^N|", "[studies][tables]") {
    // N = 4: dt = 1/4, R = (1 - pi^2/8)/(1 + pi^2/8), in long double from the closed form.
    const long double pi = 3.141592653589793238462643383279502884L;
    const long double z = pi * pi / 8, r = (1 - z) / (1 + z);
    const long double floor = std::fabs(std::exp(-pi * pi) - r * r * r * r);
    const long double printed = std::stold(value_of(studies::cn_floor_table("p", 4).text(), "floor-mid"));
    CHECK(std::fabs(printed - floor) <= 1e-6L * floor);  // number_text prints 7 digits
}
