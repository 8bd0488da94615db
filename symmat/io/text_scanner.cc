#include "symmat/io/text_scanner.h"

#include <algorithm>
#include <charconv>

namespace symmat {
namespace io_internal {

namespace {

bool IsBlank(char c) { return c == ' ' || c == '\t' || c == '\r' || c == '\f' || c == '\v'; }

// std::from_chars rejects a leading '+', which some writers emit.
std::string_view StripPlus(std::string_view token) {
  if (token.size() > 1 && token[0] == '+' && token[1] != '-') token.remove_prefix(1);
  return token;
}

}  // namespace

TextScanner::TextScanner(std::string_view bytes, char comment) : bytes_(bytes), comment_(comment) {}

void TextScanner::SkipSpace(bool stop_at_newline) {
  while (pos_ < bytes_.size()) {
    const char c = bytes_[pos_];
    if (c == '\n') {
      if (stop_at_newline) return;
      ++line_;
      ++pos_;
    } else if (IsBlank(c) || c == '\0') {
      ++pos_;
    } else if (comment_ != '\0' && c == comment_) {
      while (pos_ < bytes_.size() && bytes_[pos_] != '\n') ++pos_;
    } else {
      return;
    }
  }
}

bool TextScanner::NextToken(std::string_view* token) {
  SkipSpace(false);
  token_line_ = line_;
  if (pos_ >= bytes_.size()) return false;
  const size_t start = pos_;
  while (pos_ < bytes_.size()) {
    const char c = bytes_[pos_];
    if (c == '\n' || IsBlank(c) || c == '\0' || (comment_ != '\0' && c == comment_)) break;
    ++pos_;
  }
  *token = bytes_.substr(start, pos_ - start);
  return true;
}

bool TextScanner::NextTokenOnLine(std::string_view* token) {
  SkipSpace(true);
  if (pos_ >= bytes_.size() || bytes_[pos_] == '\n') return false;
  return NextToken(token);
}

void TextScanner::Seek(size_t offset) {
  pos_ = std::min(offset, bytes_.size());
  line_ = 1 + static_cast<int>(std::count(bytes_.begin(), bytes_.begin() + pos_, '\n'));
  token_line_ = line_;
}

void TextScanner::SkipLine() {
  while (pos_ < bytes_.size() && bytes_[pos_] != '\n') ++pos_;
  if (pos_ < bytes_.size()) {
    ++pos_;
    ++line_;
  }
}

bool ParseInt64(std::string_view token, int64_t* value) {
  token = StripPlus(token);
  const char* end = token.data() + token.size();
  const auto result = std::from_chars(token.data(), end, *value);
  return result.ec == std::errc() && result.ptr == end && !token.empty();
}

bool ParseDouble(std::string_view token, double* value) {
  token = StripPlus(token);
  const char* end = token.data() + token.size();
  const auto result = std::from_chars(token.data(), end, *value);
  return result.ec == std::errc() && result.ptr == end && !token.empty();
}

std::string Quote(std::string_view token) {
  constexpr size_t kMaxShown = 40;
  std::string shown;
  for (char c : token.substr(0, kMaxShown)) {
    shown +=
        (static_cast<unsigned char>(c) < 0x20 || static_cast<unsigned char>(c) >= 0x7f) ? '?' : c;
  }
  if (token.size() > kMaxShown) shown += "...";
  return "'" + shown + "'";
}

std::string AtLine(const std::string& source, int line, const std::string& message) {
  return source + ":" + std::to_string(line) + ": " + message;
}

bool TokenReader::FailAt(int line, const std::string& message) const {
  *error_ = AtLine(source_, line, message);
  return false;
}

bool TokenReader::ReadInt(int64_t* value, const std::string& what) {
  std::string_view token;
  if (!NextToken(&token)) return Fail("unexpected end of file, expected " + what);
  if (!ParseInt64(token, value)) return Fail("expected " + what + ", found " + Quote(token));
  return true;
}

bool TokenReader::ReadDouble(double* value, const std::string& what) {
  std::string_view token;
  if (!NextToken(&token)) return Fail("unexpected end of file, expected " + what);
  if (!ParseDouble(token, value)) return Fail("expected " + what + ", found " + Quote(token));
  return true;
}

}  // namespace io_internal
}  // namespace symmat
