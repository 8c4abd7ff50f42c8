#pragma once

#include <string>

namespace covnav::scenarios {

/// Converts an SVG file to PNG with librsvg's `rsvg-convert` (Debian's librsvg2-bin) when it is
/// on PATH: the program is started directly (no shell, so any file name is safe), its output
/// discarded. True when the PNG was written; false when the converter is missing or failed (the
/// SVG stays the result; a PNG is a convenience).
bool convertSvgToPng(const std::string& svg_path, const std::string& png_path);

}  // namespace covnav::scenarios
