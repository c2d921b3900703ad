#include "engine/walls/stl_reader.hpp"

#include <bit>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <fstream>
#include <iterator>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

namespace dmls::engine {

namespace {

constexpr std::size_t kBinaryHeader = 84;  // 80-byte header and the triangle count
constexpr std::size_t kBinaryRecord = 50;  // normal, 3 corners (12 floats) and a 2-byte attribute

[[noreturn]] void fail(const std::filesystem::path& path, const std::string& problem) {
  throw std::runtime_error("STL file '" + path.string() + "': " + problem);
}

std::string read_bytes(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) fail(path, "cannot be opened");
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

std::uint32_t little_endian_u32(const char* p) {
  const auto byte = [p](int i) {
    return static_cast<std::uint32_t>(static_cast<unsigned char>(p[i]));
  };
  return byte(0) | byte(1) << 8 | byte(2) << 16 | byte(3) << 24;
}

bool is_binary(const std::string& bytes) {
  return bytes.size() >= kBinaryHeader &&
         bytes.size() == kBinaryHeader + kBinaryRecord * little_endian_u32(bytes.data() + 80);
}

std::vector<Vec3> binary_corners(const std::string& bytes) {
  const std::size_t count = (bytes.size() - kBinaryHeader) / kBinaryRecord;
  std::vector<Vec3> corners;
  corners.reserve(3 * count);
  const auto coordinate = [&](std::size_t offset) {
    return static_cast<double>(std::bit_cast<float>(little_endian_u32(bytes.data() + offset)));
  };
  for (std::size_t t = 0; t < count; ++t) {
    const std::size_t first = kBinaryHeader + kBinaryRecord * t + 12;  // after the normal
    for (std::size_t k = 0; k < 3; ++k) {
      const std::size_t at = first + 12 * k;
      corners.push_back({coordinate(at), coordinate(at + 4), coordinate(at + 8)});
    }
  }
  return corners;
}

/// A word of the file for an error message; the empty word is the end of the file.
std::string quoted(std::string_view word) {
  if (word.empty()) return "the end of the file (truncated?)";
  std::string text(1, '\'');
  text.append(word);
  text += '\'';
  return text;
}

/// The words of an ASCII STL, with the line each is on for error messages.
class AsciiWords {
 public:
  AsciiWords(const std::string& text, const std::filesystem::path& path)
      : text_(text), path_(path) {}

  std::string_view next() {
    while (pos_ < text_.size() && is_space(text_[pos_])) line_ += text_[pos_++] == '\n';
    const std::size_t start = pos_;
    while (pos_ < text_.size() && !is_space(text_[pos_])) ++pos_;
    return std::string_view(text_).substr(start, pos_ - start);
  }
  /// Skips the rest of the line: the free-form name after "solid" and "endsolid".
  void skip_line() {
    while (pos_ < text_.size() && text_[pos_] != '\n') ++pos_;
  }
  void expect(std::string_view keyword) {
    const std::string_view word = next();
    if (word != keyword) fail_here("expected " + quoted(keyword) + ", got " + quoted(word));
  }
  double number() {
    const std::string_view word = next();
    // from_chars takes no leading '+', which some exporters write.
    const std::string_view digits = word.starts_with('+') ? word.substr(1) : word;
    double value = 0.0;
    const auto [end, error] = std::from_chars(digits.data(), digits.data() + digits.size(), value);
    if (digits.empty() || error != std::errc() || end != digits.data() + digits.size())
      fail_here("expected a number, got " + quoted(word));
    return value;
  }
  Vec3 vector() {
    const double x = number();
    const double y = number();
    return {x, y, number()};
  }
  [[noreturn]] void fail_here(const std::string& problem) const {
    fail(path_, "line " + std::to_string(line_) + ": " + problem);
  }

 private:
  static bool is_space(char c) { return c == ' ' || c == '\t' || c == '\n' || c == '\r'; }

  const std::string& text_;
  const std::filesystem::path& path_;
  std::size_t pos_ = 0;
  int line_ = 1;
};

void read_facet(AsciiWords& words, std::vector<Vec3>& corners) {
  words.expect("normal");
  words.vector();
  words.expect("outer");
  words.expect("loop");
  for (int k = 0; k < 3; ++k) {
    words.expect("vertex");
    corners.push_back(words.vector());
  }
  words.expect("endloop");
  words.expect("endfacet");
}

/// One or more "solid ... endsolid" blocks of facets.
std::vector<Vec3> ascii_corners(const std::string& text, const std::filesystem::path& path) {
  AsciiWords words(text, path);
  std::vector<Vec3> corners;
  for (std::string_view word = words.next(); !word.empty(); word = words.next()) {
    if (word != "solid") words.fail_here("expected 'solid', got " + quoted(word));
    words.skip_line();
    for (word = words.next(); word == "facet"; word = words.next()) read_facet(words, corners);
    if (word != "endsolid") words.fail_here("expected 'facet' or 'endsolid', got " + quoted(word));
    words.skip_line();
  }
  return corners;
}

bool starts_with_solid(const std::string& bytes) {
  const std::size_t first = bytes.find_first_not_of(" \t\r\n");
  return first != std::string::npos && bytes.compare(first, 5, "solid") == 0;
}

}  // namespace

TriangleMesh read_stl(const std::filesystem::path& path, double length_unit) {
  if (!(length_unit > 0.0) || !std::isfinite(length_unit))
    fail(path, "the length unit must be positive and finite, not " + std::to_string(length_unit));
  const std::string bytes = read_bytes(path);
  const auto mesh = [&](std::vector<Vec3> corners) {
    for (Vec3& corner : corners) corner = length_unit * corner;
    return TriangleMesh(corners, path.string());
  };
  if (is_binary(bytes)) return mesh(binary_corners(bytes));
  const bool text = bytes.find('\0') == std::string::npos;
  if (starts_with_solid(bytes) && text) return mesh(ascii_corners(bytes, path));
  const std::string not_ascii =
      std::string("not ASCII (") + (text ? "no 'solid' at the start" : "not text") + ")";
  if (bytes.size() < kBinaryHeader)
    fail(path, not_ascii + " and too short for a binary STL (" + std::to_string(bytes.size()) +
                   " bytes)");
  const std::uint64_t count = little_endian_u32(bytes.data() + 80);
  fail(path, not_ascii + " and not binary: " + std::to_string(bytes.size()) +
                 " bytes where its triangle count " + std::to_string(count) + " needs 84 + 50 x " +
                 std::to_string(count) + " = " +
                 std::to_string(kBinaryHeader + kBinaryRecord * count) + " (truncated?)");
}

}  // namespace dmls::engine
