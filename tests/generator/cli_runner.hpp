// Runs the built kingen binary (KINGEN_EXECUTABLE) for the CLI tests: exit code, stdout and stderr, and scratch directories.
#pragma once

#include <sys/wait.h>
#include <unistd.h>

#include <atomic>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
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

}  // namespace kingen::test
