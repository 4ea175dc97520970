// The reproduction ledger (ledger.hpp): the rules that set each paper number beside ours and
// exact arithmetic and give its verdict, and the ledger's outputs.
#include "ledger.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include "report_number.hpp"
#include "errors.hpp"
#include "layout.hpp"
#include "ledger_rules.hpp"

namespace report {

namespace {


using report::Decimal;
using Line = LedgerLine;
using report::Evidence;
using report::Number;
using report::PaperValue;
using report::PrintRule;
using report::Verdict;


std::string sci(Number x, int digits = 3) {
    if (!std::isfinite(x)) return "NA";
    char buffer[64];
    std::snprintf(buffer, sizeof buffer, "%.*Le", digits - 1, x);
    return buffer;
}

// A number shown with the paper's digits and three more (at most 36), cut.
std::string shown(const std::string& text, const std::string& paper) {
    if (!text.empty() && text.find_first_not_of("0123456789") == std::string::npos) return text;
    const auto d = report::parse_decimal(text);
    if (!d) return text.empty() ? "NA" : text;
    const auto p = report::parse_decimal(paper);
    std::size_t n = p && !p->zero ? p->digits.size() + 3 : 6;
    n = std::min<std::size_t>(std::max<std::size_t>(n, 4), 36);
    return report::scientific_truncated(*d, n, 'e');
}

std::string factor(const std::string& a, const std::string& b) {
    const auto x = report::parse_decimal(a), y = report::parse_decimal(b);
    if (!x || !y || y->zero) return "NA";
    return report::factor_text(report::to_long_double(*x) / report::to_long_double(*y));
}

Number departure(const std::string& a, const std::string& b) {
    return report::to_long_double(report::absolute(report::subtract(report::decimal_or_throw(a, "ours"),
                                                                    report::decimal_or_throw(b, "exact"))));
}

std::string number_reason(Verdict v, const Line& l, Number bound, Number dep) {
    const auto with = [](const std::string& name, const std::string& factor) {
        return factor == "NA" ? std::string() : name + " = " + factor;
    };
    const std::string p = with("paper/exact", l.paper_exact), o = with("ours/exact", l.ours_exact);
    switch (v) {
        case Verdict::reproduced: return "";
        case Verdict::our_roundoff:
            return "ours departs within our bound: " + (o.empty() ? "" : o + ", ") + "|ours - exact| = " + sci(dep) +
                   " <= " + sci(bound);
        case Verdict::paper_roundoff: {
            const auto f = report::parse_decimal(l.ours_exact);
            const Number x = f ? report::to_long_double(*f) : 1;
            // A factor of 2 or more: ours does not carry even the leading binary digit of the exact value.
            const bool far = x > 2 || x < Number(1) / 2;
            return "the paper departs from exact by more than our bound" + (p.empty() ? "" : " (" + p + ")") +
                   "; ours is within our bound " + sci(bound) + (o.empty() ? "" : " (" + o + ")") +
                   (far ? ": ours is round-off within the bound, not the exact value" : "");
        }
        case Verdict::both_roundoff:
            return "both depart, the paper within our bound " + sci(bound) + (p.empty() ? "" : ": " + p) +
                   (o.empty() ? "" : ", " + o);
        case Verdict::misprint: return "";
        case Verdict::differs: return "ours outside our bound: |ours - exact| = " + sci(dep) + " > " + sci(bound);
        case Verdict::pre_asymptotic: return "";
    }
    return "";
}

// One number: the three texts, the printing rule, our bound and departure.
Line number_line(const PaperValue& v, const std::string& ours, const std::string& exact, PrintRule rule, Number bound,
                 Number dep, const std::string& misprint, const std::string& where) {
    Line l;
    l.id = v.id;
    l.table = v.table;
    l.quantity = v.quantity;
    l.paper = v.paper;
    l.ours = shown(ours, v.paper);
    l.exact = shown(exact, v.paper);
    // Factors tell how far an error or a magnitude is off; for a value near its analytical one
    // they are 1 to many digits, and the reason gives the differences instead.
    const bool value = v.quantity == "value" || v.quantity == "exact";
    l.paper_exact = value ? "NA" : factor(v.paper, exact);
    l.ours_exact = value ? "NA" : factor(ours, exact);
    report::NumberCheck check{v.paper, ours, exact, rule, bound, dep, misprint};
    const Evidence e = report::number_evidence(check);
    l.verdict = report::decide(e);
    l.reason = l.verdict == Verdict::misprint ? misprint : number_reason(l.verdict, l, bound, dep);
    if (value && l.verdict != Verdict::reproduced && report::parse_decimal(v.paper))
        l.reason += (l.reason.empty() ? "" : "; ") + std::string("|paper - exact| = ") + sci(departure(v.paper, exact)) +
                    ", |ours - exact| = " + sci(dep);
    if (!where.empty()) l.reason = where + (l.reason.empty() ? "" : "; " + l.reason);
    return l;
}

int level_index(const report::RreOutput& t, long Np) {  // 1-based, the paper's g
    const auto& levels = t.levels();
    return static_cast<int>(std::find(levels.begin(), levels.end(), Np) - levels.begin()) + 1;
}

class Ledger {
public:
    Ledger(const report::ThreeWayInputs& inputs, const std::vector<PaperValue>& values, std::string paper_file,
           const report::OrderCriterion& criterion)
        : in_(inputs), values_(values), paper_file_(std::move(paper_file)), criterion_(criterion) {}

    std::vector<Line> build() {
        std::vector<Line> lines;
        for (std::size_t i = 0; i < values_.size(); ++i) {
            const PaperValue& v = values_[i];
            lines.push_back(line_for(v));
            // after the last element of an order set, the set's own line
            if ((v.table == "3" || v.table == "4") && (v.quantity == "p_U" || v.quantity == "p_E")) {
                bool last = true;
                for (std::size_t j = i + 1; j < values_.size() && last; ++j)
                    last = !(values_[j].table == v.table && values_[j].quantity == v.quantity && set_id(values_[j]) == set_id(v));
                if (last) lines.push_back(set_line(v));
            }
        }
        // One defect id per contradiction, in the order the ledger meets them.
        std::map<std::string, std::string> ids;
        for (Line& l : lines) {
            if (l.defect == "NA") continue;
            auto found = ids.find(l.defect);
            if (found == ids.end()) found = ids.emplace(l.defect, "D" + std::to_string(ids.size() + 1)).first;
            l.defect = found->second;
        }
        for (Line& l : lines)
            l.definitional = l.quantity == "h" || l.quantity == "p_m" || l.quantity == "level_count" ||
                             l.quantity == "particles_max";
        return lines;
    }

private:
    static std::string set_id(const PaperValue& v) {
        if (v.table == "3") return "T3." + v.quantity;
        const std::size_t k = v.id.rfind(".k");
        return k == std::string::npos ? v.id : v.id.substr(0, k);
    }

    report::TriangleKey key_of(const PaperValue& v, const std::string& orders) const {
        return {v.case_, v.var, orders};
    }

    // The paper's set of v's column, as printed (Table 3: up to its first NA).
    std::vector<Number> paper_set(const PaperValue& of) const {
        std::vector<std::pair<int, Number>> elements;
        for (const auto& v : values_) {
            if (v.table != of.table || v.quantity != of.quantity || set_id(v) != set_id(of)) continue;
            if (v.paper == "NA") continue;
            elements.push_back({std::stoi(v.m), report::to_long_double(report::decimal_or_throw(v.paper, v.id))});
        }
        std::sort(elements.begin(), elements.end());
        std::vector<Number> set;
        for (std::size_t k = 0; k < elements.size() && elements[k].first == static_cast<int>(k); ++k)
            set.push_back(elements[k].second);
        return set;
    }

