#include "atomic_file.hpp"

#include "errors.hpp"

#include <atomic>
#include <cerrno>
#include <climits>
#include <csignal>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <fcntl.h>
#include <iostream>
#include <optional>
#include <random>
#include <stdexcept>
#include <sys/stat.h>
#include <unistd.h>

namespace levels {

namespace {

// --- The signal handler ------------------------------------------------------------------------

// The temporary files alive at this moment, for the handler. A handler may only call
// async-signal-safe functions: it reads these pointers (lock-free atomics), unlinks, restores the
// default action and raises the signal again.
constexpr int signal_slots = 8;
std::atomic<const char*> registered[signal_slots];

// Every signal whose default action ends the process and that a handler can catch (signal(7)):
// the terminal and kill(1) ones, the timers, the resource limits (SIGXFSZ under `ulimit -f`,
// SIGXCPU under `ulimit -t`), a broken pipe, and the faults, after which the default action
// still dumps core. The real-time signals SIGRTMIN..SIGRTMAX terminate too; they are added at
// run time (glibc reserves the first few, so SIGRTMIN is not a constant). SIGKILL and SIGSTOP
// cannot be caught: a SIGKILL leaves the temporary file behind.
constexpr int fixed_cleanup_signals[] = {SIGHUP,  SIGINT,  SIGQUIT, SIGILL,    SIGTRAP, SIGABRT, SIGBUS,
                                         SIGFPE,  SIGUSR1, SIGSEGV, SIGUSR2,   SIGPIPE, SIGALRM, SIGTERM,
                                         SIGSTKFLT, SIGXCPU, SIGXFSZ, SIGVTALRM, SIGPROF, SIGPOLL, SIGPWR, SIGSYS};

template <class Visit>
void for_each_cleanup_signal(Visit visit) {
    for (const int signal_number : fixed_cleanup_signals) visit(signal_number);
    for (int signal_number = SIGRTMIN; signal_number <= SIGRTMAX; ++signal_number) visit(signal_number);
}

sigset_t cleanup_signal_set() {
    sigset_t set;
    sigemptyset(&set);
    for_each_cleanup_signal([&](int signal_number) { sigaddset(&set, signal_number); });
    return set;
}

void remove_registered() noexcept {
    for (auto& slot : registered) {
        const char* path = slot.load();
        if (path) ::unlink(path);
    }
}

extern "C" void remove_temporaries_and_reraise(int signal_number) {
    const int saved_errno = errno;
    remove_registered();
    struct sigaction default_action {};
    default_action.sa_handler = SIG_DFL;
    sigemptyset(&default_action.sa_mask);
    ::sigaction(signal_number, &default_action, nullptr);
    // Blocked while the handler runs: delivered, with the default action, when it returns (a
    // fault's instruction then runs again and faults under the default action).
    ::raise(signal_number);
    errno = saved_errno;
}

// Installs the handler once, for the signals whose action is still the default: an ignored
// SIGHUP (nohup) stays ignored, and a program's own handler stays in place.
void install_handler_once() {
    static bool installed = false;
    if (installed) return;
    installed = true;
    const sigset_t all = cleanup_signal_set();
    for_each_cleanup_signal([&](int signal_number) {
        struct sigaction current {};
        if (::sigaction(signal_number, nullptr, &current) != 0) return;
        if ((current.sa_flags & SA_SIGINFO) || current.sa_handler != SIG_DFL) return;
        struct sigaction action {};
        action.sa_handler = remove_temporaries_and_reraise;
        action.sa_mask = all;
        // SA_NODEFER is not set: the signal itself stays blocked until the handler returns.
        ::sigaction(signal_number, &action, nullptr);
    });
}

// Blocks the cleanup signals for its lifetime, so that creating (or renaming) a temporary file
// and registering (or unregistering) it happen as one step for the handler. (The faults are in
// the set too, but only a few system calls run under the block, and they do not fault.)
class SignalsBlocked {
public:
    SignalsBlocked() {
        const sigset_t set = cleanup_signal_set();
        ::sigprocmask(SIG_BLOCK, &set, &previous_);
    }
    ~SignalsBlocked() { ::sigprocmask(SIG_SETMASK, &previous_, nullptr); }
    SignalsBlocked(const SignalsBlocked&) = delete;
    SignalsBlocked& operator=(const SignalsBlocked&) = delete;

private:
    sigset_t previous_;
};

int register_temporary(const char* path) {
    for (int i = 0; i < signal_slots; ++i) {
        const char* expected = nullptr;
        if (registered[i].compare_exchange_strong(expected, path)) return i;
    }
    return -1;  // more than signal_slots outputs at once: this one is still removed on errors
}

void unregister_temporary(int slot) {
    if (slot >= 0) registered[slot].store(nullptr);
}

// --- Where the path leads ----------------------------------------------------------------------

enum class Kind { standard_output, descriptor, direct, replace, create };

struct Target {
    Kind kind = Kind::create;
    std::string path;  // the final path (links followed)
    int fd = -1;       // Kind::descriptor
    struct stat existing {};  // Kind::replace
};

// "/dev/stdout" -> 1, "/dev/fd/3" -> 3, "/proc/self/fd/2" -> 2; nullopt for other paths.
std::optional<int> descriptor_alias(const std::string& path) {
    if (path == "/dev/stdout") return 1;
    if (path == "/dev/stderr") return 2;
    for (const std::string prefix : {"/dev/fd/", "/proc/self/fd/", "/proc/thread-self/fd/"}) {
        if (path.compare(0, prefix.size(), prefix) != 0) continue;
        const std::string number = path.substr(prefix.size());
        if (number.empty() || number.size() > 9 || number.find_first_not_of("0123456789") != std::string::npos)
            return std::nullopt;
        return std::stoi(number);
    }
    return std::nullopt;
}

std::string directory_of(const std::string& path) {
    const std::size_t slash = path.find_last_of('/');
    if (slash == std::string::npos) return ".";
    if (slash == 0) return "/";
    return path.substr(0, slash);
}

std::string mode_text(mode_t mode) {
    char text[8];
    std::snprintf(text, sizeof text, "%04o", static_cast<unsigned>(mode & 07777));
    return text;
}

[[noreturn]] void refuse(const std::string& path, const std::string& why) {
    throw std::runtime_error(path + ": " + why);
}

Target resolve(const std::string& path) {
    Target target;
    if (path.empty() || path == "-") {
        target.kind = Kind::standard_output;
        return target;
    }
    std::string current = path;
    for (int links = 0;; ++links) {
        if (const auto fd = descriptor_alias(current)) {
            if (::fcntl(*fd, F_GETFD) < 0)
                refuse(path, "descriptor " + std::to_string(*fd) + " is not open (nothing to write to)");
            target.kind = Kind::descriptor;
            target.fd = *fd;
            target.path = current;
            return target;
        }
        struct stat status {};
        if (::lstat(current.c_str(), &status) != 0) {
            if (errno != ENOENT) refuse(path, std::string("cannot write: ") + std::strerror(errno));
            target.kind = Kind::create;  // a new path, or where a dangling link points
            target.path = current;
            return target;
        }
        if (S_ISLNK(status.st_mode)) {
            if (links == 40) refuse(path, "more than 40 symbolic links in a row (a loop?)");
            std::string link(PATH_MAX, '\0');
            const ssize_t length = ::readlink(current.c_str(), link.data(), link.size());
            if (length < 0) refuse(path, std::string("cannot read the symbolic link: ") + std::strerror(errno));
            link.resize(static_cast<std::size_t>(length));
            current = !link.empty() && link.front() == '/' ? link : directory_of(current) + "/" + link;
            continue;
        }
        target.path = current;
        const std::string where = current == path ? path : path + " (which leads to " + current + ")";
        if (S_ISDIR(status.st_mode)) refuse(where, "is a directory (give the output a file name)");
        if (!S_ISREG(status.st_mode)) {
            target.kind = Kind::direct;
            return target;
        }
        if (::access(current.c_str(), W_OK) != 0)
            refuse(where, std::string("cannot write: ") + std::strerror(errno) +
                              " (make the file writable or choose another output)");
        if ((status.st_mode & (S_IWUSR | S_IWGRP | S_IWOTH)) == 0)
            refuse(where, "the file is read-only (mode " + mode_text(status.st_mode) +
                              "); make it writable (chmod u+w) or choose another output");
        target.kind = Kind::replace;
        target.existing = status;
        return target;
    }
}

// ".sphrre-XXXXXX.tmp" with random letters and digits.
std::string temporary_name() {
    static const char letters[] = "abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMNOPQRSTUVWXYZ0123456789";
    static std::mt19937_64 generator{std::random_device{}() ^ (static_cast<std::uint64_t>(::getpid()) << 32)};
    std::string name = ".sphrre-";
    std::uniform_int_distribution<int> pick(0, static_cast<int>(sizeof letters) - 2);
    for (int i = 0; i < 6; ++i) name += letters[pick(generator)];
    return name + ".tmp";
}

void write_all(int fd, std::string_view text, int& error) {
    const char* data = text.data();
    std::size_t left = text.size();
    error = 0;
    while (left > 0) {
        const ssize_t written = ::write(fd, data, left);
        if (written < 0) {
            if (errno == EINTR) continue;
            error = errno;
            return;
        }
        data += written;
        left -= static_cast<std::size_t>(written);
    }
}

}  // namespace

AtomicOutput::AtomicOutput(const std::string& path) : path_(path) {
    const Target target = resolve(path);
    final_ = target.path;
    {
        struct stat status {};
        bool known = false;
        if (target.kind == Kind::standard_output || target.kind == Kind::descriptor) {
            known = ::fstat(target.kind == Kind::descriptor ? target.fd : STDOUT_FILENO, &status) == 0;
        } else if (target.kind == Kind::create) {
            known = ::stat(directory_of(final_).c_str(), &status) == 0;
            const std::size_t slash = final_.find_last_of('/');
            new_name_ = slash == std::string::npos ? final_ : final_.substr(slash + 1);
        } else {
            known = ::stat(final_.c_str(), &status) == 0;
        }
        if (known) {
            has_identity_ = true;
            character_device_ = new_name_.empty() && S_ISCHR(status.st_mode);
            device_ = status.st_dev;
            inode_ = status.st_ino;
        }
    }
    switch (target.kind) {
        case Kind::standard_output:
            to_stdout_ = true;
            return;
        case Kind::descriptor:
            std::cout << std::flush;  // what the program printed comes first
            fd_ = target.fd;
            return;
        case Kind::direct:
            fd_ = ::open(final_.c_str(), O_WRONLY | O_NOCTTY | O_CLOEXEC);
            if (fd_ < 0) fail("cannot open for writing", errno);
            owns_fd_ = true;
            return;
        case Kind::replace:
        case Kind::create:
            break;
    }
    install_handler_once();
    const std::string directory = directory_of(final_);
    for (int attempt = 0; fd_ < 0; ++attempt) {
        const std::string candidate = directory + "/" + temporary_name();
        const SignalsBlocked blocked;
        // 0666: the kernel applies the umask (and a directory's default ACL) as for any new file.
        const int fd = ::open(candidate.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC | O_NOCTTY, 0666);
        if (fd < 0) {
            if (errno == EEXIST && attempt < 100) continue;
            fail("cannot create a temporary file in " + directory, errno);
        }
        fd_ = fd;
        owns_fd_ = true;
        temporary_ = candidate;
        signal_slot_ = register_temporary(temporary_.c_str());
    }
    if (target.kind == Kind::replace) {
        // As open(2) on an existing file: its mode (and, where permitted, its owner) stay.
        if (::fchmod(fd_, target.existing.st_mode & 0777) != 0) fail("cannot set the mode of the temporary file", errno);
        if (target.existing.st_uid != ::geteuid() || target.existing.st_gid != ::getegid()) {
            if (::fchown(fd_, target.existing.st_uid, target.existing.st_gid) != 0) {
                // Not permitted: the file becomes ours, as with any replacement by rename.
            }
        }
    }
}

AtomicOutput::~AtomicOutput() {
    if (!committed_) discard();
}

void AtomicOutput::discard() noexcept {
    if (owns_fd_ && fd_ >= 0) ::close(fd_);
    fd_ = -1;
    if (!temporary_.empty()) {
        const SignalsBlocked blocked;
        ::unlink(temporary_.c_str());
        unregister_temporary(signal_slot_);
        signal_slot_ = -1;
        temporary_.clear();
    }
}

void AtomicOutput::fail(const std::string& what, int error) {
    discard();
    committed_ = true;  // nothing left to remove
    const std::string where = final_.empty() || final_ == path_ ? path_ : path_ + " (which leads to " + final_ + ")";
    throw std::runtime_error(where + ": " + what + ": " + std::strerror(error));
}

void AtomicOutput::write(std::string_view text) {
    if (committed_) throw std::logic_error("AtomicOutput::write after commit");
    if (to_stdout_) {
        std::cout.write(text.data(), static_cast<std::streamsize>(text.size()));
        if (!std::cout) throw std::runtime_error("cannot write to standard output");
        return;
    }
    int error = 0;
    write_all(fd_, text, error);
    if (error != 0) fail("write failed", error);
}

bool AtomicOutput::same_target(const AtomicOutput& other) const {
    if (!has_identity_ || !other.has_identity_ || character_device_ || other.character_device_) return false;
    return device_ == other.device_ && inode_ == other.inode_ && new_name_ == other.new_name_;
}

void AtomicOutput::finish() {
    if (committed_ || finished_ || to_stdout_ || temporary_.empty()) return;
    if (::fsync(fd_) != 0) fail("cannot flush the temporary file to disk", errno);
    const int fd = fd_;
    fd_ = -1;
    if (::close(fd) != 0) fail("cannot finish the temporary file", errno);
    finished_ = true;
}

void AtomicOutput::commit() {
    if (committed_) return;
    if (to_stdout_) {
        std::cout << std::flush;
        committed_ = true;
        if (!std::cout) throw std::runtime_error("cannot write to standard output");
        return;
    }
    if (temporary_.empty()) {  // written directly
        if (owns_fd_ && ::close(fd_) != 0) {
            const int error = errno;
            fd_ = -1;
            fail("cannot finish writing", error);
        }
        fd_ = -1;
        committed_ = true;
        return;
    }
    finish();
    {
        const SignalsBlocked blocked;
        if (std::rename(temporary_.c_str(), final_.c_str()) != 0) {
            const int error = errno;
            ::unlink(temporary_.c_str());
            unregister_temporary(signal_slot_);
            temporary_.clear();
            fail("cannot rename the temporary file into place", error);
        }
        unregister_temporary(signal_slot_);
        signal_slot_ = -1;
        temporary_.clear();
    }
    committed_ = true;
    // The rename itself reaches the disk with the directory; a failure here loses nothing that
    // the rename did not already make visible.
    const int directory = ::open(directory_of(final_).c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
    if (directory >= 0) {
        (void)::fsync(directory);
        ::close(directory);
    }
}

void remove_temporary_files() noexcept { remove_registered(); }

std::vector<std::unique_ptr<AtomicOutput>> open_outputs(const std::vector<std::string>& paths,
                                                         const std::vector<std::string>& options) {
    std::vector<std::unique_ptr<AtomicOutput>> outputs;
    for (std::size_t i = 0; i < paths.size(); ++i) {
        auto output = std::make_unique<AtomicOutput>(paths[i]);
        const std::string name = i < options.size() ? options[i] + " " + paths[i] : paths[i];
        for (std::size_t k = 0; k < outputs.size(); ++k)
            if (output->same_target(*outputs[k]))
                throw UsageError(name + ": the same file as " +
                                 (k < options.size() ? options[k] + " " + paths[k] : paths[k]) +
                                 " (give each output a file of its own)");
        outputs.push_back(std::move(output));
    }
    return outputs;
}

void commit_together(std::vector<std::unique_ptr<AtomicOutput>>& outputs) {
    for (auto& output : outputs) output->finish();
    for (auto& output : outputs) output->commit();
}

void write_file_atomically(const std::string& path, const std::string& text) {
    AtomicOutput output(path);
    output.write(text);
    output.commit();
}

}  // namespace levels
