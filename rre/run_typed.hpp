// rre::run in one working type: the mode's writer. run_TYPE.cpp instantiates it per type,
// so that the three working types (float128, 50 and 100 digits) compile in parallel.
#pragma once

#include "write_best.hpp"
#include "write_gci.hpp"
#include "write_lsq.hpp"
#include "write_report.hpp"
#include "write_triangle.hpp"

namespace rre::program {

template <class Real>
std::string run_typed(const Options& options, const levels::LevelsTable& table, const WorkingType& type) {
    switch (options.mode) {
        case Mode::table: return write_triangle<Real>(options, table, type);
        case Mode::best: return write_best<Real>(options, table, type);
        case Mode::gci: return write_gci<Real>(options, table, type);
        case Mode::lsq: return write_lsq<Real>(options, table, type);
        case Mode::report: return write_report<Real>(options, table, type);
    }
    return write_triangle<Real>(options, table, type);
}

}  // namespace rre::program
