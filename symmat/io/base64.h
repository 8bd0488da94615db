// Base64 (RFC 4648) encoding and decoding, for the 'binary' inline data arrays of VTK XML files.
// An implementation helper of the VTU writer and reader.
#ifndef SYMMAT_IO_BASE64_H_
#define SYMMAT_IO_BASE64_H_

#include <string>
#include <string_view>

namespace symmat {
namespace io_internal {

// Encodes `bytes` with '=' padding.
std::string Base64Encode(std::string_view bytes);

// Decodes `text`, skipping whitespace. Padding may end any group of four characters, so blocks
// encoded one after another (as some VTK writers do with the header) decode to their
// concatenation. Returns false on a character outside the alphabet or an incomplete group.
bool Base64Decode(std::string_view text, std::string* bytes);

}  // namespace io_internal
}  // namespace symmat

#endif  // SYMMAT_IO_BASE64_H_
