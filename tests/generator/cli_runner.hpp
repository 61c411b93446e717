// Runs the built kingen binary (KINGEN_EXECUTABLE) for the CLI tests: exit code, stdout and stderr, and scratch directories.
#pragma once

#include <fcntl.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <atomic>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

namespace kingen::test {

// A fresh directory under the system's temporary directory, removed with everything in it at scope exit.
class TempDir {
public:
    TempDir() {
        static std::atomic<int> counter{0};
        path_ = std::filesystem::temp_directory_path() /
                ("kingen-cli-test-" + std::to_string(::getpid()) + "-" + std::to_string(counter++));
        std::filesystem::remove_all(path_);
        std::filesystem::create_directories(path_);
    }
    ~TempDir() {
        std::error_code ignored;
        std::filesystem::remove_all(path_, ignored);
    }
    TempDir(const TempDir&) = delete;
    TempDir& operator=(const TempDir&) = delete;

    const std::filesystem::path& path() const { return path_; }
    std::string operator/(const std::string& name) const { return (path_ / name).string(); }

private:
    std::filesystem::path path_;
};

inline std::string read_file(const std::filesystem::path& path) {
    std::ifstream in(path, std::ios::binary);
    std::ostringstream text;
    text << in.rdbuf();
    return text.str();
}

inline void write_file(const std::filesystem::path& path, const std::string& content) {
    std::ofstream(path, std::ios::binary) << content;
}

// One argument for /bin/sh, in single quotes.
inline std::string shell_quoted(const std::string& argument) {
    std::string out = "'";
    for (char c : argument) out += c == '\'' ? std::string("'\\''") : std::string(1, c);
    return out + "'";
}

struct Run {
    int exit_code = -1;  // -1: killed by a signal or not run
    std::string out, err;
};

// kingen with `arguments` (each passed verbatim), stdout and stderr captured separately.
inline Run run_kingen(const std::vector<std::string>& arguments) {
    const TempDir capture;
    std::string command = shell_quoted(KINGEN_EXECUTABLE);
    for (const std::string& a : arguments) command += " " + shell_quoted(a);
    command += " >" + shell_quoted(capture / "stdout") + " 2>" + shell_quoted(capture / "stderr");
    const int status = std::system(command.c_str());
    Run run;
    if (status != -1 && WIFEXITED(status)) run.exit_code = WEXITSTATUS(status);
    run.out = read_file(capture / "stdout");
    run.err = read_file(capture / "stderr");
    return run;
}

// A program (looked up in PATH) started without waiting for it; stdout and stderr go to files of its own.
class Process {
public:
    explicit Process(const std::vector<std::string>& arguments) {
        std::vector<char*> argv;
        for (const std::string& a : arguments) argv.push_back(const_cast<char*>(a.c_str()));
        argv.push_back(nullptr);
        posix_spawn_file_actions_t actions;
        posix_spawn_file_actions_init(&actions);
        const std::string out = capture_ / "stdout", err = capture_ / "stderr";
        posix_spawn_file_actions_addopen(&actions, 1, out.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
        posix_spawn_file_actions_addopen(&actions, 2, err.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
        const int failed = posix_spawnp(&pid_, argv[0], &actions, nullptr, argv.data(), environ);
        posix_spawn_file_actions_destroy(&actions);
        if (failed != 0) throw std::runtime_error("cannot start " + arguments[0]);
    }
    ~Process() {
        if (status_ == -1) {
            ::kill(pid_, SIGKILL);
            ::waitpid(pid_, &status_, 0);
        }
    }
    Process(const Process&) = delete;
    Process& operator=(const Process&) = delete;

    bool running() {
        int status = 0;
        if (status_ != -1 || ::waitpid(pid_, &status, WNOHANG) == 0) return status_ == -1;
        status_ = status;
        return false;
    }
    // The wait status (for WIFEXITED, WTERMSIG and the like).
    int wait() {
        if (status_ == -1) ::waitpid(pid_, &status_, 0);
        return status_;
    }
    std::string err() const { return read_file(capture_ / "stderr"); }

private:
    TempDir capture_;
    pid_t pid_ = -1;
    int status_ = -1;
};

}  // namespace kingen::test
