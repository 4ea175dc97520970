#include "three_way.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "report_number.hpp"
#include "errors.hpp"
#include "options.hpp"
#include "rre/orders.hpp"
#include "solver/names.hpp"

namespace report {

namespace {

TriangleKey parse_key(const std::string& text, const std::string& option) {
    TriangleKey key;
    const std::size_t a = text.find(':'), b = text.find(':', a == std::string::npos ? a : a + 1);
    if (a != std::string::npos && b != std::string::npos) {
        key.case_ = text.substr(0, a);
        key.var = text.substr(a + 1, b - a - 1);
        key.orders = text.substr(b + 1);
    }
    if (!sph::parse_heat_case(key.case_) || (key.var != "mid" && key.var != "mean") || !rre::parse_orders(key.orders))
        throw levels::UsageError(option + " '" + text + "': the key must be CASE:VAR:ORDERS, e.g. I:mid:known");
    return key;
}

void bind_files(const std::vector<std::string>& given, const std::string& option, bool triangle,
          std::map<std::string, std::string>& files) {
    for (const std::string& item : given) {
        auto [key, file] = cli::parse_binding(option, item,
                                              triangle ? "KEY=FILE, e.g. I:mid:known=data/rre/case1_cubic_mid_known.txt"
                                                       : "KEY=FILE, e.g. I=data/solver/case1_cubic.txt");
        if (triangle) key = parse_key(key, option).text();
        else if (!sph::parse_heat_case(key))
            throw levels::UsageError(option + " '" + item + "': the key must be I, II or III");
        if (!files.emplace(key, file).second)
            throw levels::UsageError(option + " " + key + " is given twice");
    }
}

const std::string& file_for(const std::map<std::string, std::string>& files, const std::string& key,
                            const std::string& option) {
    const auto found = files.find(key);
    if (found == files.end()) throw levels::UsageError("needs " + option + " " + key + "=FILE (see --help)");
    return found->second;
}

}  // namespace

void ThreeWayInputs::declare(cli::Options& options) {
    options.texts("rre", rre_, "CASE:VAR:ORDERS=FILE", "our rre output of case CASE, psi_VAR, ORDERS orders (repeatable)")
        .texts("exact-rre", exact_rre_, "CASE:VAR:ORDERS=FILE", "rre output of the exact reference levels (repeatable)")
        .texts("levels", levels_, "CASE=FILE", "our levels file of case CASE (repeatable)")
        .texts("exact-levels", exact_levels_, "CASE=FILE", "the exact reference levels of case CASE (repeatable)");
}

void ThreeWayInputs::check() {
    bind_files(rre_, "--rre", true, rre_files_);
    bind_files(exact_rre_, "--exact-rre", true, exact_rre_files_);
    bind_files(levels_, "--levels", false, levels_files_);
    bind_files(exact_levels_, "--exact-levels", false, exact_levels_files_);
}

std::string ThreeWayInputs::provenance() const {
    std::string text;
    for (const auto& [option, list] : {std::make_pair("--rre", &rre_), std::make_pair("--exact-rre", &exact_rre_),
                                       std::make_pair("--levels", &levels_),
                                       std::make_pair("--exact-levels", &exact_levels_)})
        for (const auto& item : *list) text += std::string(text.empty() ? "" : " ") + option + " " + item;
    return text;
}

bool ThreeWayInputs::has_ours(const TriangleKey& key) const { return rre_files_.count(key.text()) > 0; }

const RreOutput& ThreeWayInputs::ours(const TriangleKey& key) const {
    const std::string& path = file_for(rre_files_, key.text(), "--rre");
    auto& slot = rre_cache_["ours " + key.text()];
    if (!slot) slot = std::make_unique<RreOutput>(RreOutput::read(path));
    return *slot;
}

const RreOutput& ThreeWayInputs::exact(const TriangleKey& key) const {
    const std::string& path = file_for(exact_rre_files_, key.text(), "--exact-rre");
    auto& slot = rre_cache_["exact " + key.text()];
    if (!slot) slot = std::make_unique<RreOutput>(RreOutput::read(path));
    return *slot;
}

const Table& ThreeWayInputs::levels(const std::string& case_) const {
    const std::string& path = file_for(levels_files_, case_, "--levels");
    auto& slot = table_cache_["ours " + case_];
    if (!slot) slot = std::make_unique<Table>(read_table(path));
    return *slot;
}

const Table& ThreeWayInputs::exact_levels(const std::string& case_) const {
    const std::string& path = file_for(exact_levels_files_, case_, "--exact-levels");
    auto& slot = table_cache_["exact " + case_];
    if (!slot) slot = std::make_unique<Table>(read_table(path));
    return *slot;
}

const RoundoffBound& ThreeWayInputs::bound(const TriangleKey& key) const {
    auto& slot = bound_cache_[key.text()];
    if (!slot) {
        const std::string column = "psi_" + key.var;
        const auto departures = level_departures(levels(key.case_), exact_levels(key.case_), column);
        const Table& exact = exact_levels(key.case_);
        const Number psi = to_long_double(decimal_or_throw(exact.cell(0, "exact_" + key.var), exact.source));
        slot = std::make_unique<RoundoffBound>(this->exact(key), *rre::parse_orders(key.orders),
                                               departures, analytical_bound(psi));
    }
    return *slot;
}

std::pair<long, Number> ThreeWayInputs::largest_departure(const std::string& case_, const std::string& var) const {
    const auto departures = level_departures(levels(case_), exact_levels(case_), "psi_" + var);
    std::pair<long, Number> largest{0, -1};
    for (const auto& [Np, d] : departures)
        if (d > largest.second) largest = {Np, d};
    return largest;
}

namespace {

std::vector<OrderSample> up_to(std::vector<OrderSample> samples, long max_Np) {
    if (max_Np > 0)
        samples.erase(std::remove_if(samples.begin(), samples.end(), [&](const OrderSample& s) { return s.Np > max_Np; }),
                      samples.end());
    return samples;
}

// Each sample's u: our bound on the order at its cell (infinity where the bound has none).
void attach_spread(std::vector<OrderSample>& samples, const RoundoffBound& bound, const std::string& column) {
    for (OrderSample& s : samples) {
        const CellBound* b = bound.at(s.Np, s.m);
        const std::optional<Number> spread = b ? (column == "p_U" ? b->p_U : b->p_E) : std::nullopt;
        s.spread = spread ? *spread : std::numeric_limits<Number>::infinity();
    }
}

}  // namespace

std::vector<OrderSample> exact_samples(const RreOutput& exact, const RoundoffBound& bound, const std::string& column,
                                       long max_Np, const OrderCriterion& criterion) {
    const std::vector<OrderSample> plain = order_samples(exact, column);
    std::vector<OrderSample> samples = plain;
    attach_spread(samples, bound, column);
    attach_drift(samples, plain, criterion);  // the limit from every reference level
    return up_to(samples, max_Np);
}

std::vector<OrderSample> measured_samples(const RreOutput& ours, const RreOutput& exact, const RoundoffBound& bound,
                                          const std::string& column, long max_Np, const OrderCriterion& criterion) {
    std::vector<OrderSample> samples = order_samples(ours, column);
    attach_spread(samples, bound, column);
    attach_drift(samples, order_samples(exact, column), criterion);
    return up_to(samples, max_Np);
}

std::vector<OrderSample> arithmetic_samples(const RreOutput& exact, const std::string& column, long max_Np,
                                            const OrderCriterion& criterion) {
    const std::vector<OrderSample> plain = order_samples(exact, column);
    std::vector<OrderSample> samples = plain;
    attach_drift(samples, plain, criterion);
    return up_to(samples, max_Np);
}

SetComparison compare_sets(const RreOutput& ours, const RreOutput& exact, const RoundoffBound& bound,
                           const std::string& column, const OrderCriterion& criterion, long max_Np) {
    const std::vector<OrderSample> ours_samples = measured_samples(ours, exact, bound, column, max_Np, criterion);
    const std::vector<OrderSample> exact_spread = exact_samples(exact, bound, column, max_Np, criterion);
    const std::vector<OrderSample> exact_plain = arithmetic_samples(exact, column, max_Np, criterion);
    const int top = std::max(ours.max_m(), exact.max_m());
    SetComparison result;
    // Ours as measured: under a fixed tolerance without its spread, as the tolerance reading has it.
    std::vector<OrderSample> ours_read = ours_samples;
    if (criterion.tolerance)
        for (OrderSample& s : ours_read) s.spread = 0;
    result.ours = obtained_orders(ours_read, top, criterion);
    result.guaranteed = obtained_orders(exact_spread, top, criterion, HitRule::guaranteed);
    result.possible = obtained_orders(exact_spread, top, criterion, HitRule::possible);
    result.arithmetic = obtained_orders(exact_plain, top, criterion);
    return result;
}

const RreCell* best_guaranteed_cell(const RreOutput& exact, const RoundoffBound& bound, long max_Np) {
    const RreCell* best = nullptr;
    Number smallest = 0;
    for (const RreCell& c : exact.cells()) {  // by level (coarse first), then m: ties keep the first
        if (max_Np > 0 && c.Np > max_Np) continue;
        const CellBound* b = bound.at(c.Np, c.m);
        if (!c.abs_error || !b || !std::isfinite(b->error)) continue;
        const Number g = *c.abs_error + b->error;
        if (!best || g < smallest) {
            best = &c;
            smallest = g;
        }
    }
    return best;
}

std::optional<Number> exact_order(const RreOutput& exact, long Np, int m, const std::string& column) {
    const RreCell* c = exact.find(Np, m);
    if (!c) return std::nullopt;
    return column == "p_U" ? c->p_U : c->p_E;
}

}  // namespace report
