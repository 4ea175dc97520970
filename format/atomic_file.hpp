// Output that appears whole or not at all, and never replaces what it should write to.
//
// Where `path` leads decides how it is written (docs/levels-format.md, "Output files"):
//   "-" or ""                         standard output
//   /dev/stdout, /dev/stderr,         that open descriptor, written directly (a shell's
//   /dev/fd/N, /proc/self/fd/N        `{ ...; prog -o /dev/stdout; } > f` keeps what came before)
//   a new path, or a regular file     a temporary file in the same directory, fsync, rename over
//                                     the path: an interrupted or failed run leaves the old file
//   a symbolic link                   followed (up to 40 links, dangling ones too) and the file
//                                     it leads to written as above: the link stays a link
//   a device, FIFO or socket          opened and written directly, never replaced (-o /dev/null)
//   a directory                       refused
//   a regular file without write      refused, as open(2) would (and also when root could write
//   permission                        it: a file of mode 0444 is read-only on purpose)
// A new file gets the mode open(2) gives, 0666 & ~umask; a replaced file keeps its mode. A hard
// link is broken by the rename: the other names keep the old content (atomic output cannot write
// in place).
//
// The temporary file is named ".sphrre-XXXXXX.tmp" (six letters or digits), whatever the target's
// name, so that any valid name has room; `make clean` removes stale ones with the glob
// temporary_file_glob. It is removed on every error path and on every signal whose default
// action ends the process and that can be caught (SIGINT, SIGTERM, SIGHUP, SIGQUIT, SIGUSR1/2,
// SIGALRM and the other timers, SIGXFSZ, SIGXCPU, SIGPIPE, the faults, the real-time signals;
// only where the signal's action was the default one), after which the signal kills the process
// as it would have. SIGKILL cannot be caught and leaves the temporary file behind.
#pragma once

#include <memory>
#include <string>
#include <string_view>
#include <vector>

namespace levels {

inline constexpr const char* temporary_file_glob = ".sphrre-*.tmp";

// Removes every temporary file of an AtomicOutput alive at this moment, without unregistering
// it: for a program about to end at once (_exit) on a failure it cannot return from, such as an
// allocation failure inside GMP. Async-signal-safe (unlink only).
void remove_temporary_files() noexcept;

// Writes `text` to `path` as described above; "-" or "" writes to standard output.
// Throws std::runtime_error (with the path and the system's reason) on failure.
void write_file_atomically(const std::string& path, const std::string& text);

// The same in pieces: the constructor resolves the target and creates the temporary file (or
// opens the device), write() appends, commit() makes the output appear. Destroyed without
// commit(), it removes the temporary file: nothing appears.
class AtomicOutput {
public:
    explicit AtomicOutput(const std::string& path);
    ~AtomicOutput();
    AtomicOutput(const AtomicOutput&) = delete;
    AtomicOutput& operator=(const AtomicOutput&) = delete;

    void write(std::string_view text);
    // The first half of commit(): the temporary file flushed to disk and closed, so that what
    // is left, the rename, can hardly fail. A program with several outputs calls it on every one
    // before it commits any (commit_together).
    void finish();
    void commit();

    // True when this output and `other` would write the same file: the same path, a link to it,
    // another spelling of it (./a, d/../a) or another hard link. Character devices never count
    // (two outputs may both go to /dev/null or a terminal).
    bool same_target(const AtomicOutput& other) const;
    const std::string& path() const { return path_; }

    // The temporary file being written, "" when the output is written directly.
    const std::string& temporary_path() const { return temporary_; }

private:
    std::string path_;        // as given, for messages
    std::string final_;       // where the output appears (the symbolic links followed)
    std::string temporary_;   // "" for direct output
    int fd_ = -1;
    bool owns_fd_ = false;    // false for standard output and /dev/fd/N
    bool to_stdout_ = false;  // "-": through std::cout, which the program may also use
    bool committed_ = false;
    bool finished_ = false;
    int signal_slot_ = -1;
    // What the output writes to, for same_target: the file's device and inode (an existing
    // file, a device, a descriptor), or the directory's and the new name (a file to create).
    bool has_identity_ = false;
    bool character_device_ = false;
    unsigned long long device_ = 0, inode_ = 0;
    std::string new_name_;  // "" when the file exists

    [[noreturn]] void fail(const std::string& what, int error);
    void discard() noexcept;
};

// Several outputs as one transaction, for a program with more than one (-o and --timing): each
// path resolved, checked and its temporary file created before any work, so that a bad one ends
// the run before it starts; `options[i]` names path i in messages ("-o", "--timing"). Two paths
// that lead to the same file are refused (levels::UsageError, "... the same file as ...").
// commit_together() commits only when every text has been written and finished.
std::vector<std::unique_ptr<AtomicOutput>> open_outputs(const std::vector<std::string>& paths,
                                                         const std::vector<std::string>& options);
void commit_together(std::vector<std::unique_ptr<AtomicOutput>>& outputs);

}  // namespace levels
