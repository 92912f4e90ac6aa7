#include "spinscape/core/io/TemporaryRegistry.h"

#include <unistd.h>

#include <atomic>
#include <csignal>
#include <cstring>

namespace spinscape::core {

namespace {

constexpr int kSlots = 64;
constexpr std::size_t kPathBytes = 4096;

// state: 0 free, 1 being filled, 2 holds a path the handler may unlink.
struct Slot {
    std::atomic<int> state{0};
    char path[kPathBytes];
};
Slot g_slots[kSlots];

extern "C" void removeTemporariesAndDie(int signal) {
    for (Slot& s : g_slots)
        if (s.state.load() == 2) ::unlink(s.path);
    std::signal(signal, SIG_DFL);
    std::raise(signal);
}

// Checked at every temporary (two system calls): a disposition that is default now gets the
// handler; one the program set (or SIG_IGN, inherited from a shell's background job) is kept.
void installHandlers() {
    for (int sig : {SIGINT, SIGTERM}) {
        struct sigaction old {};
        if (::sigaction(sig, nullptr, &old) != 0 || old.sa_handler != SIG_DFL) continue;
        struct sigaction action {};
        action.sa_handler = removeTemporariesAndDie;
        sigemptyset(&action.sa_mask);
        ::sigaction(sig, &action, nullptr);
    }
}

}  // namespace

TemporaryFile::TemporaryFile(std::filesystem::path path) : path_(std::move(path)) {
    installHandlers();
    const std::string text = path_.string();
    if (text.size() >= kPathBytes) return;
    for (int k = 0; k < kSlots; ++k) {
        int expected = 0;
        if (!g_slots[k].state.compare_exchange_strong(expected, 1)) continue;
        std::memcpy(g_slots[k].path, text.c_str(), text.size() + 1);
        g_slots[k].state.store(2);
        slot_ = k;
        return;
    }
}

TemporaryFile::~TemporaryFile() {
    if (slot_ >= 0) g_slots[slot_].state.store(0);
}

int registeredTemporaryCount() {
    int n = 0;
    for (const Slot& s : g_slots) n += s.state.load() == 2;
    return n;
}

}  // namespace spinscape::core
