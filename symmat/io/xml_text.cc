#include "symmat/io/xml_text.h"

#include <charconv>

namespace symmat {
namespace io_internal {

namespace {

struct Entity {
  char character;
  std::string_view name;
};
constexpr Entity kEntities[] = {
    {'&', "&amp;"}, {'<', "&lt;"}, {'>', "&gt;"}, {'"', "&quot;"}, {'\'', "&apos;"}};

}  // namespace

std::string EscapeXml(std::string_view text) {
  std::string escaped;
  for (char c : text) {
    bool replaced = false;
    for (const Entity& entity : kEntities) {
      if (c == entity.character) {
        escaped += entity.name;
        replaced = true;
      }
    }
    if (!replaced) escaped += c;
  }
  return escaped;
}

std::string UnescapeXml(std::string_view text) {
  std::string plain;
  for (size_t i = 0; i < text.size();) {
    bool replaced = false;
    if (text[i] == '&') {
      for (const Entity& entity : kEntities) {
        if (text.substr(i, entity.name.size()) == entity.name) {
          plain += entity.character;
          i += entity.name.size();
          replaced = true;
          break;
        }
      }
      const size_t semicolon = text.find(';', i);
      if (!replaced && text.substr(i, 2) == "&#" && semicolon != std::string_view::npos) {
        const bool hex = text.substr(i, 3) == "&#x";
        const char* begin = text.data() + i + (hex ? 3 : 2);
        const char* end = text.data() + semicolon;
        int code = 0;
        const auto result = std::from_chars(begin, end, code, hex ? 16 : 10);
        if (result.ec == std::errc() && result.ptr == end && code > 0 && code < 128) {
          plain += static_cast<char>(code);
          i = semicolon + 1;
          replaced = true;
        }
      }
    }
    if (!replaced) plain += text[i++];
  }
  return plain;
}

}  // namespace io_internal
}  // namespace symmat
