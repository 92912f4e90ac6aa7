#pragma once
// Runs a program (the real `spinscape` binary, xvfb-run, ...) and captures its exit status,
// stdout and stderr. Header-only so any tests/cli or tests/gui file can include it.

#include <fcntl.h>
#include <poll.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdlib>
#include <stdexcept>
#include <string>
#include <vector>

namespace spinscape::testing {

struct ProcessResult {
    int exit_code = -1;  ///< exit status, or 128 + signal number, or -1 if it timed out
    std::string out;
    std::string err;
};

struct ProcessOptions {
    /// Environment variables removed in the child; DISPLAY by default, so commands run
    /// headless exactly as on a machine without X.
    std::vector<std::string> unset_env{"DISPLAY", "WAYLAND_DISPLAY"};
    int timeout_s = 120;
};

/// Non-empty lines of text (a "one-line message" check counts these).
inline int countLines(const std::string& text) {
    int lines = 0;
    bool in_line = false;
    for (char c : text) {
        if (c == '\n') {
            lines += in_line;
            in_line = false;
        } else {
            in_line = true;
        }
    }
    return lines + in_line;
}

inline ProcessResult runProcess(const std::vector<std::string>& argv, const ProcessOptions& options = {}) {
    int out_pipe[2], err_pipe[2];
    if (argv.empty() || pipe(out_pipe) != 0 || pipe(err_pipe) != 0)
        throw std::runtime_error("runProcess: cannot create pipes");
    const pid_t pid = fork();
    if (pid < 0) throw std::runtime_error("runProcess: fork failed");
    if (pid == 0) {
        dup2(out_pipe[1], STDOUT_FILENO);
        dup2(err_pipe[1], STDERR_FILENO);
        close(out_pipe[0]);
        close(err_pipe[0]);
        for (const auto& name : options.unset_env) unsetenv(name.c_str());
        std::vector<char*> args;
        for (const auto& a : argv) args.push_back(const_cast<char*>(a.c_str()));
        args.push_back(nullptr);
        execvp(args[0], args.data());
        _exit(127);
    }
    close(out_pipe[1]);
    close(err_pipe[1]);
    ProcessResult result;
    pollfd fds[2] = {{out_pipe[0], POLLIN, 0}, {err_pipe[0], POLLIN, 0}};
    std::string* sinks[2] = {&result.out, &result.err};
    int open_fds = 2;
    const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(options.timeout_s);
    bool timed_out = false;
    while (open_fds > 0) {
        if (std::chrono::steady_clock::now() > deadline) {
            timed_out = true;
            kill(pid, SIGKILL);
            break;
        }
        if (poll(fds, 2, 200) <= 0) continue;
        for (int i = 0; i < 2; ++i) {
            if (fds[i].fd < 0 || !(fds[i].revents & (POLLIN | POLLHUP | POLLERR))) continue;
            char buffer[4096];
            const ssize_t n = read(fds[i].fd, buffer, sizeof buffer);
            if (n > 0) {
                sinks[i]->append(buffer, static_cast<size_t>(n));
            } else {
                close(fds[i].fd);
                fds[i].fd = -1;
                --open_fds;
            }
        }
    }
    for (auto& f : fds)
        if (f.fd >= 0) close(f.fd);
    int status = 0;
    waitpid(pid, &status, 0);
    if (timed_out) result.exit_code = -1;
    else if (WIFEXITED(status)) result.exit_code = WEXITSTATUS(status);
    else if (WIFSIGNALED(status)) result.exit_code = 128 + WTERMSIG(status);
    return result;
}

}  // namespace spinscape::testing
