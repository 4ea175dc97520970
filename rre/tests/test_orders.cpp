// The names of the two order modes (orders.hpp), shared by rre's --orders and the report's
// triangle keys: "known" and "apparent", as docs/levels-format.md spells them (--orders known|apparent).
#include <catch2/catch.hpp>

#include <string>

#include "orders.hpp"

TEST_CASE("orders: known and apparent name the two modes and read back", "[orders]") {
    CHECK(std::string(rre::orders_name(rre::Orders::known)) == "known");
    CHECK(std::string(rre::orders_name(rre::Orders::apparent)) == "apparent");
    for (const rre::Orders orders : {rre::Orders::known, rre::Orders::apparent})
        CHECK(rre::parse_orders(rre::orders_name(orders)) == orders);
    for (const char* other : {"", "Known", "apparent ", "effective", "p_U"}) CHECK_FALSE(rre::parse_orders(other));
}
