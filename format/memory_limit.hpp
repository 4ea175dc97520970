// How much memory a run may use, for the programs' checks before they allocate: a run whose
// estimated need exceeds it is refused with one line instead of dying later (std::bad_alloc, an
// abort inside GMP, or the kernel's out-of-memory killer, which nothing can catch).
#pragma once

#include <optional>
#include <string>

namespace levels {

// The smallest of the machine's physical memory and the process's limits on its address space
// (RLIMIT_AS, `ulimit -v`) and on its data (RLIMIT_DATA, `ulimit -d`), less what the process
// already uses of the limit: bytes, and the name of that bound ("physical memory",
// "the address-space limit (ulimit -v)", ...).
struct MemoryBound {
    double bytes = 0;
    std::string name;
};
MemoryBound memory_bound();

// "1.6 GB" (decimal units, two significant digits at least).
std::string memory_text(double bytes);

// Nothing when `bytes_needed` fits in memory_bound(); else the problem, e.g.
// "needs about 96 GB, more than the physical memory (25 GB)".
std::optional<std::string> memory_shortfall(double bytes_needed);

}  // namespace levels