    const report::SetComparison& sets(const report::TriangleKey& key, long max_Np = 0) const {
        const std::string name = key.text() + ":" + std::to_string(max_Np);
        auto found = sets_.find(name);
        if (found == sets_.end()) {
            const std::string column = report::order_column(key.orders);
            found = sets_.emplace(name, report::compare_sets(in_.ours(key), in_.exact(key), in_.bound(key), column,
                                                             criterion_, max_Np))
                        .first;
        }
        return found->second;
    }

    // Does exact arithmetic obtain the paper's element v, by the criterion? At the level the paper
    // ties it to, when it names one (its evidence there is judged as exact arithmetic has it, the
    // paper's own round-off being a matter of its numbers, not of the order); otherwise anywhere.
    bool element_possible(const PaperValue& v) const {
        if (v.paper == "NA") return true;
        const report::TriangleKey key = key_of(v, v.quantity == "p_U" ? "apparent" : "known");
        const Number P = report::to_long_double(report::decimal_or_throw(v.paper, v.id));
        const int m = std::stoi(v.m);
        const std::string column = report::order_column(key.orders);
        if (v.Np == "NA") {
            const std::vector<Number> a = sets(key).arithmetic_set();
            return static_cast<std::size_t>(m) < a.size() && a[m] == P;
        }
        const long Np = std::stol(v.Np);
        std::vector<report::OrderSample> at;
        for (const report::OrderSample& s : report::arithmetic_samples(in_.exact(key), column, 0, criterion_))
            if (s.Np == Np) at.push_back(s);
        return report::order_at(at, m, P, criterion_).obtained;
    }

    // The elements of v's set, in file order.
    std::vector<const PaperValue*> elements_of(const PaperValue& of) const {
        std::vector<const PaperValue*> out;
        for (const auto& v : values_)
            if (v.table == of.table && v.quantity == of.quantity && set_id(v) == set_id(of)) out.push_back(&v);
        return out;
    }

    // What decided our set at m, with the exact order there: "12.120 at Np = 2048 (exact 12.120)".
    std::string decided_at(const report::TriangleKey& key, int m, Number P, long at_Np = 0) const {
        const std::string column = report::order_column(key.orders);
        std::vector<report::OrderSample> samples =
            report::measured_samples(in_.ours(key), in_.exact(key), in_.bound(key), column, 0, criterion_);
        if (criterion_.tolerance)
            for (auto& s : samples) s.spread = 0;
        if (at_Np > 0)
            samples.erase(std::remove_if(samples.begin(), samples.end(), [&](const report::OrderSample& s) { return s.Np != at_Np; }),
                          samples.end());
        const report::OrderAtM e = report::order_at(samples, m, P, criterion_);
        if (!e.any_value) return "no " + column + " at m = " + std::to_string(m);
        const auto x = report::exact_order(in_.exact(key), e.decided_Np, m, column);
        std::string band;
        if (!criterion_.tolerance && std::isfinite(e.decided_drift))
            band = ", u = " + (std::isfinite(e.decided_spread) ? sci(e.decided_spread, 2) : std::string("unbounded")) +
                   ", d = " + report::fixed_text(e.decided_drift, 3);
        return "ours " + report::fixed_text(e.decided_value, 3) + " at Np = " + std::to_string(e.decided_Np) +
               " (exact " + (x ? report::fixed_text(*x, 3) : std::string("NA")) + band + ")";
    }

    // Where exact arithmetic first comes within the tolerance of P at m, with |E| and our bound there.
    std::string exact_hits(const report::TriangleKey& key, int m, Number P) const {
        const std::string column = report::order_column(key.orders);
        const report::OrderAtM e =
            report::order_at(report::arithmetic_samples(in_.exact(key), column, 0, criterion_), m, P, criterion_);
        if (!e.obtained) return "exact arithmetic does not obtain it at these levels";
        const long first = *std::min_element(e.hits.begin(), e.hits.end());
        const report::RreCell* c = in_.exact(key).find(first, m);
        const report::CellBound* b = in_.bound(key).at(first, m);
        std::string text = "exact arithmetic obtains it from Np = " + std::to_string(first);
        if (c && c->abs_error) text += ", where |E| = " + sci(*c->abs_error);
        if (b) text += " and our bound on it " + sci(b->error);
        return text;
    }

    // A: where paper and resolved part at m, does the order there rest on pre-asymptotic hits?
    static bool parts_pre_asymptotic(const report::SetComparison& s, const std::vector<Number>& p, std::size_t m) {
        if (m < s.guaranteed.size() && s.guaranteed[m].obtained) return s.guaranteed[m].pre_asymptotic;
        if (m < p.size() && m < s.arithmetic.size() && s.arithmetic[m].obtained) return s.arithmetic[m].pre_asymptotic;
        return false;
    }

    static std::size_t first_difference(const std::vector<Number>& a, const std::vector<Number>& b) {
        std::size_t m = 0;
        while (m < a.size() && m < b.size() && a[m] == b[m]) ++m;
        return m;
    }

    Line set_line(const PaperValue& v) const {
        const report::TriangleKey key = key_of(v, v.quantity == "p_U" ? "apparent" : "known");
        const report::SetComparison& s = sets(key);
        const std::vector<Number> p = paper_set(v), o = s.ours_set(), g = s.guaranteed_set(), x = s.possible_set(),
                                  a = s.arithmetic_set();
        Line l;
        l.id = set_id(v);
        l.table = v.table;
        l.quantity = v.quantity + "_set";
        l.is_set = true;
        l.paper = report::set_text(p);
        l.ours = report::set_text(o);
        l.exact = report::set_text(a);
        l.resolved = report::set_text(g);
        Evidence e = report::set_evidence(p, o, g, x);
        e.paper_possible = report::is_prefix(p, a);
        for (const PaperValue* element : elements_of(v))
            if (!element_possible(*element)) e.paper_possible = false;
        const std::size_t m = first_difference(p, g);
        e.pre_asymptotic = p != g && parts_pre_asymptotic(s, p, m);
        l.verdict = report::decide(e);
        l.reason = set_reason(l.verdict, key, p, o, g, a, s);
        if (v.table == "3") l.reason += "; Table 3 repeats Table 4's case II psi_mean row (" + l.id.substr(3) + ")";
        return l;
    }

    std::string set_reason(Verdict verdict, const report::TriangleKey& key, const std::vector<Number>& p,
                           const std::vector<Number>& o, const std::vector<Number>& g, const std::vector<Number>& a,
                           const report::SetComparison& s) const {
        const std::size_t m = first_difference(p, g);
        const auto at = [&](std::size_t k, Number P) { return decided_at(key, static_cast<int>(k), P); };
        switch (verdict) {
            case Verdict::reproduced: return "the paper, ours and the resolved set agree; exact arithmetic goes on to " +
                                             (a.empty() ? std::string("NA") : report::order_text(a.back()));
            case Verdict::pre_asymptotic:
                if (m < g.size())
                    return "the paper stops at m = " + std::to_string(m) + "; ours and the resolved set obtain " +
                           report::order_text(g[m]) + " there only at pre-asymptotic cells (" + at(m, g[m]) +
                           "): exact arithmetic itself is still drifting toward it";
                return "the paper's " + report::order_text(p[m]) + " at m = " + std::to_string(m) +
                       " rests on pre-asymptotic cells of exact arithmetic (" + at(m, p[m]) + ")";
            case Verdict::paper_roundoff:
                if (m < g.size())
                    return "the paper stops at m = " + std::to_string(m) + "; ours and the resolved set go on to " +
                           report::order_text(g.back()) + " (m = " + std::to_string(m) + ": " + at(m, g[m]) +
                           "): the paper's round-off cut it short";
                return "the paper's " + report::order_text(p[m]) + " at m = " + std::to_string(m) +
                       " is obtained by exact arithmetic but binary128 does not resolve it (" + at(m, p[m]) + ")";
            case Verdict::our_roundoff:
                return "ours departs within our bound (m = " + std::to_string(first_difference(o, g)) + ")";
            case Verdict::both_roundoff: return "ours " + report::set_text(o) + " and the paper depart within our bound";
            case Verdict::misprint: return "";
            case Verdict::differs: {
                if (!report::is_prefix(g, o) || !report::is_prefix(o, s.possible_set()))
                    return "ours " + report::set_text(o) + " is outside what our bound allows: resolved " +
                           report::set_text(g);
                const std::size_t k = first_difference(p, a);
                if (k >= p.size()) return "exact arithmetic obtains the paper's set, not at the level the paper names";
                return "exact arithmetic contradicts the paper's " + report::order_text(p[k]) + " at m = " +
                       std::to_string(k) + ": " + exact_hits(key, static_cast<int>(k), p[k]);
            }
        }
        return "";
    }

