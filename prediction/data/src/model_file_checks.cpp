#include "model_file_checks.h"

#include <cmath>
#include <filesystem>
#include <fstream>
#include <utility>
#include <vector>

#include "covnav/core/error.h"
#include "covnav/core/number_text.h"
#include "covnav/prediction/resampling.h"  // GridOptions

namespace covnav::prediction::detail {

namespace {

/// Little-endian unsigned integer of `n` bytes at `at` (the caller checked the bounds).
std::uint64_t readLe(std::string_view bytes, std::size_t at, int n) {
  std::uint64_t v = 0;
  for (int i = n - 1; i >= 0; --i) v = (v << 8) | static_cast<unsigned char>(bytes[at + i]);
  return v;
}

bool hasSignature(std::string_view bytes, std::uint64_t at, std::uint32_t signature) {
  return at <= bytes.size() && bytes.size() - at >= 4 && readLe(bytes, at, 4) == signature;
}

constexpr std::uint32_t kLocalHeader = 0x04034b50;          // PK\3\4
constexpr std::uint32_t kCentralHeader = 0x02014b50;        // PK\1\2
constexpr std::uint32_t kEndOfDirectory = 0x06054b50;       // PK\5\6
constexpr std::uint32_t kZip64Locator = 0x07064b50;         // PK\6\7
constexpr std::uint32_t kZip64EndOfDirectory = 0x06064b50;  // PK\6\6
constexpr std::size_t kEndOfDirectorySize = 22, kCentralHeaderSize = 46, kLocalHeaderSize = 30;
constexpr std::size_t kMaxCommentSize = 0xffff;

}  // namespace

void checkModelArchive(const std::string& path, std::string_view bytes) {
  auto bad = [&](const std::string& what) {
    throw Error(path + ": not a readable covnav model file (" + what +
                "; truncated or foreign: retrain with covnav train or restore the file)");
  };
  if (!hasSignature(bytes, 0, kLocalHeader)) bad("no zip header");
  if (bytes.size() < kEndOfDirectorySize + kLocalHeaderSize) bad("too short");
  // The end-of-central-directory record: the last one within the comment's reach of the end.
  std::size_t eocd = std::string_view::npos;
  const std::size_t lowest = bytes.size() > kEndOfDirectorySize + kMaxCommentSize
                                 ? bytes.size() - kEndOfDirectorySize - kMaxCommentSize
                                 : 0;
  for (std::size_t at = bytes.size() - kEndOfDirectorySize + 1; at-- > lowest;) {
    if (hasSignature(bytes, at, kEndOfDirectory) &&
        at + kEndOfDirectorySize + readLe(bytes, at + 20, 2) == bytes.size()) {
      eocd = at;
      break;
    }
  }
  if (eocd == std::string_view::npos) bad("no end of central directory");
  std::uint64_t entries = readLe(bytes, eocd + 10, 2);
  std::uint64_t dir_size = readLe(bytes, eocd + 12, 4);
  std::uint64_t dir_offset = readLe(bytes, eocd + 16, 4);
  std::uint64_t dir_end = eocd;  // the central directory ends where the records after it start
  if (entries == 0xffff || dir_size == 0xffffffff || dir_offset == 0xffffffff) {
    // zip64: the locator just before the record points at the zip64 end of central directory.
    if (eocd < 20 || !hasSignature(bytes, eocd - 20, kZip64Locator)) bad("no zip64 locator");
    const std::uint64_t z = readLe(bytes, eocd - 20 + 8, 8);
    if (z > eocd - 20 || eocd - 20 - z < 56 || !hasSignature(bytes, z, kZip64EndOfDirectory)) {
      bad("bad zip64 end of central directory");
    }
    entries = readLe(bytes, z + 32, 8);
    dir_size = readLe(bytes, z + 40, 8);
    dir_offset = readLe(bytes, z + 48, 8);
    dir_end = z;
  } else if (eocd >= 20 && hasSignature(bytes, eocd - 20, kZip64Locator)) {
    // libtorch writes the zip64 records even when the plain fields hold the values.
    const std::uint64_t z = readLe(bytes, eocd - 20 + 8, 8);
    if (z <= eocd - 20 && eocd - 20 - z >= 56 && hasSignature(bytes, z, kZip64EndOfDirectory)) {
      dir_end = z;
    }
  }
  if (entries == 0) bad("an empty archive");
  if (entries > kMaxModelArchiveEntries) bad(std::to_string(entries) + " entries");
  if (dir_offset > dir_end || dir_size != dir_end - dir_offset)
    bad("central directory out of place");
  bool has_version = false;
  std::uint64_t at = dir_offset;
  for (std::uint64_t i = 0; i < entries; ++i) {
    if (dir_end - at < kCentralHeaderSize || !hasSignature(bytes, at, kCentralHeader)) {
      bad("central directory entry " + std::to_string(i) + " is broken");
    }
    const std::uint64_t name_len = readLe(bytes, at + 28, 2), extra_len = readLe(bytes, at + 30, 2),
                        comment_len = readLe(bytes, at + 32, 2);
    const std::uint64_t local = readLe(bytes, at + 42, 4);
    const std::uint64_t next = at + kCentralHeaderSize + name_len + extra_len + comment_len;
    if (next > dir_end) bad("central directory entry " + std::to_string(i) + " overruns it");
    if (name_len == 0) bad("an entry without a name");
    // 0xffffffff: the offset is in the zip64 extra field; libtorch's own reader checks it.
    if (local != 0xffffffff && (local > dir_offset || dir_offset - local < kLocalHeaderSize ||
                                !hasSignature(bytes, local, kLocalHeader))) {
      bad("entry " + std::to_string(i) + " points outside the file");
    }
    const std::string_view name = bytes.substr(at + kCentralHeaderSize, name_len);
    const std::string_view version = "/version";
    has_version = has_version || (name.size() > version.size() &&
                                  name.substr(name.size() - version.size()) == version);
    at = next;
  }
  if (at != dir_end) bad("central directory size mismatch");
  if (!has_version) bad("no version record");
}

void checkModelArchiveFile(const std::string& path) {
  namespace fs = std::filesystem;
  std::error_code ec;
  if (!fs::is_regular_file(path, ec)) throw Error(path + ": model file not found");
  const std::uintmax_t size = fs::file_size(path, ec);
  if (ec) throw Error(path + ": cannot read model file: " + ec.message());
  if (size > kMaxModelFileBytes) {
    throw Error(path + ": model file of " + std::to_string(size) + " bytes, more than the " +
                std::to_string(kMaxModelFileBytes) + " covnav reads");
  }
  std::ifstream in(path, std::ios::binary);
  std::string bytes(static_cast<std::size_t>(size), '\0');
  if (!in.read(bytes.data(), static_cast<std::streamsize>(bytes.size()))) {
    throw Error(path + ": cannot read model file");
  }
  checkModelArchive(path, bytes);
}

nlohmann::json checkModelMeta(const std::string& path, const std::string& text,
                              const std::string& model, const std::string& split) {
  nlohmann::json meta;
  try {
    meta = nlohmann::json::parse(text);
  } catch (const std::exception& e) {
    throw Error(path + ": corrupt model metadata: " + e.what());
  }
  if (!meta.is_object()) throw Error(path + ": corrupt model metadata: not a JSON object");
  // A field's value as text for messages (shortened), `fallback` when absent.
  auto shown = [&](const char* key, const std::string& fallback) {
    const auto it = meta.find(key);
    if (it == meta.end()) return fallback;
    return it->is_string() ? it->get<std::string>().substr(0, 80) : it->dump().substr(0, 40);
  };
  const auto version = meta.find("format_version");
  if (version == meta.end() || !version->is_number() ||
      version->get<double>() != static_cast<double>(kModelFormatVersion)) {
    const std::string found = version == meta.end() ? "-1" : version->dump().substr(0, 40);
    throw Error(path + ": model format version " + found + ", this build reads " +
                std::to_string(kModelFormatVersion) + " (retrain with covnav train)");
  }
  const auto holds = meta.find("model");
  if (holds == meta.end() || !holds->is_string() || holds->get<std::string>() != model) {
    throw Error(path + ": holds model '" + shown("model", "?") + "', expected '" + model + "'");
  }
  const auto trained = meta.find("split");
  if (!split.empty() &&
      (trained == meta.end() || !trained->is_string() || trained->get<std::string>() != split)) {
    throw Error(path + ": trained for split '" + shown("split", "?") + "', expected '" + split +
                "'");
  }
  // The grid the network was trained on, at the top level and in its config: covnav's protocol.
  const GridOptions grid;
  const std::vector<std::pair<std::string, double>> expected = {
      {"dt_s", grid.dt_s},
      {"obs_len", static_cast<double>(grid.obs_len)},
      {"pred_len", static_cast<double>(grid.horizon_steps)}};
  for (const std::string section : {"", "config"}) {
    if (!section.empty() && !(meta.contains(section) && meta[section].is_object())) continue;
    const nlohmann::json& obj = section.empty() ? meta : meta[section];
    for (const auto& [field, want] : expected) {
      if (!obj.contains(field)) continue;
      const std::string name = section.empty() ? field : section + "." + field;
      if (!obj[field].is_number() || std::abs(obj[field].get<double>() - want) > 1e-9) {
        throw Error(path + ": metadata field '" + name + "' is " + obj[field].dump().substr(0, 40) +
                    ", covnav's protocol needs " + core::formatBound(want) +
                    " (a model for another grid; retrain with covnav train)");
      }
    }
  }
  return meta;
}

}  // namespace covnav::prediction::detail
