#pragma once
// Whole-file IO with the project's atomicity rule: an output file either appears complete
// or not at all. Writers write to "<stem>.tmp-<pid>-<n><ext>" in the same folder, then rename(2),
// which is atomic on POSIX file systems.

#include <filesystem>
#include <string>
#include <vector>

namespace lineseg {

// Reads the whole file; throws Error naming the path when it is missing or unreadable.
std::string ReadFile(const std::filesystem::path& path);

// Writes `contents` atomically, creating parent folders. Throws Error naming the path when
// the folder cannot be created or written.
void WriteFileAtomic(const std::filesystem::path& path, const std::string& contents);

// A temporary sibling name for `path`, unique within this process.
std::filesystem::path TemporarySibling(const std::filesystem::path& path);

// Creates `dir` (and parents) and checks that it is writable; throws Error otherwise.
void EnsureWritableDirectory(const std::filesystem::path& dir);

// Checks before any work that `path` can be written as a file: not an existing folder, and
// its folder creatable and writable (created here). Throws Error naming the path otherwise.
void CheckOutputFile(const std::filesystem::path& path);

// The extension of `path` with its dot, in ASCII lower case ("a/B.JpG" -> ".jpg"; "" when
// there is none): what the image readers and writers and the input listings compare.
std::string LowercaseExtension(const std::filesystem::path& path);

// The regular files in `dir` whose extension is `extension` (e.g. ".jpg"), sorted by path
// for determinism. Empty when `dir` is empty or not a folder.
std::vector<std::filesystem::path> ListFilesWithExtension(const std::filesystem::path& dir,
                                                          const std::string& extension);

}  // namespace lineseg
