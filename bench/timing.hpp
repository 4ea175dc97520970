// Timing helpers of the benchmark and of the work-precision program: medians of repeats, batches
// for calls too short for the clock, a progress line on a terminal, number text. Process CPU time
// and the machine's description come from solver/cpu_time.hpp (why CPU time: see there).
#pragma once

#include <chrono>
#include <cstdio>
#include <string>
#include <vector>

#include <unistd.h>

#include "cpu_time.hpp"
#include "format/table_text.hpp"

namespace bench {

using sph::cpu_model;
using sph::cpu_seconds;
using sph::load_average;
using sph::machine_text;
using sph::median;
using sph::online_cpus;

struct Timing {
    double median_seconds = 0;  // per call
    int repeats = 0;            // samples the median is taken over
    long batch = 1;             // calls per sample (short operations are batched)
};

// Median CPU seconds of one call of f. Each sample runs f `batch` times, batch doubled until a
// sample lasts at least `min_sample_seconds` (the clock's granularity and the call overhead of the
// clock are then negligible); `repeats` samples after that calibration, which counts as the first.
template <class F>
Timing time_calls(F&& f, int repeats, double min_sample_seconds = 2e-3) {
    Timing timing;
    long batch = 1;
    std::vector<double> samples;
    for (;;) {
        const double start = cpu_seconds();
        for (long k = 0; k < batch; ++k) f();
        const double elapsed = cpu_seconds() - start;
        if (elapsed >= min_sample_seconds || batch >= (1L << 30)) {
            samples.push_back(elapsed / static_cast<double>(batch));
            break;
        }
        batch *= 2;
    }
    while (static_cast<int>(samples.size()) < repeats) {
        const double start = cpu_seconds();
        for (long k = 0; k < batch; ++k) f();
        samples.push_back((cpu_seconds() - start) / static_cast<double>(batch));
    }
    timing.median_seconds = median(samples);
    timing.repeats = static_cast<int>(samples.size());
    timing.batch = batch;
    return timing;
}

// Keeps a result alive so that the compiler cannot drop the computation that made it.
template <class T>
void keep(const T& value) {
    asm volatile("" : : "g"(&value) : "memory");
}

// One progress line on stderr, only when stderr is a terminal (CI logs and make -j stay quiet).
class Progress {
public:
    explicit Progress(std::string program) : program_(std::move(program)), enabled_(::isatty(STDERR_FILENO) == 1) {}
    ~Progress() { clear(); }
    Progress(const Progress&) = delete;
    Progress& operator=(const Progress&) = delete;

    void show(const std::string& what) {
        if (!enabled_) return;
        const auto now = std::chrono::steady_clock::now();
        if (shown_ && now - last_ < std::chrono::milliseconds(200)) return;
        last_ = now;
        std::string line = program_ + ": " + what;
        if (line.size() > 78) line.resize(78);
        std::fprintf(stderr, "\r%-78s", line.c_str());
        std::fflush(stderr);
        shown_ = true;
    }
    void clear() {
        if (enabled_ && shown_) std::fprintf(stderr, "\r%78s\r", "");
        shown_ = false;
    }

private:
    std::string program_;
    bool enabled_;
    bool shown_ = false;
    std::chrono::steady_clock::time_point last_{};
};

// "%.3e" text of a time or ratio.
inline std::string sci(double x, int digits = 3) { return levels::scientific_text(x, digits); }

inline std::string fixed(double x, int decimals) { return levels::fixed_text(x, decimals); }

}  // namespace bench
