// The ledger's decision table (verdict.hpp), fact by fact: each expectation is read off the table.
#include <catch2/catch.hpp>

#include "verdict.hpp"

using report::Evidence;
using report::Verdict;

namespace {
Evidence facts(bool P, bool O, bool B, bool C = true, bool F = false, const std::string& misprint = "") {
    Evidence e;
    e.paper_agrees = P;
    e.ours_agrees = O;
    e.ours_within_bound = B;
    e.paper_possible = C;
    e.paper_beyond_bound = F;
    e.misprint = misprint;
    return e;
}
}  // namespace

TEST_CASE("verdicts: the decision table, first rule that applies", "[report][verdict]") {
    CHECK(report::decide(facts(true, true, true)) == Verdict::reproduced);
    CHECK(report::decide(facts(true, false, true)) == Verdict::our_roundoff);
    CHECK(report::decide(facts(false, true, true)) == Verdict::paper_roundoff);
    CHECK(report::decide(facts(false, false, true, true, true)) == Verdict::paper_roundoff);  // F
    CHECK(report::decide(facts(false, false, true, true, false)) == Verdict::both_roundoff);
    {
        report::Evidence a = facts(false, true, true);
        a.pre_asymptotic = true;  // A before F and O: the departure is the sequence's own drift
        CHECK(report::decide(a) == Verdict::pre_asymptotic);
        a.paper_agrees = true;  // P with O: reproduced wins
        CHECK(report::decide(a) == Verdict::reproduced);
    }
    // ours outside our own bound: differs, whatever the digits say
    CHECK(report::decide(facts(true, true, false)) == Verdict::differs);
    CHECK(report::decide(facts(false, true, false)) == Verdict::differs);
    // the paper claims what round-off cannot produce
    CHECK(report::decide(facts(false, true, true, false)) == Verdict::differs);
    // ... unless it agrees with the exact value (C is not asked then)
    CHECK(report::decide(facts(true, true, true, false)) == Verdict::reproduced);
    // a misprint overrides everything
    CHECK(report::decide(facts(true, true, true, true, false, "row inconsistent")) == Verdict::misprint);
    CHECK(report::decide(facts(false, false, false, false, false, "extra cell")) == Verdict::misprint);
}

TEST_CASE("verdicts: names and the stated table", "[report][verdict]") {
    std::vector<std::string> names;
    for (const Verdict v : report::all_verdicts()) names.push_back(report::verdict_name(v));
    CHECK(names == std::vector<std::string>{"reproduced", "paper-roundoff", "our-roundoff", "both-roundoff", "misprint",
                                            "differs", "pre-asymptotic"});
    std::string text;
    for (const auto& line : report::decision_table_text()) text += line + "\n";
    for (const auto& name : names) CHECK(text.find(name) != std::string::npos);
    CHECK(report::decision_table_latex().find("paper-roundoff") != std::string::npos);
}