    Line element_line(const PaperValue& v) const {
        const report::TriangleKey key = key_of(v, v.quantity == "p_U" ? "apparent" : "known");
        const report::SetComparison& s = sets(key);
        const std::vector<Number> p = paper_set(v), o = s.ours_set(), g = s.guaranteed_set(), x = s.possible_set(),
                                  a = s.arithmetic_set();
        const std::size_t m = static_cast<std::size_t>(std::stoi(v.m));
        const auto text = [m](const std::vector<Number>& set) { return m < set.size() ? report::order_text(set[m]) : "NA"; };
        Line l;
        l.id = v.id;
        l.table = v.table;
        l.quantity = v.quantity;
        l.set_of = set_id(v);
        l.paper = v.paper;
        l.ours = text(o);
        l.exact = text(a);
        l.resolved = text(g);
        Evidence evidence = report::element_evidence(p, o, g, x, m);
        evidence.paper_possible = !(m < p.size()) || (m < a.size() && a[m] == p[m]);
        if (v.Np != "NA") evidence.paper_possible = element_possible(v);
        const bool same = (m < p.size()) == (m < g.size()) && (!(m < p.size()) || p[m] == g[m]);
        evidence.pre_asymptotic = !same && parts_pre_asymptotic(s, p, m);
        l.verdict = report::decide(evidence);
        const Number P = m < p.size() ? p[m] : (m < g.size() ? g[m] : criterion_.p0 + Number(m) * criterion_.dp);
        if (m < g.size() && s.guaranteed[m].pre_asymptotic)
            l.drift_note = "every hit pre-asymptotic (drift d > our bound u): " + decided_at(key, static_cast<int>(m), P);
        if (l.verdict != Verdict::reproduced)
            l.reason = decided_at(key, static_cast<int>(m), P) + "; resolved " + text(g) + ", exact " + text(a);
        if (l.verdict == Verdict::differs && m < p.size())
            l.reason = "exact arithmetic does not obtain the paper's " + report::order_text(p[m]) +
                       (v.Np != "NA" ? " at Np = " + v.Np + " (its text)" : std::string()) + ": " +
                       decided_at(key, static_cast<int>(m), p[m], v.Np != "NA" ? std::stol(v.Np) : 0) + "; " +
                       exact_hits(key, static_cast<int>(m), p[m]);
        if (v.Np != "NA" && m < p.size()) l.reason += (l.reason.empty() ? "" : "; ") + paper_evidence(v, key, static_cast<int>(m));
        return l;
    }

    // The paper's own p_E at the level it names, from its printed |E| (paper_orders).
    std::string paper_evidence(const PaperValue& v, const report::TriangleKey& key, int m) const {
        if (key.orders != "known") return "";
        for (const report::PaperOrder& o : report::paper_orders(in_, values_))
            if (o.case_ == key.case_ && o.var == key.var && o.m == m && o.Np == std::stol(v.Np))
                return "the paper's own p_E there " + report::fixed_text(o.paper, 2) + " (from |E| " + o.fine + " and " +
                       o.coarse + " at Np = " + std::to_string(o.Np / 2) + "), ours " + report::fixed_text(o.ours, 3) +
                       ", exact " + report::fixed_text(o.exact, 3) + " (by the round-off rule of the errors: " +
                       report::verdict_name(o.verdict) + ")";
        return "";
    }

    Line table1_line(const PaperValue& v) const {
        const report::TriangleKey key{"I", "mid", "known"};
        const report::RreOutput& ours = in_.ours(key);
        const report::RreOutput& exact = in_.exact(key);
        const long Np = std::stol(v.Np);
        if (v.quantity == "h") {
            Line l = number_line(v, ours.number_text(Np, 0, "h"), exact.number_text(Np, 0, "h"), PrintRule::truncated, 0,
                                 departure(ours.number_text(Np, 0, "h"), exact.number_text(Np, 0, "h")), "", "");
            l.Np = Np;
            return l;
        }
        const int m = std::stoi(v.m);
        if (!exact.find(Np, m)) {
            const int g = level_index(exact, Np);
            Line l;
            l.id = v.id;
            l.table = v.table;
            l.quantity = v.quantity;
            l.paper = v.paper;
            l.ours = l.exact = "NA";
            l.verdict = Verdict::misprint;
            l.defect = "T1 " + l.id;
            l.reason = "row g = " + std::to_string(g) + " holds m = 0.." + std::to_string(g - 1) +
                       "; the paper prints one value more, at m = " + std::to_string(m) + ", where no triangle has a cell";
            l.Np = Np;
            l.m = m;
            return l;
        }
        Line l = abs_error_line(v, key, Np, m, "");
        l.Np = Np;
        l.m = m;
        return l;
    }

    Line abs_error_line(const PaperValue& v, const report::TriangleKey& key, long Np, int m, const std::string& where,
                        const std::string& misprint = "") const {
        const std::string o = in_.ours(key).number_text(Np, m, "abs_error");
        const std::string e = in_.exact(key).number_text(Np, m, "abs_error");
        const report::CellBound* b = in_.bound(key).at(Np, m);
        return number_line(v, o, e, v.table == "5" ? PrintRule::truncated_or_rounded : PrintRule::truncated,
                           b ? b->error : 0, departure(o, e), misprint, where);
    }

    // Table 5: does the paper's own row hold together? |analytical - numerical| as printed beside
    // the printed error, at the resolution of the printed numerical solution.
    std::string table5_misprint(const PaperValue& v) const {
        const PaperValue* exact = nullptr;
        const PaperValue* value = nullptr;
        const PaperValue* error = nullptr;
        for (const auto& p : values_)
            if (p.table == "5" && p.case_ == v.case_) {
                if (p.quantity == "exact") exact = &p;
                if (p.quantity == "value") value = &p;
                if (p.quantity == "abs_error") error = &p;
            }
        if (!exact || !value || !error) return "";
        const Decimal a = report::decimal_or_throw(exact->paper, exact->id), n = report::decimal_or_throw(value->paper, value->id);
        const Decimal gap = report::absolute(report::subtract(a, n));
        const Decimal printed = report::decimal_or_throw(error->paper, error->id);
        Decimal ulp;
        ulp.zero = false;
        ulp.digits = "1";
        ulp.exponent = n.exponent - static_cast<int>(n.digits.size()) + 1;
        if (report::compare_magnitude(report::subtract(gap, printed), ulp) <= 0) return "";
        return "the paper's row is inconsistent: |analytical - numerical| = " +
               report::scientific_rounded(gap, 3, 'e') + " as printed, but the printed error is " +
               report::scientific_rounded(printed, 3, 'e');
    }

