// Whitespace-token scanning of text mesh files, with the line number of every token kept for
// error messages, and number parsing that never throws. The readers in symmat/io share it; it is
// an implementation helper, not part of the documented API.
//
// Tokens cross line ends, so a reader does not depend on how a writer wrapped its lines. Binary
// sections embedded in a text file (Gmsh binary) are read by taking offset() and Seek()ing past
// the bytes the caller consumed.
#ifndef SYMMAT_IO_TEXT_SCANNER_H_
#define SYMMAT_IO_TEXT_SCANNER_H_

#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>

namespace symmat {
namespace io_internal {

class TextScanner {
 public:
  // comment: a character that starts a comment running to the end of its line, or '\0' for none.
  explicit TextScanner(std::string_view bytes, char comment = '\0');

  // Stores the next token and returns true; returns false at the end of the input.
  bool NextToken(std::string_view* token);

  // Like NextToken(), but returns false (consuming nothing) if no token is left on the current
  // line.
  bool NextTokenOnLine(std::string_view* token);

  // 1-based line of the token last returned (or of the current position before any token).
  int line() const { return token_line_; }
  // Byte offset of the first byte not yet consumed.
  size_t offset() const { return pos_; }
  size_t remaining() const { return bytes_.size() - pos_; }
  std::string_view bytes() const { return bytes_; }

  // Moves to `offset` (clamped to the input size) and recounts the line number there.
  void Seek(size_t offset);
  // Consumes the rest of the current line including its '\n'.
  void SkipLine();

 private:
  // Skips blanks and comments, stopping at a '\n' if stop_at_newline.
  void SkipSpace(bool stop_at_newline);

  std::string_view bytes_;
  char comment_;
  size_t pos_ = 0;
  int line_ = 1;
  int token_line_ = 1;
};

// A TextScanner that reads typed tokens and reports what it did not find as
// "source:line: expected <what>, found <token>" (AtLine below) in *error.
class TokenReader : public TextScanner {
 public:
  TokenReader(std::string_view bytes, char comment, const std::string& source, std::string* error)
      : TextScanner(bytes, comment), source_(source), error_(error) {}

  // Sets *error to "source:line: message", with the line of the last token (or the given
  // one); returns false.
  bool Fail(const std::string& message) const { return FailAt(line(), message); }
  bool FailAt(int line, const std::string& message) const;
  bool ReadInt(int64_t* value, const std::string& what);
  bool ReadDouble(double* value, const std::string& what);

  const std::string& source() const { return source_; }

 private:
  std::string source_;
  std::string* error_;
};

// Parse the whole token as a number; false if it is not one (or does not fit).
bool ParseInt64(std::string_view token, int64_t* value);
bool ParseDouble(std::string_view token, double* value);

// The token in quotes, shortened for an error message.
std::string Quote(std::string_view token);

// "source:line: message".
std::string AtLine(const std::string& source, int line, const std::string& message);

}  // namespace io_internal
}  // namespace symmat

#endif  // SYMMAT_IO_TEXT_SCANNER_H_
