#include "report_plot.hpp"

#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <fcntl.h>
#include <fstream>
#include <sstream>
#include <spawn.h>
#include <stdexcept>
#include <string>
#include <sys/wait.h>
#include <unistd.h>
#include <vector>

extern char** environ;

namespace rre::program {

namespace {

// A temporary directory removed with everything in it when the object goes.
class TemporaryDirectory {
public:
    TemporaryDirectory() {
        const char* base = std::getenv("TMPDIR");
        std::string pattern = std::string(base && *base ? base : "/tmp") + "/rre-report.XXXXXX";
        std::vector<char> name(pattern.begin(), pattern.end());
        name.push_back('\0');
        if (!::mkdtemp(name.data()))
            throw std::runtime_error("--report: cannot make a temporary directory in " + pattern.substr(0, pattern.size() - 7) +
                                     ": " + std::strerror(errno) + " (set TMPDIR to a writable directory)");
        path_ = name.data();
    }
    ~TemporaryDirectory() {
        for (const char* file : {"/plot.gp", "/plot.dat", "/plot.svg", "/plot.err"}) ::unlink((path_ + file).c_str());
        ::rmdir(path_.c_str());
    }
    const std::string& path() const { return path_; }

private:
    std::string path_;
};

void write_text(const std::string& path, const std::string& text) {
    std::ofstream out(path, std::ios::binary);
    out << text;
    if (!out.flush()) throw std::runtime_error("--report: cannot write " + path);
}

std::string read_text(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    std::ostringstream text;
    text << in.rdbuf();
    return text.str();
}

}  // namespace

std::string gnuplot_svg(const std::string& script, const std::string& data) {
    const TemporaryDirectory work;
    const std::string script_path = work.path() + "/plot.gp", data_path = work.path() + "/plot.dat";
    const std::string svg_path = work.path() + "/plot.svg", error_path = work.path() + "/plot.err";
    write_text(script_path, script);
    write_text(data_path, data);
    posix_spawn_file_actions_t actions;
    posix_spawn_file_actions_init(&actions);
    posix_spawn_file_actions_addopen(&actions, STDIN_FILENO, "/dev/null", O_RDONLY, 0);
    posix_spawn_file_actions_addopen(&actions, STDOUT_FILENO, svg_path.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0600);
    posix_spawn_file_actions_addopen(&actions, STDERR_FILENO, error_path.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0600);
    // DATA as a gnuplot string variable: the path holds no quote (mkdtemp's name in TMPDIR is
    // checked here), so "DATA='...'" is a literal.
    if (data_path.find('\'') != std::string::npos)
        throw std::runtime_error("--report: TMPDIR holds a quote; set TMPDIR to a plain directory");
    const std::string define = "DATA='" + data_path + "'";
    std::vector<std::string> arguments{"gnuplot", "-e", define, script_path};
    std::vector<char*> argv;
    for (auto& argument : arguments) argv.push_back(argument.data());
    argv.push_back(nullptr);
    pid_t child = 0;
    const int spawned = posix_spawnp(&child, "gnuplot", &actions, nullptr, argv.data(), environ);
    posix_spawn_file_actions_destroy(&actions);
    if (spawned != 0)
        throw std::runtime_error(std::string("gnuplot is needed for --report and cannot be run: ") +
                                 std::strerror(spawned) + " (install gnuplot, e.g. apt-get install gnuplot-nox)");
    int status = 0;
    while (::waitpid(child, &status, 0) < 0)
        if (errno != EINTR) throw std::runtime_error(std::string("--report: waiting for gnuplot: ") + std::strerror(errno));
    if (!WIFEXITED(status) || WEXITSTATUS(status) != 0) {
        std::string error = read_text(error_path);
        while (!error.empty() && (error.back() == '\n' || error.back() == ' ')) error.pop_back();
        const std::size_t last = error.rfind('\n');
        throw std::runtime_error("--report: gnuplot failed" +
                                 (error.empty() ? std::string() : ": " + error.substr(last == std::string::npos ? 0 : last + 1)));
    }
    std::string svg = read_text(svg_path);
    // The SVG element alone, without the XML declaration and DOCTYPE, to be inlined in HTML.
    const std::size_t start = svg.find("<svg");
    if (start == std::string::npos) throw std::runtime_error("--report: gnuplot wrote no SVG");
    return svg.substr(start);
}

}  // namespace rre::program