    Line table5_line(const PaperValue& v) const {
        const report::TriangleKey key{v.case_, "mid", "known"};
        if (v.quantity == "exact") {
            const std::string o = in_.levels(v.case_).cell(0, "exact_mid");
            const std::string e = in_.exact_levels(v.case_).cell(0, "exact_mid");
            const Number psi = report::to_long_double(report::decimal_or_throw(e, "exact_mid"));
            return number_line(v, o, e, PrintRule::truncated_or_rounded, report::analytical_bound(psi), departure(o, e), "",
                               "");
        }
        long Np = 0;
        int m = 0;
        std::string where;
        if (v.Np != "NA") {
            Np = std::stol(v.Np);
            m = std::stoi(v.m);
        } else {
            const report::RreCell* best = report::best_guaranteed_cell(in_.exact(key), in_.bound(key));
            if (!best) throw levels::InputError(in_.exact(key).source(), 0, "no cell with an error and a bound");
            Np = best->Np;
            m = best->m;
            where = "the paper names no cell: compared at Np = " + std::to_string(Np) + ", m = " + std::to_string(m) +
                    ", the smallest guaranteed error";
        }
        std::string misprint = table5_misprint(v);
        const std::string defect = misprint.empty() ? "NA" : "T5 " + v.case_;
        // A row that contradicts itself: a number the paper states again elsewhere in its text is
        // the one it meant; the rest of the row is the misprint.
        const PaperValue* repeated = repeat_of(v);
        if (repeated) misprint.clear();
        if (v.quantity == "abs_error") {
            Line l = abs_error_line(v, key, Np, m, where, misprint);
            l.defect = defect;
            if (repeated && defect != "NA")
                l.reason += std::string(l.reason.empty() ? "" : "; ") + "its row contradicts itself (" + table5_misprint(v) +
                            "), but the paper states this error again (" + repeated->id + "): the row's misprint is elsewhere";
            return l;
        }
        const std::string o = in_.ours(key).number_text(Np, m, "value");
        const std::string e = in_.exact(key).number_text(Np, m, "value");
        const report::CellBound* b = in_.bound(key).at(Np, m);
        Line l = number_line(v, o, e, PrintRule::truncated_or_rounded, b ? b->value : 0, departure(o, e), misprint, where);
        l.defect = defect;
        return l;
    }

    // Another number of the paper's text with the same quantity, case, variable and cell whose
    // digits are v's cut to its own.
    const PaperValue* repeat_of(const PaperValue& v) const {
        const auto mine = report::parse_decimal(v.paper);
        if (!mine) return nullptr;
        for (const auto& w : values_) {
            if (w.id == v.id || w.table == v.table || w.quantity != v.quantity || w.case_ != v.case_ || w.var != v.var ||
                w.Np != v.Np || w.m != v.m)
                continue;
            const auto theirs = report::parse_decimal(w.paper);
            if (theirs && report::compare_printed(*theirs, *mine).truncated) return &w;
        }
        return nullptr;
    }

    std::vector<std::string> cases_of(const std::string& group) const {
        if (group == "steady") return {"I", "II"};
        if (group == "unsteady") return {"III"};
        if (group == "all") return {"I", "II", "III"};
        return {group};
    }

    // The claims of the abstract, Section 4 and the conclusions: one rule per quantity.
    Line claim_line(const PaperValue& v) const {
        using Rule = Line (Ledger::*)(const PaperValue&) const;
        static const std::map<std::string, Rule> rules{
            {"abs_error", &Ledger::claim_error},         {"level_count", &Ledger::claim_count},
            {"particles_max", &Ledger::claim_count},     {"levels_needed", &Ledger::claim_levels_needed},
            {"optimal_error", &Ledger::claim_optimal},   {"highest_order", &Ledger::claim_highest_order},
        };
        const auto rule = rules.find(v.quantity);
        if (rule == rules.end()) throw levels::InputError(paper_file_, v.line, "no rule for quantity '" + v.quantity + "'");
        return (this->*rule->second)(v);
    }

    Line claim_error(const PaperValue& v) const {
        return abs_error_line(v, {v.case_, v.var, "known"}, std::stol(v.Np), std::stoi(v.m), "");
    }

    Line claim_count(const PaperValue& v) const {
        const std::string c = cases_of(v.case_).back();
        const report::Table& ours = in_.levels(c);
        const report::Table& exact = in_.exact_levels(c);
        const auto count = [&](const report::Table& t) {
            return v.quantity == "level_count" ? std::to_string(t.rows.size())
                                               : std::to_string(std::stol(t.rows.back()[t.column("Np")]) + 1);
        };
        std::string misprint;
        if (v.paper != count(exact))
            for (const auto& other : values_)
                if (other.quantity == v.quantity && other.case_ == v.case_ && other.paper == count(exact))
                    misprint = "the paper says " + other.paper + " elsewhere (" + other.id + "), as the levels used";
        Line l = number_line(v, count(ours), count(exact), PrintRule::truncated, 0, 0, misprint, "");
        if (!misprint.empty()) l.defect = "counts " + v.quantity + " " + v.table;
        return l;
    }

    Line claim_levels_needed(const PaperValue& v) const {
        int exact_levels = 0, ours_levels = 0;
        for (const auto& c : cases_of(v.case_)) {
            const report::TriangleKey key{c, v.var, "known"};
            const report::RreCell* best = report::best_guaranteed_cell(in_.exact(key), in_.bound(key));
            if (best) exact_levels = std::max(exact_levels, level_index(in_.exact(key), best->Np));
            const report::RreCell* luckiest = nullptr;
            for (const auto& cell : in_.ours(key).cells())
                if (cell.abs_error && (!luckiest || *cell.abs_error < *luckiest->abs_error)) luckiest = &cell;
            if (luckiest) ours_levels = std::max(ours_levels, level_index(in_.ours(key), luckiest->Np));
        }
        return number_line(v, std::to_string(ours_levels), std::to_string(exact_levels), PrintRule::at_most, 0, 0, "",
                           "levels up to the best solution: exact, the smallest guaranteed error; ours, the "
                           "smallest binary128 |E|");
    }

    Line claim_optimal(const PaperValue& v) const {
        const long max_Np = v.Np == "NA" ? 0 : std::stol(v.Np);
        const report::RreCell* best = nullptr;
        report::TriangleKey best_key;
        Number smallest = 0;
        for (const auto& c : cases_of(v.case_)) {
            const report::TriangleKey key{c, v.var, "known"};
            const report::RreCell* cell = report::best_guaranteed_cell(in_.exact(key), in_.bound(key), max_Np);
            if (!cell) continue;
            const Number g = *cell->abs_error + in_.bound(key).at(cell->Np, cell->m)->error;
            if (!best || g < smallest) {
                best = cell;
                best_key = key;
                smallest = g;
            }
        }
        if (!best) throw levels::InputError(paper_file_, v.line, "no cell to take the optimum from");
        // Exact arithmetic has no optimum (its errors fall on); binary128 round-off makes one, at the
        // smallest guaranteed error |E_exact| + b. The verdict compares the paper with that figure.
        const std::string ours = in_.ours(best_key).number_text(best->Np, best->m, "abs_error");
        const std::string guaranteed = sci(smallest, 7);
        const Number o = report::to_long_double(report::decimal_or_throw(ours, "abs_error"));
        Line l = number_line(v, ours, guaranteed, PrintRule::magnitude, smallest, o, "",
                             "the smallest guaranteed error |E_exact| + bound, case " + best_key.case_ + " at Np = " +
                                 std::to_string(best->Np) + ", m = " + std::to_string(best->m));
        for (const auto& [from, to] : {std::make_pair(std::string("paper/exact"), std::string("paper/guaranteed")),
                                       std::make_pair(std::string("ours/exact"), std::string("ours/guaranteed"))})
            for (std::size_t at = l.reason.find(from); at != std::string::npos; at = l.reason.find(from, at + to.size()))
                l.reason.replace(at, from.size(), to);
        l.guaranteed = l.exact;
        l.exact = shown(in_.exact(best_key).number_text(best->Np, best->m, "abs_error"), v.paper);
        l.paper_exact = factor(v.paper, in_.exact(best_key).number_text(best->Np, best->m, "abs_error"));
        l.ours_exact = factor(ours, in_.exact(best_key).number_text(best->Np, best->m, "abs_error"));
        return l;
    }

