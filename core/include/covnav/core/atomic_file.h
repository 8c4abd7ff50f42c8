#pragma once

#include <functional>
#include <string>

namespace covnav::core {

/// Writes a file so that a crash or kill at any moment leaves either the previous file or the
/// complete new one, never a partial file: `write(tmp_path)` fills `path + ".tmp.<pid>.<n>"` (a
/// name of this process and call, so concurrent writers never share it), which is flushed to
/// disk and renamed over `path`. Creates missing parent folders. Throws covnav::Error
/// naming the file when writing or renaming fails (the previous file is then untouched).
void writeFileAtomicWith(const std::string& path,
                         const std::function<void(const std::string& tmp_path)>& write);

/// The same for text already in memory.
void writeFileAtomic(const std::string& path, const std::string& text);

/// Why `path` cannot be written as a file ("" when it can, as far as can be told without writing):
/// it is a folder, or its nearest existing ancestor is not a writable folder. Lets a command
/// refuse a bad output path before it starts long work.
std::string outputFileProblem(const std::string& path);

/// The same for an output folder: an existing writable folder, or creatable below one.
std::string outputFolderProblem(const std::string& path);

}  // namespace covnav::core
