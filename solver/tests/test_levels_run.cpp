// The run layer (levels_run.hpp): the levels file the program writes in every precision and with
// every option, its provenance, the field of one level, the output forms, the timing file and the
// progress estimate. Oracles: the discrete closed forms (closed_forms.hpp), bc's exp(1/2), the
// 100-digit run for the lower precisions, the particle set itself.
#include <catch2/catch.hpp>

#include <limits>
#include <sstream>
#include <string>
#include <vector>

#include "cli.hpp"
#include "heat_solver.hpp"
#include "kernels.hpp"
#include "particles.hpp"
#include "program.hpp"
#include "progress.hpp"
#include "closed_forms.hpp"
#include "errors.hpp"
#include "levels_file.hpp"
#include "levels_run.hpp"
#include "run_options.hpp"
#include "near.hpp"
#include "precision.hpp"

using levels::float128;
using levels::real100;

using testing::options_for;

TEST_CASE("a levels file for case I: provenance, columns, one row per level", "[levels_run]") {
    const std::string text = sph::run_text(options_for(sph::HeatCase::I, 3, 6));
    std::istringstream in(text);
    std::string first_line;
    std::getline(in, first_line);
    CHECK(first_line == "# solver --case I --kernel cubic --levels 3:6 --precision float128; type float128; digits 36; " +
                          std::string(cli::version_text()));
    in.seekg(0);
    const levels::LevelsTable table = levels::read_levels(in, "case I");
    CHECK(table.columns == std::vector<std::string>{"Np", "h", "psi_mid", "psi_mean", "exact_mid", "exact_mean"});
    REQUIRE(table.rows.size() == 4);
    CHECK(table.rows[0][0] == "8");
    CHECK(table.rows[0][1] == "1.25000000000000000000000000000000000e-01");
    // The numbers read back are the discrete closed forms to round-off, and the exact values.
    const auto mid = table.column<float128>("psi_mid");
    const auto exact_mid = table.column<float128>("exact_mid");
    for (int level = 3; level <= 6; ++level) {
        const auto oracle = closed_form::discrete_solution<levels::real50>(sph::HeatCase::I, std::size_t(1) << level);
        const float128 expected(oracle.mid.str(40, std::ios_base::scientific).c_str());
        CHECK(testing::near_relative(mid[level - 3], expected, float128(64) * testing::epsilon<float128>()));
    }
    // exp(1/2) from `echo "scale=50; e(0.5)" | bc -l`, within an ulp of the binary128 written.
    const float128 exp_half("1.64872127070012814684865078781416357165377610071014");
    CHECK(testing::near_relative(exact_mid[0], exp_half, float128(2) * testing::epsilon<float128>()));
    CHECK(exact_mid[0] == exact_mid[3]);
}

TEST_CASE("the field of one level: x psi exact, N_p + 1 rows", "[levels_run]") {
    sph::RunOptions options = options_for(sph::HeatCase::III, 4, 4);
    options.field = true;
    options.precision = levels::Precision::double_;
    options.kernel = sph::KernelName::quartic;
    const std::string text = sph::run_text(options);
    std::istringstream in(text);
    const levels::LevelsTable table = levels::read_levels(in, "field");
    CHECK(table.comments.front() == " solver --case III --kernel quartic --levels 4:4 --precision double --field; type double; digits 17; " +
                                        std::string(cli::version_text()));
    CHECK(table.columns == std::vector<std::string>{"x", "psi", "exact"});
    CHECK(table.rows.size() == 17);
    CHECK(table.rows.front()[0] == "0.0000000000000000e+00");
    CHECK(table.rows.back()[0] == "1.0000000000000000e+00");
}

