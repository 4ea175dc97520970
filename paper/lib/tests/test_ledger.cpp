// The ledger (ledger.hpp) on the committed data: our binary128 rre outputs (data/rre/) and rre on
// the 100-digit exact reference levels (data/reference/, written by the reference generator, which
// shares no code with the solver). The oracles are the paper's printed numbers and exact arithmetic
// read cell by cell from the reference files, not the ledger's own output.
#include <catch2/catch.hpp>

#include <cmath>
#include <map>
#include <string>
#include <vector>

#include "decimal.hpp"
#include "ledger.hpp"
#include "options.hpp"
#include "order_criterion.hpp"
#include "paper_values.hpp"
#include "three_way.hpp"

using report::Number;

namespace {

const std::string root = SPH_SOURCE_DIR;

report::ThreeWayInputs& inputs() {
    static report::ThreeWayInputs in;
    static bool ready = false;
    if (!ready) {
        std::vector<std::string> args;
        const char* names[] = {"I", "II", "III"};
        for (int c = 1; c <= 3; ++c) {
            for (const char* var : {"mid", "mean"})
                for (const char* orders : {"known", "apparent"}) {
                    const std::string key = std::string(names[c - 1]) + ":" + var + ":" + orders;
                    const std::string tail = std::string(var) + "_" + orders + ".txt";
                    args.insert(args.end(), {"--rre", key + "=" + root + "/data/rre/case" + std::to_string(c) + "_cubic_" + tail});
                    args.insert(args.end(), {"--exact-rre", key + "=" + root + "/data/reference/rre/case" + std::to_string(c) + "_" + tail});
                }
            args.insert(args.end(), {"--levels", std::string(names[c - 1]) + "=" + root + "/data/solver/case" + std::to_string(c) + "_cubic.txt"});
            args.insert(args.end(), {"--exact-levels", std::string(names[c - 1]) + "=" + root + "/data/reference/case" + std::to_string(c) + ".txt"});
        }
        cli::Options options("test", "", "");
        in.declare(options);
        options.parse(args);
        in.check();
        ready = true;
    }
    return in;
}

const std::vector<report::PaperValue>& values() {
    static const auto v = report::read_paper_values(root + "/paper/paper_values.txt");
    return v;
}

const std::vector<report::LedgerLine>& lines() {
    static const auto l = report::build_ledger(inputs(), values(), "paper_values.txt");
    return l;
}

const report::LedgerLine& line(const std::string& id) {
    for (const auto& l : lines())
        if (l.id == id) return l;
    FAIL("no ledger line " << id);
    return lines().front();
}

Number number(const std::string& text) { return report::to_long_double(report::decimal_or_throw(text, "test")); }

}  // namespace

TEST_CASE("ledger: the paper's own p_E of case III at Np = 2048, m = 7 is its round-off, 16.02", "[report][ledger]") {
    // The paper prints |E| = 3.39012100579407388383180429840280E-32 there (Table 5, Section 4.1);
    // the exact |E(1024, 7)| and |E(2048, 7)| come from the reference triangle's error column.
    const report::RreOutput& exact = inputs().exact({"III", "mid", "known"});
    const Number coarse = *exact.find(1024, 7)->abs_error, fine = *exact.find(2048, 7)->abs_error;
    const Number paper = std::log2(coarse / number("3.39012100579407388383180429840280E-32"));
    CHECK(std::fabs(paper - Number(1602) / 100) < Number(1) / 200);  // log2(2.2474e-27 / 3.39e-32) = 16.02
    bool found = false;
    for (const auto& o : report::paper_orders(inputs(), values()))
        if (o.case_ == "III" && o.var == "mid" && o.Np == 2048 && o.m == 7) {
            found = true;
            CHECK(std::fabs(o.paper - paper) < 1e-12L);
            CHECK(std::fabs(o.exact - std::log2(coarse / fine)) < 1e-9L);  // rre's p_E = Eq. 25 on the exact errors
            CHECK(o.verdict == report::Verdict::paper_roundoff);           // 16.02 vs 16.35: beyond our bound 1.9e-3
        }
    CHECK(found);
}

TEST_CASE("ledger: the order-16 lines are not 'differs', and T5.III's error is the paper's round-off", "[report][ledger]") {
    for (const char* id : {"A.order.highest", "C.unsteady.order", "T4.III.mid.p_E.k7", "T4.III.mid.p_E",
                           "T4.III.mean.p_E.k7", "T4.III.mean.p_E"})
        CHECK(line(id).verdict != report::Verdict::differs);
    CHECK(line("T5.III.abs_error").verdict == report::Verdict::paper_roundoff);
    CHECK(line("T5.III.value").verdict == report::Verdict::misprint);
    for (const char* id : {"C.steady.order", "T3.p_E", "T4.II.mean.p_E"})
        CHECK(line(id).verdict != report::Verdict::our_roundoff);
}

TEST_CASE("ledger: a set's exact column is the exact-arithmetic set over the reference levels", "[report][ledger]") {
    // Independent reading of the reference triangles: at each m the order the finest two p values
    // converge to (both within 1 of an even order, the finer nearer), while it does not decrease.
    for (const auto& l : lines()) {
        if (!l.is_set) continue;
        const bool t3 = l.table == "3";
        const std::string rest = t3 ? "II.mean." + l.id.substr(3) : l.id.substr(3);
        const std::string c = rest.substr(0, rest.find('.'));
        const std::string var = rest.find("mean") != std::string::npos ? "mean" : "mid";
        const bool p_U = rest.find("p_U") != std::string::npos;
        const report::RreOutput& exact = inputs().exact({c, var, p_U ? "apparent" : "known"});
        std::map<int, std::vector<Number>> by_m;  // by level, coarse first
        for (const auto& cell : exact.cells()) {
            const auto& p = p_U ? cell.p_U : cell.p_E;
            if (p) by_m[cell.m].push_back(*p);
        }
        std::string set;
        Number last = 0;
        for (int m = 0; by_m.count(m); ++m) {
            const auto& v = by_m[m];
            if (v.size() < 2) break;
            const Number P = 2 * std::round(v.back() / 2);
            const Number a = std::fabs(v.back() - P), b = std::fabs(v[v.size() - 2] - P);
            if (!(a < 1 && b < 1 && a <= b) || P < last) break;
            set += (set.empty() ? "" : ",") + std::to_string(static_cast<int>(P));
            last = P;
        }
        CHECK(l.exact == "{" + set + "}");
    }
}

TEST_CASE("ledger: counts - definitional apart, one defect per contradiction", "[report][ledger]") {
    // Oracle: the transcribed file itself (14 h values, 30 a-priori p_m, 6 level and particle counts).
    int definitional = 0;
    for (const auto& v : values())
        definitional += v.quantity == "h" || v.quantity == "p_m" || v.quantity == "level_count" || v.quantity == "particles_max";
    int flagged = 0;
    std::map<std::string, int> defects;
    for (const auto& l : lines()) {
        flagged += l.definitional;
        if (l.defect != "NA") ++defects[l.defect];
    }
    CHECK(definitional == 50);
    CHECK(flagged == definitional);
    // Table 1's extra cell; Table 5's rows II and III; the conclusions' swapped level counts.
    CHECK(defects.size() == 4);
    int touched = 0;
    for (const auto& [id, n] : defects) touched += n;
    CHECK(touched == 7);
}