    Line claim_highest_order(const PaperValue& v) const {
        const long max_Np = v.Np == "NA" ? 0 : std::stol(v.Np);
        const Number paper = report::to_long_double(report::decimal_or_throw(v.paper, v.id));
        Number ours = 0, guaranteed = 0, possible = 0, arithmetic = 0;
        std::string where_ours, where_guaranteed, where_arithmetic;
        bool beyond = false, beyond_pre_asymptotic = true;  // A: every resolved order above the paper's
        for (const auto& c : cases_of(v.case_))
            for (const char* var : {"mid", "mean"})
                for (const char* orders : {"apparent", "known"}) {
                    const report::TriangleKey key{c, var, orders};
                    const report::SetComparison& s = sets(key, max_Np);
                    const auto top = [](const std::vector<Number>& set) { return set.empty() ? Number(0) : set.back(); };
                    const auto name = key.case_ + " " + key.var + " " + report::order_column(orders);
                    if (top(s.ours_set()) > ours) ours = top(s.ours_set()), where_ours = name;
                    if (top(s.guaranteed_set()) > guaranteed) guaranteed = top(s.guaranteed_set()), where_guaranteed = name;
                    if (top(s.arithmetic_set()) > arithmetic) arithmetic = top(s.arithmetic_set()), where_arithmetic = name;
                    possible = std::max(possible, top(s.possible_set()));
                    for (const report::OrderAtM& e : s.guaranteed)
                        if (e.obtained && e.order > paper) {
                            beyond = true;
                            beyond_pre_asymptotic = beyond_pre_asymptotic && e.pre_asymptotic;
                            break;
                        }
                }
        Line l;
        l.id = v.id;
        l.table = v.table;
        l.quantity = v.quantity;
        l.paper = v.paper;
        l.ours = report::order_text(ours);
        l.exact = report::order_text(arithmetic);
        l.resolved = report::order_text(guaranteed);
        Evidence e = report::highest_order_evidence(paper, ours, guaranteed, possible);
        e.paper_possible = paper <= arithmetic;
        // The claimed order is one of Table 4's elements: exact arithmetic backs it if it backs one of them.
        bool any = false, possible_element = false;
        const auto cases = cases_of(v.case_);
        for (const auto& w : values_)
            if (w.table == "4" && (w.quantity == "p_U" || w.quantity == "p_E") && w.paper == v.paper &&
                std::find(cases.begin(), cases.end(), w.case_) != cases.end()) {
                any = true;
                possible_element = possible_element || element_possible(w);
            }
        if (any) e.paper_possible = e.paper_possible && possible_element;
        e.pre_asymptotic = paper != guaranteed && beyond && beyond_pre_asymptotic;
        l.verdict = report::decide(e);
        l.reason = "highest resolved " + report::order_text(guaranteed) + " (" + where_guaranteed + "), ours " +
                   report::order_text(ours) + " (" + where_ours + "), exact arithmetic " + report::order_text(arithmetic) +
                   " (" + where_arithmetic + ")" + (max_Np > 0 ? "; levels up to Np = " + std::to_string(max_Np) : "");
        if (l.verdict == Verdict::paper_roundoff && paper < guaranteed)
            l.reason += "; the paper's round-off stops it first";
        return l;
    }

    Line line_for(const PaperValue& v) const {
        if (v.table == "1") return table1_line(v);
        if (v.table == "3" || v.table == "4") {
            if (v.quantity == "p_m") {
                const std::string a_priori = report::order_text(criterion_.p0 + Number(std::stoi(v.m)) * criterion_.dp);
                return number_line(v, a_priori, a_priori, PrintRule::truncated, 0, 0, "", "");
            }
            return element_line(v);
        }
        if (v.table == "5") return table5_line(v);
        return claim_line(v);
    }

