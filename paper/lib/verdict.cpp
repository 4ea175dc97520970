#include "verdict.hpp"

namespace report {

const char* verdict_name(Verdict verdict) {
    switch (verdict) {
        case Verdict::reproduced: return "reproduced";
        case Verdict::paper_roundoff: return "paper-roundoff";
        case Verdict::our_roundoff: return "our-roundoff";
        case Verdict::both_roundoff: return "both-roundoff";
        case Verdict::misprint: return "misprint";
        case Verdict::differs: return "differs";
        case Verdict::pre_asymptotic: return "pre-asymptotic";
    }
    return "?";
}

const std::vector<Verdict>& all_verdicts() {
    static const std::vector<Verdict> verdicts{Verdict::reproduced,   Verdict::paper_roundoff, Verdict::our_roundoff,
                                               Verdict::both_roundoff, Verdict::misprint,       Verdict::differs,
                                               Verdict::pre_asymptotic};
    return verdicts;
}

Verdict decide(const Evidence& e) {
    if (!e.misprint.empty()) return Verdict::misprint;
    if (!e.ours_within_bound) return Verdict::differs;
    if (e.paper_agrees && e.ours_agrees) return Verdict::reproduced;
    if (e.paper_agrees) return Verdict::our_roundoff;
    if (!e.paper_possible) return Verdict::differs;
    if (e.pre_asymptotic) return Verdict::pre_asymptotic;
    if (e.ours_agrees || e.paper_beyond_bound) return Verdict::paper_roundoff;
    return Verdict::both_roundoff;
}

std::vector<std::string> decision_table_text() {
    return {
        "Verdicts. Each paper number is set beside the exact-arithmetic value of the same quantity (exact) and",
        "ours (binary128). P: the paper's digits equal the exact value under the table's printing rule;",
        "O: ours printed by the same rule equals the exact value printed by it; B: ours lies within our",
        "derived binary128 bound of the exact value; C: exact arithmetic does not contradict the paper (a",
        "number: always; an order set: a prefix of the exact-arithmetic set over the same levels); F: the",
        "paper departs beyond our bound (no value within the bound of the exact one prints as the paper's",
        "digits; a set: the paper stops before the resolved set's end); A: where the paper and the resolved",
        "set part, the order rests on pre-asymptotic hits (exact drift d > our bound u). First that applies:",
        "  misprint        the paper contradicts itself (evidence in the reason)",
        "  differs         not B (ours outside our own bound), or not C (exact arithmetic contradicts the paper)",
        "  reproduced      P and O",
        "  our-roundoff    P, not O: ours departs within our bound",
        "  pre-asymptotic  not P, A: the paper parts from ours where exact arithmetic is still pre-asymptotic",
        "  paper-roundoff  not P, and O or F: the paper departs from exact by more than our bound; ours is",
        "                  within our bound",
        "  both-roundoff   not P, not O, not F: both depart, the paper within our bound",
    };
}

std::string decision_table_latex() {
    return "Each number the paper prints is set beside the exact-arithmetic value of the same quantity and ours "
           "(binary128); the paper's digits and ours are read by the table's own printing rule, an order set against "
           "the set binary128 resolves. The verdict is the first that applies: \\emph{misprint}, the paper "
           "contradicts itself; \\emph{differs}, ours lies outside our derived binary128 bound of the exact value, "
           "or exact arithmetic contradicts the paper (an order set: the paper's is no prefix of the exact-arithmetic "
           "set); \\emph{reproduced}, the paper's digits and ours both equal the exact value; \\emph{our-roundoff}, "
           "the paper's do and ours departs within our bound; \\emph{pre-asymptotic}, the paper parts from the "
           "resolved set where every hit is pre-asymptotic (exact drift larger than our bound); "
           "\\emph{paper-roundoff}, the paper departs from exact by more than our bound, ours is within our bound "
           "(a set: the paper stops before the resolved set's end); \\emph{both-roundoff}, both depart, the paper "
           "within our bound.";
}

}  // namespace report
