#pragma once
// The checks a covnav network file (.pt, a libtorch archive) passes before and after libtorch
// reads it (private to the prediction module; libtorch-free). libtorch and nlohmann are not built
// with the sanitizers, so these checks are the fence that the fuzz target fuzz_model_file tests
// (tests/fuzz/): a file that passes them is a well-formed zip archive with a version record, and
// metadata of the right format, model, split and grid.

#include <cstdint>
#include <nlohmann/json.hpp>
#include <string>
#include <string_view>

namespace covnav::prediction::detail {

/// The model file format covnav writes and reads (metadata field format_version).
constexpr int kModelFormatVersion = 1;
/// The largest model file covnav reads, in bytes (the committed models are under 2 MB).
constexpr std::uintmax_t kMaxModelFileBytes = std::uintmax_t{256} << 20;
/// The most entries a model file's archive may list (a covnav network has under 200 tensors).
constexpr std::uint64_t kMaxModelArchiveEntries = 10000;

/// Throws covnav::Error "<path>: not a readable covnav model file (...)" unless `bytes` is a zip
/// archive as libtorch writes it: a local file header at offset 0, an end-of-central-directory
/// record (zip64 where its fields say so) whose central directory lies inside the file, at most
/// kMaxModelArchiveEntries entries, each with its name, extra fields and local header inside the
/// file, and a `<name>/version` record.
void checkModelArchive(const std::string& path, std::string_view bytes);

/// Reads `path` (missing, unreadable or larger than kMaxModelFileBytes: covnav::Error naming it)
/// and checks it with checkModelArchive(); called before libtorch opens a model file.
void checkModelArchiveFile(const std::string& path);

/// Parses `text`, the covnav_meta record of a model file, and checks it: a JSON object of format
/// version kModelFormatVersion holding `model`, trained for `split` when that is not empty, on
/// covnav's grid (dt_s, obs_len and pred_len, at the top level and in "config", where present).
/// Returns the metadata; throws covnav::Error naming `path` and the field otherwise.
nlohmann::json checkModelMeta(const std::string& path, const std::string& text,
                              const std::string& model, const std::string& split);

}  // namespace covnav::prediction::detail
