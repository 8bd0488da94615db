// Escaping of text in XML attribute values, shared by the VTK XML writers and the VTU reader.
// An implementation helper, not part of the documented API.
#ifndef SYMMAT_IO_XML_TEXT_H_
#define SYMMAT_IO_XML_TEXT_H_

#include <string>
#include <string_view>

namespace symmat {
namespace io_internal {

// Replaces & < > " ' by their entities.
std::string EscapeXml(std::string_view text);

// Replaces the five predefined entities and numeric character references below 128 by their
// characters; other '&' sequences are kept as they are.
std::string UnescapeXml(std::string_view text);

}  // namespace io_internal
}  // namespace symmat

#endif  // SYMMAT_IO_XML_TEXT_H_
