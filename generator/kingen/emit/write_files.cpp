#include "kingen/emit/write_files.hpp"

#include "kingen/error.hpp"

#include <fcntl.h>
#include <signal.h>
#include <sys/stat.h>
#include <unistd.h>

#include <array>
#include <cerrno>
#include <climits>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <optional>
#include <random>

namespace kingen::emit {

namespace {

namespace fs = std::filesystem;

// The temporaries being written, for the signal handler: fixed storage, since a handler may not allocate. A slot's
// path is filled before it is marked in use, and unmarked only after the temporary was renamed or removed.
constexpr std::size_t max_registered = 16;
char registered_paths[max_registered][PATH_MAX];
volatile sig_atomic_t registered_in_use[max_registered];

// Only async-signal-safe calls: unlink, then the signal again with its default action (SA_RESETHAND restored it).
extern "C" void remove_registered_and_reraise(int signal_number) {
    for (std::size_t i = 0; i < max_registered; ++i)
        if (registered_in_use[i]) ::unlink(registered_paths[i]);
    ::raise(signal_number);
}

// A slot for `path`, or none when all are taken or the path is too long: that temporary is then left to the stale
// cleanup of a later run if a signal ends this one.
std::optional<std::size_t> register_temporary(const std::string& path) {
    if (path.size() >= PATH_MAX) return std::nullopt;
    for (std::size_t i = 0; i < max_registered; ++i)
        if (!registered_in_use[i]) {
            std::memcpy(registered_paths[i], path.c_str(), path.size() + 1);
            registered_in_use[i] = 1;
            return i;
        }
    return std::nullopt;
}

constexpr std::array<int, 3> cleaned_up_signals = {SIGINT, SIGTERM, SIGHUP};

// Holds the signals that remove temporaries for its lifetime; errno is kept, since callers report it.
class SignalsBlocked {
public:
    SignalsBlocked() {
        sigset_t set;
        sigemptyset(&set);
        for (int s : cleaned_up_signals) sigaddset(&set, s);
        ::sigprocmask(SIG_BLOCK, &set, &previous_);
    }
    ~SignalsBlocked() {
        const int saved = errno;
        ::sigprocmask(SIG_SETMASK, &previous_, nullptr);
        errno = saved;
    }
    SignalsBlocked(const SignalsBlocked&) = delete;
    SignalsBlocked& operator=(const SignalsBlocked&) = delete;

private:
    sigset_t previous_;
};

const std::string temporary_marker = ".kingen-";
const std::string temporary_suffix = ".tmp";

// `.<file>.kingen-` : what every temporary for `target` begins with; the pid and a random number follow.
std::string temporary_prefix(const fs::path& target) {
    return "." + target.filename().string() + temporary_marker;
}

// Removes the temporaries for `target` whose writer's pid no longer exists (a run ended by SIGKILL or a crash).
// The rule is the pid, not the age: a live writer, however slow, keeps its temporary. Best effort: what cannot be
// read or removed stays.
void remove_stale_temporaries(const fs::path& target) {
    const fs::path dir = target.has_parent_path() ? target.parent_path() : fs::path(".");
    const std::string prefix = temporary_prefix(target);
    std::error_code failed;
    for (fs::directory_iterator it(dir, failed), end; !failed && it != end; it.increment(failed)) {
        const std::string name = it->path().filename().string();
        if (name.compare(0, prefix.size(), prefix) != 0 || name.size() < prefix.size() + temporary_suffix.size() ||
            name.compare(name.size() - temporary_suffix.size(), temporary_suffix.size(), temporary_suffix) != 0)
            continue;
        const std::string rest = name.substr(prefix.size());  // <pid>-<random>.tmp
        const std::size_t dash = rest.find('-');
        if (dash == 0 || dash == std::string::npos || rest.find_first_not_of("0123456789") != dash) continue;
        const long pid = std::strtol(rest.substr(0, dash).c_str(), nullptr, 10);
        if (pid <= 0 || pid > INT_MAX || pid == ::getpid()) continue;
        if (::kill(static_cast<pid_t>(pid), 0) == -1 && errno == ESRCH) ::unlink(it->path().c_str());
    }
}

// Creates a fresh temporary beside `target`: O_EXCL never opens an existing file, O_NOFOLLOW never a link.
int create_temporary(const fs::path& target, std::string& path) {
    static std::mt19937_64 random(std::random_device{}());
    const fs::path dir = target.parent_path();
    for (int attempt = 0; attempt < 100; ++attempt) {
        char number[17];
        std::snprintf(number, sizeof number, "%016llx", static_cast<unsigned long long>(random()));
        path = (dir / (temporary_prefix(target) + std::to_string(::getpid()) + "-" + number + temporary_suffix))
                   .string();
        const int fd = ::open(path.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_NOFOLLOW | O_CLOEXEC, 0666);
        if (fd != -1 || errno != EEXIST) return fd;
    }
    return -1;
}

bool write_all(int fd, const std::string& content) {
    for (std::size_t done = 0; done < content.size();) {
        const ssize_t n = ::write(fd, content.data() + done, content.size() - done);
        if (n == -1 && errno == EINTR) continue;
        if (n <= 0) return false;
        done += static_cast<std::size_t>(n);
    }
    return ::fsync(fd) == 0;  // the data is on disk before the rename makes it the file
}

Error cannot_write(const std::string& path) {
    return Error({path, 0, 0}, std::string("cannot write the output file: ") + std::strerror(errno));
}

}  // namespace

void write_files(const std::vector<OutputFile>& files) {
    struct Temporary {
        std::string path;
        std::optional<std::size_t> slot;
    };
    std::vector<Temporary> temporaries;
    const auto release = [](const Temporary& t) {
        if (t.slot) registered_in_use[*t.slot] = 0;
    };
    const auto discard = [&] {
        for (const Temporary& t : temporaries) {
            ::unlink(t.path.c_str());
            release(t);
        }
    };
    try {
        for (const OutputFile& f : files) {
            const fs::path target(f.path);
            if (target.has_parent_path()) fs::create_directories(target.parent_path());
            remove_stale_temporaries(target);
            std::string path;
            int fd;
            {
                const SignalsBlocked blocked;  // a signal now would find the new temporary not yet registered
                fd = create_temporary(target, path);
                if (fd != -1) temporaries.push_back({path, register_temporary(path)});
            }
            if (fd == -1) throw cannot_write(f.path);
            const bool written = write_all(fd, f.content);
            const int write_errno = errno;
            const bool closed = ::close(fd) == 0;
            if (!written) errno = write_errno;
            if (!written || !closed) throw cannot_write(f.path);
        }
        for (std::size_t i = 0; i < files.size(); ++i) {
            if (::rename(temporaries[i].path.c_str(), files[i].path.c_str()) != 0) throw cannot_write(files[i].path);
            release(temporaries[i]);
        }
    } catch (const fs::filesystem_error& e) {
        discard();
        throw Error({e.path1().string(), 0, 0}, std::string("cannot write output: ") + e.code().message());
    } catch (...) {
        discard();
        throw;
    }
}

void remove_temporaries_on_signals() {
    struct sigaction action {};
    action.sa_handler = remove_registered_and_reraise;
    sigemptyset(&action.sa_mask);
    action.sa_flags = SA_RESETHAND;
    for (int signal_number : cleaned_up_signals) {
        struct sigaction previous {};
        // A signal ignored at start (nohup, a background job) stays ignored.
        if (::sigaction(signal_number, nullptr, &previous) == 0 && previous.sa_handler != SIG_IGN)
            ::sigaction(signal_number, &action, nullptr);
    }
}

}  // namespace kingen::emit