TEST_CASE("every precision produces a levels file", "[levels_run]") {
    for (auto precision : {levels::Precision::double_, levels::Precision::long_double, levels::Precision::float128,
                           levels::Precision::digits50, levels::Precision::digits100}) {
        sph::RunOptions options = options_for(sph::HeatCase::III, 3, 4);
        options.precision = precision;
        std::istringstream in(sph::run_text(options));
        const levels::LevelsTable table = levels::read_levels(in, levels::precision_name(precision));
        CHECK(table.rows.size() == 2);
    }
}

TEST_CASE("every option works in every precision", "[levels_run]") {
    struct Variant {
        sph::HeatCase which;
        sph::KernelName kernel;
        const char* k;
        const char* jitter;
        std::size_t fixed_steps, per_h;
        sph::InitialCondition initial;
    };
    const std::vector<Variant> variants = {
        {sph::HeatCase::I, sph::KernelName::quintic, "", "", 0, 1, sph::InitialCondition::sine},
        {sph::HeatCase::II, sph::KernelName::wendland_c2, "1.5", "", 0, 1, sph::InitialCondition::sine},
        {sph::HeatCase::I, sph::KernelName::gaussian, "", "0.2", 0, 1, sph::InitialCondition::sine},
        {sph::HeatCase::III, sph::KernelName::gaussian, "1.3", "0.2", 0, 1, sph::InitialCondition::sine},
        {sph::HeatCase::III, sph::KernelName::quartic, "", "", 100, 1, sph::InitialCondition::step},
        {sph::HeatCase::III, sph::KernelName::quintic, "2", "", 0, 3, sph::InitialCondition::step},
    };
    for (const Variant& v : variants) {
        sph::RunOptions o;
        o.which = v.which;
        o.kernel = v.kernel;
        o.first_level = 3;
        o.last_level = 5;
        o.smoothing_ratio = v.k;
        o.jitter = v.jitter;
        o.fixed_steps = v.fixed_steps;
        o.steps_per_spacing = v.per_h;
        o.initial = v.initial;
        o.precision = levels::Precision::digits100;
        std::istringstream reference_in(sph::run_text(o));
        const auto reference = levels::read_levels(reference_in, "reference").column<real100>("psi_mid");
        for (auto precision : {levels::Precision::double_, levels::Precision::long_double, levels::Precision::float128,
                               levels::Precision::digits50, levels::Precision::digits100}) {
            o.precision = precision;
            INFO(sph::canonical_command(o));
            std::istringstream in(sph::run_text(o));
            const levels::LevelsTable table = levels::read_levels(in, "variant");
            REQUIRE(table.rows.size() == 3);
            // The levels agree with the 100-digit run to the type's precision: 1e4 eps of the
            // solution's size (max |psi| <= e for case I, 1 otherwise).
            const real100 eps = levels::with_precision(precision, [](auto real) {
                return real100(std::numeric_limits<decltype(real)>::epsilon());
            });
            const auto mid = table.column<real100>("psi_mid");
            for (std::size_t g = 0; g < 3; ++g)
                CHECK(abs(mid[g] - reference[g]) <= real100(10000) * eps * 3);
        }
    }
}


TEST_CASE("the field of a jittered level: actual positions, sensor at 1/2", "[levels_run]") {
    sph::RunOptions o;
    o.which = sph::HeatCase::II;
    o.kernel = sph::KernelName::cubic;
    o.first_level = o.last_level = 5;
    o.field = true;
    o.jitter = "0.3";
    o.seed = 12;
    o.precision = levels::Precision::double_;
    std::istringstream in(sph::run_text(o));
    const levels::LevelsTable table = levels::read_levels(in, "field");
    CHECK(table.comments.front() ==
          " solver --case II --kernel cubic --levels 5:5 --precision double --jitter 0.3 --seed 12 --field; type double; "
          "digits 17; " +
              std::string(cli::version_text()));
    const auto x = table.column<double>("x");
    REQUIRE(x.size() == 33);
    CHECK(x[16] == 0.5);
    CHECK(x[1] != 1.0 / 32);
    const auto p = sph::jittered_particles<double>(32, 1.0, 0.3, 12);
    for (std::size_t i = 0; i < x.size(); ++i) CHECK(x[i] == p.positions[i]);
}


