// The two ways of choosing the order each Richardson step removes (da Silva et al. 2022): known
// orders p_m = p0 + m dp (Eq. 33-34) or the apparent orders p_U of the data (Eq. 35-36), and their
// names as the command line (--orders) and the report's keys spell them. Its own header so that
// the program's light interface (rre_app.hpp) and the report tools can name it.
#pragma once

#include <optional>
#include <string_view>

namespace rre {

enum class Orders { known, apparent };

inline const char* orders_name(Orders orders) { return orders == Orders::known ? "known" : "apparent"; }

// "known" or "apparent"; nullopt for anything else.
inline std::optional<Orders> parse_orders(std::string_view name) {
    for (const Orders orders : {Orders::known, Orders::apparent})
        if (name == orders_name(orders)) return orders;
    return std::nullopt;
}

}  // namespace rre
