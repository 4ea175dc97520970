#include "levels_run_typed.hpp"

namespace sph::levels_run_detail {
template std::string levels_text<long double>(const RunOptions& options, bool show_progress);
}  // namespace sph::levels_run_detail
