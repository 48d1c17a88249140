#pragma once
// Running another program (lineseg report runs reports/make_report.py), and the process's
// memory allocator.

#include <string>
#include <vector>

namespace lineseg {

// Runs argv[0] with argv (no shell, no PATH search: argv[0] is a path) and `extra_env`
// ("NAME=value") added to the environment, replacing variables of the same name; waits for
// it and returns its exit code. Throws Error when it cannot be started or dies from a
// signal. Standard output and error are flushed first so the child's output follows ours.
int RunProcess(const std::vector<std::string>& argv, const std::vector<std::string>& extra_env);

// Tells glibc's malloc to keep freed memory for reuse instead of returning it to the system:
// blocks up to kKeptBlockBytes come from the heap, not from a fresh mmap each time, and up to
// kKeptTopBytes of free memory stay at a heap's top. A frame's buffers of 0.2-4 MB (the GL
// readback, radiance, ids, edge maps) are then allocated again without page faults: each
// fresh page costs a fault, dear on a virtual machine. Measured (2026-12-24, 2 cores, the
// same binary with and without): the renderer's readback 7.0-7.4 ms -> 0.25 ms a frame in
// the runs where glibc's own threshold had not grown, render + ground truth + files 23 ->
// 14.5 ms a frame. The price is resident memory that stays at its peak. A no-op under other
// allocators (and ASan, which intercepts mallopt). The lineseg command calls it first thing;
// a program embedding the library may do the same.
inline constexpr int kKeptBlockBytes = 32 << 20;
inline constexpr int kKeptTopBytes = 64 << 20;
void KeepFreedMemoryForReuse();

}  // namespace lineseg
