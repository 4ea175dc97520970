// The one table of case names (names.hpp), which the solver, the reference, the cross-check and
// the report's keys all use: the spellings are the command line's, as solver/README.md documents
// them (--case I|II|III).
#include <catch2/catch.hpp>

#include <string>

#include "names.hpp"

TEST_CASE("case names: I, II and III name the three cases and read back", "[names]") {
    CHECK(std::string(sph::heat_case_name(sph::HeatCase::I)) == "I");
    CHECK(std::string(sph::heat_case_name(sph::HeatCase::II)) == "II");
    CHECK(std::string(sph::heat_case_name(sph::HeatCase::III)) == "III");
    for (const sph::HeatCase which : {sph::HeatCase::I, sph::HeatCase::II, sph::HeatCase::III})
        CHECK(sph::parse_heat_case(sph::heat_case_name(which)) == which);
    // The tables number the cases 1, 2, 3.
    CHECK(std::string(sph::heat_case_name(3)) == "III");
    for (const char* other : {"", "i", "IV", "1", "III ", "case I"}) CHECK_FALSE(sph::parse_heat_case(other));
    CHECK(sph::is_steady(sph::HeatCase::II));
    CHECK_FALSE(sph::is_steady(sph::HeatCase::III));
}