    const report::ThreeWayInputs& in_;
    const std::vector<PaperValue>& values_;
    std::string paper_file_;
    report::OrderCriterion criterion_;
    mutable std::map<std::string, report::SetComparison> sets_;
};

}  // namespace

std::vector<LedgerLine> build_ledger(const ThreeWayInputs& inputs, const std::vector<PaperValue>& values,
                                     const std::string& paper_file, const OrderCriterion& criterion) {
    return Ledger(inputs, values, paper_file, criterion).build();
}

namespace {

// ---- Outputs ------------------------------------------------------------------------------------

// The groups the counts are given for.
std::string group_of(const Line& l) {
    if (l.table == "3" || l.table == "4") return "t" + l.table + (l.is_set ? "-sets" : "-elements");
    if (l.table == "1" || l.table == "5") return "t" + l.table;
    return "claims";
}

std::string group_title(const std::string& g) {
    if (g == "t1") return "Table 1";
    if (g == "t3-elements") return "Table 3, elements";
    if (g == "t3-sets") return "Table 3, sets";
    if (g == "t4-elements") return "Table 4, elements";
    if (g == "t4-sets") return "Table 4, sets";
    if (g == "t5") return "Table 5";
    if (g == "claims") return "abstract, Section 4, conclusions";
    if (g == "computed") return "computed numbers";
    if (g == "definitional") return "definitional numbers (h, a-priori p_m, level and particle counts)";
    return "all";
}

const std::vector<std::string> groups{"t1",     "t3-elements", "t3-sets",  "t4-elements",  "t4-sets",
                                      "t5",     "claims",      "all",      "computed",     "definitional"};

std::map<std::string, std::map<Verdict, int>> counts(const std::vector<Line>& lines) {
    std::map<std::string, std::map<Verdict, int>> c;
    for (const auto& g : groups)
        for (const Verdict v : report::all_verdicts()) c[g][v] = 0;
    for (const auto& l : lines) {
        ++c[group_of(l)][l.verdict];
        if (!l.is_set) {
            ++c["all"][l.verdict];
            ++c[l.definitional ? "definitional" : "computed"][l.verdict];
        }
    }
    return c;
}

std::string count_line(const std::string& g, const std::map<Verdict, int>& c) {
    int total = 0;
    for (const auto& [v, n] : c) total += n;
    std::string text = group_title(g) + ": " + std::to_string(total) + (g.find("sets") != std::string::npos ? " sets" : " numbers");
    for (const auto& [v, n] : c) text += ", " + std::to_string(n) + " " + report::verdict_name(v);
    return text;
}


// "4 misprints touching 7 numbers" and each defect's numbers.
std::pair<std::string, std::vector<std::string>> defect_summary(const std::vector<Line>& lines, int& defects, int& touched) {
    std::map<std::string, std::vector<std::string>> by;
    for (const Line& l : lines)
        if (l.defect != "NA") by[l.defect].push_back(l.id);
    defects = static_cast<int>(by.size());
    touched = 0;
    std::vector<std::string> each;
    for (const auto& [id, ids] : by) {
        touched += static_cast<int>(ids.size());
        std::string t = id + ":";
        for (const auto& i : ids) t += " " + i;
        each.push_back(t);
    }
    return {std::to_string(defects) + " misprints (defects) touching " + std::to_string(touched) + " numbers", each};
}

std::string code_of(Verdict v) {  // the letters of the grids
    switch (v) {
        case Verdict::reproduced: return "R";
        case Verdict::paper_roundoff: return "P";
        case Verdict::our_roundoff: return "O";
        case Verdict::both_roundoff: return "B";
        case Verdict::misprint: return "M";
        case Verdict::differs: return "D";
        case Verdict::pre_asymptotic: return "A";
    }
    return "?";
}

std::string tex_number(const std::string& text) { return "\\texttt{" + report::latex_escape(text) + "}"; }

}  // namespace

std::string ledger_text(const std::vector<LedgerLine>& lines, const std::string& provenance, const ThreeWayInputs& in) {
    report::TextTable t(provenance, {"id", "table", "kind", "paper", "ours", "exact", "resolved", "guaranteed", "paper_exact",
                                     "ours_exact", "verdict", "defect", "reason"});
    t.comments({
        "Reproduction ledger of da Silva et al. (2022): every number of paper_values.txt beside ours (binary128) and",
        "the exact-arithmetic value of the same quantity, with a verdict and its reason. exact: exact arithmetic only",
        "(rre on the 100-digit reference levels, which carry no round-off; for an order set, the exact-arithmetic set",
        "over the same levels); resolved: what a binary128 computation with our round-off resolves under the",
        "criterion (order sets and orders); guaranteed: the error a binary128 solution is guaranteed, |E_exact| + our",
        "bound (optimal-error claims). paper_exact, ours_exact: the factors paper/exact and ours/exact. kind:",
        "definitional (h, a-priori p_m, level and particle counts, fixed by the setup) or computed. defect: the id of",
        "the paper's contradiction the number belongs to. Numbers are shown with the paper's digits and three more,",
        "cut. Order sets (Tables 3, 4) have one line per element (id ...kN) and one per set (the id without .kN).",
    });
    for (const auto& l : report::criterion_text(report::OrderCriterion{})) t.comment("  " + l);
    t.comments({
        "Our bound: first-order worst-case propagation of the measured departures of our binary128 levels from the",
        "exact ones and of binary128 rounding through rre's steps (paper/lib/roundoff_bound.hpp). Largest level departures:",
    });
    for (const char* c : {"I", "II", "III"})
        for (const char* var : {"mid", "mean"}) {
            const auto [Np, d] = in.largest_departure(c, var);
            t.comment("  case " + std::string(c) + " psi_" + var + ": " + sci(d) + " at Np = " + std::to_string(Np));
        }
    t.comments({"Printing rules: Table 1 cuts to its digits (truncated); Table 5 agrees with cutting and with rounding",
                "(either counts); \"approximately 1.0E-32\": the same power of ten; \"only nine levels\": at most nine."});
    t.comments(report::decision_table_text());
    t.comment("paper-roundoff means: the paper departs from exact by more than our bound; ours is within our bound (not");
    t.comment("that ours equals exact: where ours_exact is far from 1, ours is round-off within our bound).");
    const auto c = counts(lines);
    for (const auto& g : groups) t.comment(count_line(g, c.at(g)));
    int defects = 0, touched = 0;
    const auto [summary, each] = defect_summary(lines, defects, touched);
    t.comment("defects: " + summary);
    for (const auto& d : each) t.comment("  " + d);
    int t3 = 0;
    for (const auto& l : lines)
        if (l.table == "3") ++t3;
    t.comment("Table 3 repeats Table 4's case II psi_mean row: its " + std::to_string(t3) +
              " lines duplicate T4.II.mean (counted in both groups).");
    for (const auto& l : lines)
        t.row({l.id, l.table, l.definitional ? "definitional" : "computed", l.paper, l.ours, l.exact, l.resolved,
               l.guaranteed, l.paper_exact, l.ours_exact, report::verdict_name(l.verdict), l.defect, l.reason});
    return t.text();
}

std::string ledger_grid(const std::vector<LedgerLine>& lines, const std::string& provenance) {
    report::TextTable t(provenance, {"g", "Np", "m", "code", "verdict", "paper", "exact", "paper_exact"});
    t.comments({
        "Table 1 of the paper as a grid of ledger verdicts (fig_ledger_table1.gp): g, Np the row (level), m the column;",
        "code 0 reproduced, 1 paper-roundoff, 2 our-roundoff, 3 both-roundoff, 4 misprint, 5 differs; paper, exact:",
        "|E| as the paper prints it and in exact arithmetic; paper_exact: their factor.",
    });
    std::map<long, int> g_of;
    for (const auto& l : lines)
        if (l.table == "1" && l.m >= 0) {
            if (!g_of.count(l.Np)) g_of[l.Np] = static_cast<int>(g_of.size()) + 1;
        }
    for (const auto& l : lines) {
        if (l.table != "1" || l.m < 0) continue;
        const auto& all = report::all_verdicts();
        const int code = static_cast<int>(std::find(all.begin(), all.end(), l.verdict) - all.begin());
        t.row({std::to_string(g_of[l.Np]), std::to_string(l.Np), std::to_string(l.m), std::to_string(code),
               report::verdict_name(l.verdict), l.paper, l.exact, l.paper_exact});
    }
    return t.text();
}


std::string ledger_latex(const std::vector<LedgerLine>& lines, const std::string& provenance) {
    std::string out = "% " + provenance + "\n% Generated: do not edit.\n";
    const auto legend = std::string("R reproduced, P paper-roundoff, O our-roundoff, B both-roundoff, M misprint, D differs, A pre-asymptotic");
    // Table 1 as a grid
    std::map<long, std::map<int, const Line*>> grid;
    std::map<long, std::string> h_of;
    for (const auto& l : lines)
        if (l.table == "1") {
            if (l.quantity == "h") h_of[l.Np] = l.paper;
            else grid[l.Np][l.m] = &l;
        }
    out += "\\begin{table}[htbp]\\centering\n\\caption{The ledger of Table~1: each cell the paper's $|E|$ and the "
           "verdict (" + legend + ").}\\label{tab:ledger-table1}\n";
    out += "{\\scriptsize\\setlength{\\tabcolsep}{1.4pt}\n\\begin{tabular}{@{}l*{11}{l}@{}}\n\\toprule\n$h$";
    for (int m = 0; m <= 10; ++m) out += " & $m=" + std::to_string(m) + "$";
    out += " \\\\\n\\midrule\n";
    for (const auto& [Np, cells] : grid) {
        out += report::latex_escape(h_of[Np]);
        for (int m = 0; m <= 10; ++m) {
            const auto found = cells.find(m);
            out += " & ";
            if (found != cells.end())
                out += report::latex_escape(found->second->paper) + "\\,\\textbf{" + code_of(found->second->verdict) + "}";
        }
        out += " \\\\\n";
    }
    out += "\\bottomrule\n\\end{tabular}\\par}\n\\end{table}\n\n";

    // Table 5 and the claims of the text
    out += "{\\scriptsize\n\\begin{longtable}{@{}l>{\\raggedright\\arraybackslash}p{2.2cm}>{\\raggedright\\arraybackslash}"
           "p{2.2cm}>{\\raggedright\\arraybackslash}p{2.2cm}l>{\\raggedright\\arraybackslash}p{3.8cm}@{}}\n";
    out += "\\caption{The ledger of Table~5 and of the numbers the abstract, Section~4 and the conclusions state.}"
           "\\label{tab:ledger-claims}\\\\\n";
    const std::string head = "Id & Paper & Ours & Exact & Verdict & Reason \\\\\n";
    out += "\\toprule\n" + head + "\\midrule\n\\endfirsthead\n\\toprule\n" + head + "\\midrule\n\\endhead\n";
    out += "\\bottomrule\n\\endlastfoot\n";
    const auto breakable = [](const std::string& text) {
        std::string o;
        for (std::size_t i = 0; i < text.size(); ++i) {
            if (i > 0 && i % 12 == 0) o += "\\allowbreak{}";
            o += report::latex_escape(std::string(1, text[i]));
        }
        return "\\texttt{" + o + "}";
    };
    for (const auto& l : lines) {
        if (l.table == "1" || l.table == "3" || l.table == "4") continue;
        out += "\\texttt{" + report::latex_escape(l.id) + "} & " + breakable(l.paper) + " & " + breakable(l.ours) + " & " +
               breakable(l.exact) + " & " + report::verdict_name(l.verdict) + " & " + report::latex_escape(l.reason) +
               " \\\\\n";
    }
    out += "\\end{longtable}\n}\n";
    return out;
}

std::string ledger_sets_latex(const std::vector<LedgerLine>& lines, const std::string& provenance) {
    std::string out = "% " + provenance + "\n% Generated: do not edit.\n";
    const auto legend = std::string("R reproduced, P paper-roundoff, O our-roundoff, B both-roundoff, M misprint, D differs, "
                                    "A pre-asymptotic");
    // Tables 3 and 4: the sets, with their elements' verdicts
    out += "\\begin{table}[htbp]\\centering\n\\caption{The ledger of Tables~3 and~4: each set as the paper prints it, "
           "ours, the exact-arithmetic set over the same levels, the set a binary128 computation with our round-off "
           "resolves, the set's verdict and its elements' verdicts in order (" + legend + ").}\\label{tab:ledger-sets}\n";
    out += "{\\scriptsize\\setlength{\\tabcolsep}{3pt}\n\\resizebox{\\textwidth}{!}{\\begin{tabular}{@{}lllllll@{}}\n\\toprule\nSet & Paper & Ours & Exact & Resolved & Verdict & Elements "
           "\\\\\n\\midrule\n";
    std::map<std::string, std::string> elements;  // set id -> its elements' codes, in order
    for (const auto& l : lines)
        if (!l.set_of.empty()) elements[l.set_of] += code_of(l.verdict);
    for (const auto& l : lines)
        if (l.is_set)
            out += "\\texttt{" + report::latex_escape(l.id) + "} & " + tex_number(l.paper) + " & " + tex_number(l.ours) +
                   " & " + tex_number(l.exact) + " & " + tex_number(l.resolved) + " & " + report::verdict_name(l.verdict) + " & \\texttt{" +
                   elements[l.id] + "} \\\\\n";
    out += "\\bottomrule\n\\end{tabular}}\\par}\n\\end{table}\n\n";

    return out;
}

std::string ledger_summary(const std::vector<LedgerLine>& lines, const std::string& provenance) {
    std::string out = "% " + provenance + "\n% Generated: do not edit. The ledger's counts, used as \\Num{ledger-...}.\n";
    out += "\\providecommand\\DefNum[2]{\\expandafter\\def\\csname num@#1\\endcsname{#2}}\n";
    // The criterion and the decision table, in the words the code states them (order_criterion.hpp,
    // verdict.hpp): the report prints them from here.
    out += "\\def\\CriterionText{" + report::criterion_latex(report::OrderCriterion{}) + "}\n";
    out += "\\def\\DecisionTable{" + report::decision_table_latex() + "}\n";
    const auto c = counts(lines);
    for (const auto& g : groups) {
        int total = 0;
        for (const auto& [v, n] : c.at(g)) {
            out += "\\DefNum{ledger-" + g + "-" + report::verdict_name(v) + "}{" + std::to_string(n) + "}\n";
            total += n;
        }
        out += "\\DefNum{ledger-" + g + "-total}{" + std::to_string(total) + "}\n";
        // the round-off verdicts together
        const int roundoff = c.at(g).at(Verdict::paper_roundoff) + c.at(g).at(Verdict::our_roundoff) +
                             c.at(g).at(Verdict::both_roundoff);
        out += "\\DefNum{ledger-" + g + "-roundoff}{" + std::to_string(roundoff) + "}\n";
    }
    int defects = 0, touched = 0;
    defect_summary(lines, defects, touched);
    out += "\\DefNum{ledger-defects}{" + std::to_string(defects) + "}\n";
    out += "\\DefNum{ledger-defect-numbers}{" + std::to_string(touched) + "}\n";
    return out;
}


// ---- The paper's own p_E ----------------------------------------------------------------------

namespace {

// The relative spread of a number cut to its printed digits: [p, p + ulp) holds the value.
Number printed_relative_spread(const Decimal& d) {
    const Number ulp = std::pow(Number(10), Number(d.exponent - static_cast<int>(d.digits.size()) + 1));
    return ulp / std::fabs(to_long_double(d));
}

}  // namespace

std::vector<PaperOrder> paper_orders(const ThreeWayInputs& in, const std::vector<PaperValue>& values) {
    std::vector<PaperOrder> out;
    std::set<std::string> seen;
    // |E| the paper prints, by case, variable and cell (Table 1 first, then the text and Table 5).
    std::map<std::string, const PaperValue*> printed;
    const auto cell_key = [](const std::string& c, const std::string& v, long Np, int m) {
        return c + " " + v + " " + std::to_string(Np) + " " + std::to_string(m);
    };
    std::vector<const PaperValue*> errors;
    for (const auto& v : values) {
        if (v.quantity != "abs_error" || v.Np == "NA" || v.m == "NA" || !parse_decimal(v.paper)) continue;
        const std::string c = v.table == "1" ? "I" : v.case_, var = v.table == "1" ? "mid" : v.var;
        const std::string k = cell_key(c, var, std::stol(v.Np), std::stoi(v.m));
        if (!printed.count(k)) printed[k] = &v, errors.push_back(&v);
    }
    for (const PaperValue* v : errors) {
        const std::string c = v->table == "1" ? "I" : v->case_, var = v->table == "1" ? "mid" : v->var;
        const long Np = std::stol(v->Np);
        const int m = std::stoi(v->m);
        const TriangleKey key{c, var, "known"};
        if (!in.has_ours(key)) continue;
        const RreOutput& exact = in.exact(key);
        const RreCell* fine_exact = exact.find(Np, m);
        const RreCell* coarse_exact = exact.find(Np / 2, m);
        if (!fine_exact || !coarse_exact || !fine_exact->p_E || !coarse_exact->abs_error) continue;
        const auto coarse_printed = printed.find(cell_key(c, var, Np / 2, m));
        PaperOrder o;
        o.source = v->table == "1" ? "Table 1" : (v->table == "section4" ? "Section 4" : v->table == "5" ? "Table 5" : v->table);
        o.case_ = c;
        o.var = var;
        o.Np = Np;
        o.m = m;
        const Decimal fine = decimal_or_throw(v->paper, v->id);
        o.fine = v->paper;
        Number coarse_value = 0;
        o.printing = printed_relative_spread(fine);
        if (coarse_printed != printed.end()) {
            const Decimal d = decimal_or_throw(coarse_printed->second->paper, coarse_printed->second->id);
            coarse_value = std::fabs(to_long_double(d));
            o.coarse = coarse_printed->second->paper;
            o.printing += printed_relative_spread(d);
        } else {
            coarse_value = *coarse_exact->abs_error;
            o.coarse = "exact " + scientific_truncated(decimal_or_throw(exact.number_text(Np / 2, m, "abs_error"), "abs_error"), 5, 'e');
        }
        o.printing /= std::log(Number(2));
        o.paper = std::log2(coarse_value / std::fabs(to_long_double(fine)));
        o.exact = *fine_exact->p_E;
        const RreCell* ours = in.ours(key).find(Np, m);
        o.ours = ours && ours->p_E ? *ours->p_E : std::numeric_limits<Number>::quiet_NaN();
        const CellBound* b = in.bound(key).at(Np, m);
        o.bound = b && b->p_E ? *b->p_E : std::numeric_limits<Number>::infinity();
        // A first-order bound of an order unit or more no longer bounds (roundoff_bound.hpp).
        if (!(o.bound < 1)) o.bound = std::numeric_limits<Number>::infinity();
        // The round-off rule of the errors, applied to the order: agreement within the printed
        // digits' spread, else the paper departs beyond our bound (paper-roundoff) or within it.
        const Number departure = std::fabs(o.paper - o.exact);
        if (!(std::fabs(o.ours - o.exact) <= o.bound)) o.verdict = Verdict::differs;
        else if (departure <= o.printing) o.verdict = Verdict::reproduced;
        else if (departure > o.printing + o.bound) o.verdict = Verdict::paper_roundoff;
        else o.verdict = Verdict::both_roundoff;
        if (seen.insert(cell_key(c, var, Np, m)).second) out.push_back(o);
    }
    return out;
}

std::string paper_orders_text(const std::vector<PaperOrder>& p, const std::string& provenance) {
    TextTable t(provenance, {"source", "case", "var", "Np", "m", "E_coarse", "E_fine", "p_E_paper", "printing", "p_E_ours",
                             "p_E_exact", "bound", "verdict"});
    t.comments({
        "The paper's own effective order p_E = log2(|E(Np/2, m)| / |E(Np, m)|) (Eq. 25, q = 2) wherever its printed",
        "|E| allow: both from Table 1, or its fine cell from Section 4 / Table 5 and the coarse cell's exact |E| where",
        "the paper prints none. printing: the spread the printed digits allow p_E_paper (cut digits: relative ulp",
        "of each |E|, over ln 2). bound: our derived binary128 bound on p_E at the cell. verdict, by the round-off rule",
        "of the ledger's errors: reproduced when |p_E_paper - p_E_exact| <= printing; paper-roundoff when it exceeds",
        "printing + bound (the paper departs from exact by more than our bound; ours is within it); both-roundoff",
        "otherwise; differs when ours is outside our bound.",
    });
    for (const auto& o : p)
        t.row({o.source, o.case_, o.var, std::to_string(o.Np), std::to_string(o.m), o.coarse, o.fine, fixed_text(o.paper, 3),
               fixed_text(o.printing, 3), std::isfinite(o.ours) ? fixed_text(o.ours, 3) : "NA", fixed_text(o.exact, 3),
               std::isfinite(o.bound) ? sci(o.bound, 2) : "NA", verdict_name(o.verdict)});
    return t.text();
}

std::string paper_orders_latex(const std::vector<PaperOrder>& p, const std::string& provenance) {
    std::string out = "% " + provenance + "\n% Generated: do not edit.\n";
    out += "{\\scriptsize\n\\begin{longtable}{@{}llrrrrrrl@{}}\n\\caption{The paper's own $p_E$ from its printed $|E|$, beside "
           "ours and exact arithmetic at the same cell. Printing: the spread the printed digits allow; bound: ours on "
           "$p_E$.}\\label{tab:paper-orders}\\\\\n";
    const std::string head = "Source & Case & $N_p$ & $m$ & Paper & Printing & Ours & Exact & Verdict \\\\\n";
    out += "\\toprule\n" + head + "\\midrule\n\\endfirsthead\n\\toprule\n" + head + "\\midrule\n\\endhead\n\\bottomrule\n\\endlastfoot\n";
    for (const auto& o : p)
        out += o.source + " & " + o.case_ + " " + (o.var == "mid" ? "$\\psi(1/2)$" : "$\\psi_{\\text{mean}}$") + " & " +
               std::to_string(o.Np) + " & " + std::to_string(o.m) + " & " + fixed_text(o.paper, 3) + " & " +
               fixed_text(o.printing, 3) + " & " + (std::isfinite(o.ours) ? fixed_text(o.ours, 3) : "NA") + " & " +
               fixed_text(o.exact, 3) + " & " + verdict_name(o.verdict) + " \\\\\n";
    out += "\\end{longtable}\n}\n";
    return out;
}

// ---- Sensitivity to a fixed tolerance ---------------------------------------------------------

const std::vector<Number>& sensitivity_tolerances() {
    static const std::vector<Number> t{Number(5) / 100, Number(1) / 10, Number(2) / 10, Number(5) / 10};
    return t;
}

std::vector<VerdictSensitivity> verdict_sensitivity(const ThreeWayInputs& inputs, const std::vector<PaperValue>& values,
                                            const std::string& paper_file) {
    std::vector<VerdictSensitivity> out;
    for (const LedgerLine& l : build_ledger(inputs, values, paper_file)) out.push_back({l.id, l.is_set, l.verdict, {}});
    for (const Number t : sensitivity_tolerances()) {
        std::size_t i = 0;
        for (const LedgerLine& l : build_ledger(inputs, values, paper_file, fixed_tolerance(t)))
            out[i++].at.push_back({t, l.verdict});
    }
    return out;
}

void note_tolerance_dependence(std::vector<LedgerLine>& lines, const std::vector<VerdictSensitivity>& sensitivity) {
    for (const VerdictSensitivity& s : sensitivity) {
        bool changes = false;
        for (const auto& [t, v] : s.at) changes = changes || v != s.at.front().second;
        if (!changes) continue;
        std::string band;
        for (const auto& [t, v] : s.at) band += (band.empty() ? "" : ", ") + order_text(t) + " " + verdict_name(v);
        for (LedgerLine& l : lines)
            if (l.id == s.id)
                l.reason += std::string(l.reason.empty() ? "" : "; ") +
                            (l.drift_note.empty() || l.reason.find("pre-asymptotic") != std::string::npos ? ""
                                                                                                  : l.drift_note + "; ") +
                            "tolerance-dependent (fixed tolerances " +
                            order_text(sensitivity_tolerances().front()) + "-" + order_text(sensitivity_tolerances().back()) +
                            "): " + band;
    }
}

std::string sensitivity_text(const std::vector<VerdictSensitivity>& s, const std::string& provenance) {
    std::vector<std::string> columns{"set", "rule"};
    for (const Number t : sensitivity_tolerances()) columns.push_back("tol_" + order_text(t));
    columns.push_back("changes");
    TextTable table(provenance, columns);
    table.comments({
        "Each order set's ledger verdict by the criterion's own band (rule: u + d, order_criterion.hpp) beside the",
        "verdict a fixed tolerance gives (a reported parameter): tol_T reads an order as obtained when p is within T",
        "of it. changes: yes when the verdict moves inside the band 0.05-0.5 (tolerance-dependent).",
    });
    std::vector<int> equal(sensitivity_tolerances().size() + 1, 0);
    std::size_t sets = 0;
    for (const auto& x : s) {
        if (!x.is_set) continue;
        ++sets;
        std::vector<std::string> row{x.id, verdict_name(x.rule)};
        bool changes = false;
        if (x.rule == Verdict::reproduced) ++equal[0];
        for (std::size_t i = 0; i < x.at.size(); ++i) {
            row.push_back(verdict_name(x.at[i].second));
            changes = changes || x.at[i].second != x.at.front().second;
            if (x.at[i].second == Verdict::reproduced) ++equal[i + 1];
        }
        row.push_back(changes ? "yes" : "no");
        table.row(row);
    }
    std::string line = "sets reproduced (ours and the paper's agree with the resolved set): rule " + std::to_string(equal[0]) +
                       "/" + std::to_string(sets);
    for (std::size_t i = 0; i < sensitivity_tolerances().size(); ++i)
        line += ", " + order_text(sensitivity_tolerances()[i]) + " " + std::to_string(equal[i + 1]) + "/" + std::to_string(sets);
    table.comment(line);
    return table.text();
}

std::string sensitivity_latex(const std::vector<VerdictSensitivity>& s, const std::string& provenance) {
    std::string out = "% " + provenance + "\n% Generated: do not edit.\n";
    out += "\\begin{table}[htbp]\\centering\n\\caption{Each order set's verdict by the criterion's own band $u + d$ beside "
           "the verdict at fixed tolerances (a reported parameter).}\\label{tab:sensitivity}\n";
    out += "{\\scriptsize\n\\begin{tabular}{ll";
    for (std::size_t i = 0; i < sensitivity_tolerances().size(); ++i) out += "l";
    out += "}\n\\toprule\nSet & Rule";
    for (const Number t : sensitivity_tolerances()) out += " & " + order_text(t);
    out += " \\\\\n\\midrule\n";
    for (const auto& x : s) {
        if (!x.is_set) continue;
        out += "\\texttt{" + latex_escape(x.id) + "} & " + verdict_name(x.rule);
        for (const auto& [t, v] : x.at) out += " & " + std::string(verdict_name(v));
        out += " \\\\\n";
    }
    out += "\\bottomrule\n\\end{tabular}\\par}\n\\end{table}\n";
    return out;
}

}  // namespace report
