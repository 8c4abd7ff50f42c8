#pragma once

#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

namespace covnav::core {

/// The one strict number parser of covnav, for input files and command-line options alike.
/// A number is the whole of `text`: no empty text, no blanks around it, no NUL or other control
/// bytes, no hexadecimal or octal forms, no overflow to infinity, no nan/inf. Each function
/// returns "" on success (and writes `*out`), else a short reason that quotes the offending text
/// cut to a readable length (quoteToken); callers prefix it with the file:line or the flag.

/// A finite decimal number such as `-1.5`, `780.0` or `1e-3`.
std::string parseFiniteNumber(std::string_view text, double* out);

/// A decimal integer in [lo, hi] (`12`, `-3`; also `780.0`, an integral float, when
/// `allow_point` is set, as the ETH/UCY files write ids). Out-of-range values are rejected with
/// the bounds printed readably, never wrapped.
std::string parseInteger(std::string_view text, std::int64_t lo, std::int64_t hi, std::int64_t* out,
                         bool allow_point = false);

/// Comma-separated finite numbers (`1,2.5,-3`); an empty item (a leading, trailing or doubled
/// comma) is an error. Blanks around an item are allowed (`1, 2`).
std::string parseNumberList(std::string_view text, std::vector<double>* out);

/// `text` in single quotes, cut to about `max_chars` characters with its length said
/// ("'123456...' (1000000 characters)"); control and non-ASCII bytes are shown as \xNN.
std::string quoteToken(std::string_view text, std::size_t max_chars = 32);

/// A bound printed for people: integers up to 1e15 in full, other values as %g ("1e+308").
std::string formatBound(double v);

}  // namespace covnav::core
