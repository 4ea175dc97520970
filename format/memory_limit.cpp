#include "memory_limit.hpp"

#include <cstdio>
#include <fstream>
#include <sys/resource.h>
#include <unistd.h>

namespace levels {

namespace {

// The process's virtual size and data size in bytes (/proc/self/statm: size, resident, shared,
// text, lib, data, dirty, in pages); 0 where unknown.
void current_usage(double& virtual_bytes, double& data_bytes) {
    virtual_bytes = data_bytes = 0;
    std::ifstream statm("/proc/self/statm");
    double size = 0, resident = 0, shared = 0, text = 0, lib = 0, data = 0;
    if (!(statm >> size >> resident >> shared >> text >> lib >> data)) return;
    const double page = static_cast<double>(::sysconf(_SC_PAGESIZE));
    virtual_bytes = size * page;
    data_bytes = data * page;
}

}  // namespace

MemoryBound memory_bound() {
    MemoryBound bound;
    const long pages = ::sysconf(_SC_PHYS_PAGES), page = ::sysconf(_SC_PAGESIZE);
    bound.bytes = pages > 0 && page > 0 ? static_cast<double>(pages) * static_cast<double>(page) : 1e300;
    bound.name = "the physical memory";
    double virtual_bytes = 0, data_bytes = 0;
    current_usage(virtual_bytes, data_bytes);
    const struct {
        int resource;
        const char* name;
        double used;
    } limits[] = {{RLIMIT_AS, "the address-space limit (ulimit -v)", virtual_bytes},
                  {RLIMIT_DATA, "the data limit (ulimit -d)", data_bytes}};
    for (const auto& limit : limits) {
        struct rlimit value {};
        if (::getrlimit(limit.resource, &value) != 0 || value.rlim_cur == RLIM_INFINITY) continue;
        const double left = static_cast<double>(value.rlim_cur) - limit.used;
        if (left < bound.bytes) {
            bound.bytes = left > 0 ? left : 0;
            bound.name = limit.name;
        }
    }
    return bound;
}

std::string memory_text(double bytes) {
    const char* units[] = {"bytes", "kB", "MB", "GB", "TB", "PB", "EB"};
    int unit = 0;
    while (bytes >= 1000 && unit < 6) {
        bytes /= 1000;
        ++unit;
    }
    char text[48];
    if (unit == 0)
        std::snprintf(text, sizeof text, "%.0f %s", bytes, units[unit]);
    else
        std::snprintf(text, sizeof text, bytes < 10 ? "%.1f %s" : "%.0f %s", bytes, units[unit]);
    return text;
}

std::optional<std::string> memory_shortfall(double bytes_needed) {
    const MemoryBound bound = memory_bound();
    if (bytes_needed <= bound.bytes) return std::nullopt;
    return "needs about " + memory_text(bytes_needed) + " of memory, more than " + bound.name + " allows (" +
           memory_text(bound.bytes) + ")";
}

}  // namespace levels
