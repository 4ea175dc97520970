#include "options.hpp"

#include <algorithm>
#include <cctype>
#include <charconv>
#include <functional>
#include <iostream>
#include <sstream>

#include <boost/program_options.hpp>

#include "errors.hpp"
#include "program.hpp"

namespace cli {

namespace po = boost::program_options;

struct Options::State {
    std::string program, usage, about;
    po::options_description named{"Options", 100, 50};
    po::positional_options_description positional;
    std::string positional_name;
    int positional_max = 0;
    std::vector<std::string>* positional_target = nullptr;
    std::vector<std::string> required;
    po::variables_map map;
    // Applied after a successful parse, in declaration order: copy or convert each given value.
    std::vector<std::function<void(const po::variables_map&)>> apply;
    bool help = false;
    bool version = false;

    std::string hint() const { return " (run " + program + " --help)"; }
};

namespace {

std::string long_name_of(const std::string& names) { return names.substr(0, names.find(',')); }

// Edit distance with adjacent transpositions (optimal string alignment): "vra" is one edit from
// "var". For the suggestion of an unknown option.
std::size_t edit_distance(const std::string& a, const std::string& b) {
    std::vector<std::vector<std::size_t>> d(a.size() + 1, std::vector<std::size_t>(b.size() + 1));
    for (std::size_t i = 0; i <= a.size(); ++i) d[i][0] = i;
    for (std::size_t j = 0; j <= b.size(); ++j) d[0][j] = j;
    for (std::size_t i = 1; i <= a.size(); ++i)
        for (std::size_t j = 1; j <= b.size(); ++j) {
            d[i][j] = std::min({d[i - 1][j] + 1, d[i][j - 1] + 1, d[i - 1][j - 1] + (a[i - 1] == b[j - 1] ? 0 : 1)});
            if (i > 1 && j > 1 && a[i - 1] == b[j - 2] && a[i - 2] == b[j - 1])
                d[i][j] = std::min(d[i][j], d[i - 2][j - 2] + 1);
        }
    return d[a.size()][b.size()];
}

// The declared long option nearest to `given` ("--order" -> "orders"): a prefix of it, or within
// two edits (one for names of up to four letters); "" if none is that near.
std::string nearest_option(const po::options_description& options, std::string given) {
    while (!given.empty() && given.front() == '-') given.erase(given.begin());
    given = given.substr(0, given.find('='));
    if (given.empty()) return "";
    std::string best;
    std::size_t best_distance = given.size() <= 4 ? 2 : 3;
    for (const auto& option : options.options()) {
        const std::string name = option->long_name();
        if (name.empty()) continue;
        const std::size_t distance = name.rfind(given, 0) == 0 ? 0 : edit_distance(given, name);
        if (distance < best_distance) {
            best_distance = distance;
            best = name;
        }
    }
    return best;
}

}  // namespace

long parse_integer(const std::string& what, const std::string& text, long min, long max) {
    long value = 0;
    const char* first = text.data();
    const char* last = first + text.size();
    const auto [end, error] = std::from_chars(first, last, value);
    if (first == last || error != std::errc() || end != last)
        throw levels::UsageError(what + " '" + text + "': expected a whole number");
    if (value < min || value > max)
        throw levels::UsageError(what + " " + text + ": must be between " + std::to_string(min) + " and " +
                                 std::to_string(max));
    return value;
}

std::pair<long, long> parse_range(const std::string& option, const std::string& text) {
    const std::size_t colon = text.find(':');
    const auto whole = [&](std::size_t first, std::size_t last, long& value) {
        if (first == last || !std::isdigit(static_cast<unsigned char>(text[first]))) return false;
        const auto [end, error] = std::from_chars(text.data() + first, text.data() + last, value);
        return error == std::errc() && end == text.data() + last;
    };
    long a = 0, b = 0;
    if (colon == std::string::npos || !whole(0, colon, a) || !whole(colon + 1, text.size(), b))
        throw levels::UsageError(option + " '" + text + "': expected A:B with whole numbers, e.g. 3:16");
    return {a, b};
}

std::pair<std::string, std::string> parse_binding(const std::string& option, const std::string& text,
                                                  const std::string& form) {
    const std::size_t equals = text.find('=');
    if (equals == std::string::npos || equals == 0 || equals + 1 == text.size())
        throw levels::UsageError(option + " '" + text + "': expected " + form);
    return {text.substr(0, equals), text.substr(equals + 1)};
}

Options::Options(std::string program, std::string usage, std::string about) : state_(std::make_unique<State>()) {
    state_->program = std::move(program);
    state_->usage = std::move(usage);
    state_->about = std::move(about);
    state_->named.add_options()("help,h", po::bool_switch(&state_->help), "print this help and exit")(
        "version", po::bool_switch(&state_->version), "print the version and exit");
}

Options::~Options() = default;

Options& Options::flag(const std::string& names, bool& target, const std::string& help) {
    state_->named.add_options()(names.c_str(), po::bool_switch(), help.c_str());
    const std::string name = long_name_of(names);
    state_->apply.push_back([name, &target](const po::variables_map& map) {
        if (map[name].as<bool>()) target = true;
    });
    return *this;
}

Options& Options::text(const std::string& names, std::string& target, const std::string& metavar,
                       const std::string& help) {
    state_->named.add_options()(names.c_str(), po::value<std::string>()->value_name(metavar), help.c_str());
    const std::string name = long_name_of(names);
    state_->apply.push_back([name, &target](const po::variables_map& map) {
        if (map.count(name)) target = map[name].as<std::string>();
    });
    return *this;
}

Options& Options::text(const std::string& names, std::optional<std::string>& target, const std::string& metavar,
                       const std::string& help) {
    state_->named.add_options()(names.c_str(), po::value<std::string>()->value_name(metavar), help.c_str());
    const std::string name = long_name_of(names);
    state_->apply.push_back([name, &target](const po::variables_map& map) {
        if (map.count(name)) target = map[name].as<std::string>();
    });
    return *this;
}

Options& Options::texts(const std::string& names, std::vector<std::string>& target, const std::string& metavar,
                        const std::string& help) {
    state_->named.add_options()(names.c_str(), po::value<std::vector<std::string>>()->value_name(metavar),
                                help.c_str());
    const std::string name = long_name_of(names);
    state_->apply.push_back([name, &target](const po::variables_map& map) {
        if (map.count(name)) target = map[name].as<std::vector<std::string>>();
    });
    return *this;
}

Options& Options::integer(const std::string& names, long& target, long min, long max, const std::string& metavar,
                          const std::string& help) {
    state_->named.add_options()(names.c_str(), po::value<std::string>()->value_name(metavar), help.c_str());
    const std::string name = long_name_of(names);
    state_->apply.push_back([name, &target, min, max](const po::variables_map& map) {
        if (map.count(name)) target = parse_integer("--" + name, map[name].as<std::string>(), min, max);
    });
    return *this;
}

Options& Options::integer(const std::string& names, std::optional<long>& target, long min, long max,
                          const std::string& metavar, const std::string& help) {
    state_->named.add_options()(names.c_str(), po::value<std::string>()->value_name(metavar), help.c_str());
    const std::string name = long_name_of(names);
    state_->apply.push_back([name, &target, min, max](const po::variables_map& map) {
        if (map.count(name)) target = parse_integer("--" + name, map[name].as<std::string>(), min, max);
    });
    return *this;
}

Options& Options::positional(const std::string& metavar, std::vector<std::string>& target, int max_count) {
    state_->positional_name = metavar;
    state_->positional_max = max_count;
    state_->positional_target = &target;
    state_->positional.add("positional-arguments", max_count);
    return *this;
}

Options& Options::require(const std::string& long_name) {
    state_->required.push_back(long_name);
    return *this;
}

Options::Outcome Options::parse(const std::vector<std::string>& arguments) {
    State& s = *state_;
    po::options_description all;
    all.add(s.named);
    if (s.positional_target)
        all.add_options()("positional-arguments", po::value<std::vector<std::string>>(), "");
    try {
        po::store(po::command_line_parser(arguments)
                      .options(all)
                      .positional(s.positional)
                      .style(po::command_line_style::default_style & ~po::command_line_style::allow_guessing)
                      .run(),
                  s.map);
        po::notify(s.map);
    } catch (const po::too_many_positional_options_error&) {
        throw levels::UsageError("too many arguments: " + s.program + " takes at most " +
                                 std::to_string(s.positional_max) + " " + s.positional_name + s.hint());
    } catch (const po::unknown_option& error) {
        const std::string near = nearest_option(s.named, error.get_option_name());
        throw levels::UsageError(std::string(error.what()) + (near.empty() ? "" : ": did you mean --" + near + "?") +
                                 s.hint());
    } catch (const po::error& error) {
        throw levels::UsageError(std::string(error.what()) + s.hint());
    }
    if (s.help) {
        std::cout << help_text() << std::flush;
        return Outcome::done;
    }
    if (s.version) {
        std::cout << s.program << " (" << project_name() << ") " << version_number() << "\n" << std::flush;
        return Outcome::done;
    }
    for (const auto& name : s.required)
        if (!s.map.count(name)) throw levels::UsageError("--" + name + " is required" + s.hint());
    for (const auto& apply : s.apply) apply(s.map);
    if (s.positional_target && s.map.count("positional-arguments"))
        *s.positional_target = s.map["positional-arguments"].as<std::vector<std::string>>();
    return Outcome::run;
}

bool Options::given(const std::string& long_name) const { return state_->map.count(long_name) > 0; }

std::string Options::help_text() const {
    std::ostringstream out;
    out << state_->usage;
    if (!state_->usage.empty() && state_->usage.back() != '\n') out << '\n';
    if (!state_->about.empty()) out << '\n' << state_->about << (state_->about.back() == '\n' ? "" : "\n");
    out << '\n' << state_->named;
    return out.str();
}

}  // namespace cli
