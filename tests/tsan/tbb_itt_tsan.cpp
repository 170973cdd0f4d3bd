// The tsan preset's bridge from oneTBB to ThreadSanitizer. Debian's libtbb is not built
// with -fsanitize=thread, so TSan cannot see how a task passes from the thread that
// spawns it to the thread that runs it, nor how a finished task's work reaches the
// thread waiting for it: without help, every parallel_for is reported as a race (359
// reports for one 64x64 render). oneTBB tells Intel's race detector about exactly these
// edges through the ITT API: the headers (with TBB_USE_PROFILING_TOOLS=2, set by the
// preset) notify "releasing" on a task when spawning it and on a wait_context when a
// task finishes, "acquired" on the wait_context when the wait returns, and libtbb
// notifies "acquired" on a task before running it. libtbb loads an ITT collector named
// by INTEL_LIBITTNOTIFY64 (INTEL_ITTNOTIFY_GROUPS=sync selects these calls): this
// module is that collector, and turns each notification into the TSan annotation of the
// same meaning. The synchronisation it adds is TBB's own; a race in igacast's code
// between two tasks is still reported.

extern "C" {

void __tsan_acquire(void* addr);  // libtsan, already in the process
void __tsan_release(void* addr);

// Its presence makes the ITT loader take the other entry points by name.
__attribute__((visibility("default"))) const char* __itt_api_version() {
  return "igacast-tsan";
}
__attribute__((visibility("default"))) void __itt_sync_acquired(void* addr) {
  __tsan_acquire(addr);
}
__attribute__((visibility("default"))) void __itt_sync_releasing(void* addr) {
  __tsan_release(addr);
}
}