TEST_CASE("the timing file (--timing): one row per level, and the same levels file as without it", "[levels_run]") {
    sph::RunOptions options = options_for(sph::HeatCase::III, 3, 7);
    const std::string plain = sph::run(options).levels;
    options.timing_output = "timing.txt";  // the name only asks for the file; run() writes nothing
    const sph::RunOutput timed = sph::run(options);
    CHECK(timed.levels == plain);
    std::istringstream in(timed.timing);
    const levels::LevelsTable table = levels::read_levels(in, "timing");
    CHECK(table.comments.front() == " " + sph::provenance_line(options));
    CHECK(table.columns == std::vector<std::string>{"case", "precision", "Np", "h", "cpu_psi_s", "psi_samples",
                                                     "psi_batch", "cpu_psi_mean_s", "mean_samples", "mean_batch"});
    REQUIRE(table.rows.size() == 5);
    const auto seconds = table.column<double>("cpu_psi_s");
    const auto mean_seconds = table.column<double>("cpu_psi_mean_s");
    const auto batch = table.column<double>("psi_batch");
    for (std::size_t r = 0; r < table.rows.size(); ++r) {
        CHECK(table.rows[r][0] == "III");
        CHECK(table.rows[r][1] == "float128");
        CHECK(table.rows[r][2] == std::to_string(8u << r));
        CHECK(seconds[r] > 0);
        CHECK(mean_seconds[r] > 0);
        // The rule: a call under 2 ms is repeated in batches of at least 2 ms, 3 samples.
        if (seconds[r] < 2e-3) {
            CHECK(table.rows[r][5] == "3");
            CHECK(batch[r] * seconds[r] >= 0.5e-3);  // the median batch lasts about 2 ms, not far less
        }
    }
    CHECK(sph::run(options_for(sph::HeatCase::I, 3, 4)).timing.empty());
}

TEST_CASE("the output forms (--format csv, json): the same table", "[levels_run]") {
    sph::RunOptions options = options_for(sph::HeatCase::II, 3, 4);
    const std::string text = sph::run_text(options);
    options.format = *sph::parse_output_format("csv");
    const std::string csv = sph::run_text(options);
    options.format = *sph::parse_output_format("json");
    const std::string json = sph::run_text(options);
    CHECK(csv.find("Np,h,psi_mid,psi_mean,exact_mid,exact_mean\n") != std::string::npos);
    CHECK(json.rfind("[\n  {\"#provenance\": \"" + sph::provenance_line(options) + "\"", 0) == 0);
    // The numbers are the text file's.
    std::istringstream in(text);
    const levels::LevelsTable table = levels::read_levels(in, "text");
    for (const auto& row : table.rows)
        for (const auto& cell : row) {
            CHECK(csv.find(cell) != std::string::npos);
            CHECK(json.find("\"" + cell + "\"") != std::string::npos);
        }
}

TEST_CASE("the progress estimate: time left from the rate and the weights still to do", "[levels_run]") {
    // Weights 1, 4, 16 (case III quadruples per level); level 1 half done at 2 s per unit of weight:
    // (0.5 * 4 + 16) * 2 = 36 s.
    CHECK(sph::estimated_seconds_left({1, 4, 16}, 1, 0.5, 2.0) == 36.0);
    CHECK(sph::estimated_seconds_left({1, 4, 16}, 2, 1.0, 2.0) == 0.0);
    CHECK(sph::estimated_seconds_left({1, 2}, 0, 0.0, 0.5) == 1.5);
    CHECK(sph::time_left_text(3.2) == "about 4 s left");
    CHECK(sph::time_left_text(600) == "about 10 min left");
    CHECK(sph::time_left_text(7200) == "about 2.0 h left");
}
