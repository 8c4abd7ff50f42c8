#include "covnav/core/number_text.h"

#include <charconv>
#include <cmath>
#include <cstdio>
#include <cstdlib>

namespace covnav::core {

namespace {

bool isDigit(char c) { return c >= '0' && c <= '9'; }

/// Length of the run of digits of `s` starting at `i`.
std::size_t digitsAt(std::string_view s, std::size_t i) {
  std::size_t n = 0;
  while (i + n < s.size() && isDigit(s[i + n])) ++n;
  return n;
}

/// Whether `s` is [+-]digits[.digits][(e|E)[+-]digits] with at least one mantissa digit.
bool isDecimal(std::string_view s) {
  std::size_t i = 0;
  if (i < s.size() && (s[i] == '+' || s[i] == '-')) ++i;
  const std::size_t int_digits = digitsAt(s, i);
  i += int_digits;
  std::size_t frac_digits = 0;
  if (i < s.size() && s[i] == '.') {
    ++i;
    frac_digits = digitsAt(s, i);
    i += frac_digits;
  }
  if (int_digits + frac_digits == 0) return false;
  if (i < s.size() && (s[i] == 'e' || s[i] == 'E')) {
    ++i;
    if (i < s.size() && (s[i] == '+' || s[i] == '-')) ++i;
    const std::size_t exp_digits = digitsAt(s, i);
    if (exp_digits == 0) return false;
    i += exp_digits;
  }
  return i == s.size();
}

std::string_view trimBlanks(std::string_view s) {
  while (!s.empty() && (s.front() == ' ' || s.front() == '\t')) s.remove_prefix(1);
  while (!s.empty() && (s.back() == ' ' || s.back() == '\t')) s.remove_suffix(1);
  return s;
}

}  // namespace

std::string quoteToken(std::string_view text, std::size_t max_chars) {
  std::string out = "'";
  std::size_t shown = 0;
  for (char c : text) {
    if (shown >= max_chars) break;
    const auto u = static_cast<unsigned char>(c);
    if (u < 0x20 || u >= 0x7f) {  // control bytes, and bytes of a byte-order mark or binary
      char buf[8];
      std::snprintf(buf, sizeof buf, "\\x%02x", u);
      out += buf;
    } else {
      out += c;
    }
    ++shown;
  }
  if (shown < text.size()) {
    out += "...' (" + std::to_string(text.size()) + " characters)";
  } else {
    out += "'";
  }
  return out;
}

std::string formatBound(double v) {
  if (std::isfinite(v) && v == std::floor(v) && std::abs(v) <= 1e15) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.0f", v);
    return buf;
  }
  char buf[32];
  std::snprintf(buf, sizeof buf, "%g", v);
  return buf;
}

std::string parseFiniteNumber(std::string_view text, double* out) {
  if (text.empty()) return "empty value (expected a number)";
  if (!isDecimal(text)) return quoteToken(text) + " is not a number";
  const std::string copy(text);  // strtod needs a terminated string; `text` has no NUL here
  char* end = nullptr;
  const double v = std::strtod(copy.c_str(), &end);
  if (end != copy.c_str() + copy.size()) return quoteToken(text) + " is not a number";
  if (!std::isfinite(v))
    return quoteToken(text) + " is out of the range of a double (about 1.8e+308)";
  *out = v;
  return {};
}

std::string parseInteger(std::string_view text, std::int64_t lo, std::int64_t hi, std::int64_t* out,
                         bool allow_point) {
  if (text.empty()) return "empty value (expected an integer)";
  std::string_view digits = text;
  bool negative = false;
  if (digits.front() == '+' || digits.front() == '-') {
    negative = digits.front() == '-';
    digits.remove_prefix(1);
  }
  std::string_view fraction;
  if (allow_point) {
    const auto dot = digits.find('.');
    if (dot != std::string_view::npos) {
      fraction = digits.substr(dot + 1);
      digits = digits.substr(0, dot);
    }
  }
  const bool well_formed = !digits.empty() && digitsAt(digits, 0) == digits.size() &&
                           digitsAt(fraction, 0) == fraction.size();
  if (!well_formed || fraction.find_first_not_of('0') != std::string_view::npos)
    return quoteToken(text) + " is not an integer";
  std::uint64_t magnitude = 0;
  const auto [ptr, ec] = std::from_chars(digits.data(), digits.data() + digits.size(), magnitude);
  const auto range = "[" + formatBound(static_cast<double>(lo)) + ", " +
                     formatBound(static_cast<double>(hi)) + "]";
  // Magnitudes beyond 2^63 are out of every int64 range.
  if (ec != std::errc() || ptr != digits.data() + digits.size() ||
      magnitude > (negative ? 9223372036854775808ULL : 9223372036854775807ULL)) {
    return quoteToken(text) + " is out of range " + range;
  }
  const std::int64_t v =
      negative ? static_cast<std::int64_t>(0ULL - magnitude) : static_cast<std::int64_t>(magnitude);
  if (v < lo || v > hi) return quoteToken(text) + " is out of range " + range;
  *out = v;
  return {};
}

std::string parseNumberList(std::string_view text, std::vector<double>* out) {
  std::vector<double> values;
  if (text.empty()) return "empty value (expected comma-separated numbers)";
  std::size_t start = 0;
  while (true) {
    const auto comma = text.find(',', start);
    const std::string_view item =
        trimBlanks(text.substr(start, comma == std::string_view::npos ? text.npos : comma - start));
    if (item.empty()) {
      return "empty item " + std::to_string(values.size() + 1) + " in " + quoteToken(text) +
             " (a leading, trailing or doubled comma)";
    }
    double v = 0.0;
    if (auto problem = parseFiniteNumber(item, &v); !problem.empty()) {
      return "item " + std::to_string(values.size() + 1) + ": " + problem;
    }
    values.push_back(v);
    if (comma == std::string_view::npos) break;
    start = comma + 1;
  }
  *out = std::move(values);
  return {};
}

}  // namespace covnav::core
