#include "symmat/io/base64.h"

#include <cstdint>

namespace symmat {
namespace io_internal {

namespace {

constexpr char kAlphabet[] = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";

int DecodeChar(char c) {
  if (c >= 'A' && c <= 'Z') return c - 'A';
  if (c >= 'a' && c <= 'z') return c - 'a' + 26;
  if (c >= '0' && c <= '9') return c - '0' + 52;
  if (c == '+') return 62;
  if (c == '/') return 63;
  return -1;
}

bool IsSpace(char c) { return c == ' ' || c == '\n' || c == '\r' || c == '\t'; }

}  // namespace

std::string Base64Encode(std::string_view bytes) {
  std::string text;
  text.reserve((bytes.size() + 2) / 3 * 4);
  for (size_t i = 0; i < bytes.size(); i += 3) {
    const size_t n = bytes.size() - i < 3 ? bytes.size() - i : 3;
    uint32_t group = 0;
    for (size_t j = 0; j < 3; ++j) {
      group = (group << 8) | (j < n ? static_cast<unsigned char>(bytes[i + j]) : 0u);
    }
    for (size_t j = 0; j < 4; ++j) {
      text += j <= n ? kAlphabet[(group >> (18 - 6 * j)) & 0x3f] : '=';
    }
  }
  return text;
}

bool Base64Decode(std::string_view text, std::string* bytes) {
  bytes->clear();
  bytes->reserve(text.size() / 4 * 3);
  uint32_t group = 0;
  int num_chars = 0, num_padding = 0;
  for (char c : text) {
    if (IsSpace(c)) continue;
    if (c == '=') {
      // Padding only after at least two characters of a group.
      if (num_chars + num_padding < 2) return false;
      ++num_padding;
    } else {
      const int value = DecodeChar(c);
      if (value < 0 || num_padding > 0) return false;
      group = (group << 6) | static_cast<uint32_t>(value);
      ++num_chars;
    }
    if (num_chars + num_padding == 4) {
      group <<= 6 * num_padding;
      for (int j = 0; j < num_chars - 1; ++j) {
        bytes->push_back(static_cast<char>((group >> (16 - 8 * j)) & 0xff));
      }
      group = 0;
      num_chars = num_padding = 0;
    }
  }
  return num_chars + num_padding == 0;
}

}  // namespace io_internal
}  // namespace symmat
