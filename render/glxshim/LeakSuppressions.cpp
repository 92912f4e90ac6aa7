// LeakSanitizer suppressions built into every rendering executable of a sanitizer build
// (SPINSCAPE_SANITIZE), so ctest and the cli tests need no environment. Mesa's OSMesa keeps
// a few hundred bytes of per-process state from OSMesaMakeCurrent (the same 480 bytes
// however many images a process renders) that it never frees; that is not ours to fix.
// This file is linked as an object (not from an archive), so it overrides the runtime's
// weak default. The workstation also inherits one 1 KiB buffer that libdbus (behind Qt's
// xcb platform) keeps until exit, and headless plots (Qt offscreen) 288 bytes of
// fontconfig's cache.

extern "C" const char* __lsan_default_suppressions() {  // NOLINT(bugprone-reserved-identifier)
    return "leak:libOSMesa.so\n"
           "leak:libdbus-1.so\n"
           "leak:libfontconfig.so\n";
}

// Quiet about the suppressions it used: the cli tests require an empty stderr on success.
extern "C" const char* __lsan_default_options() {  // NOLINT(bugprone-reserved-identifier)
    return "print_suppressions=0";
}
