#pragma once
// A whitespace tokenizer for the text formats (OFF, PLY, Matrix Market) that
// reports errors as "<source>: line N: <problem>".
#include <string>

namespace ssq::io {

// Appends the shortest decimal form of x that reads back to the same double.
void append_shortest(std::string& out, double x);

class TextScanner {
 public:
  // `comment` starts a comment that runs to the end of the line (0 for none).
  TextScanner(const std::string& text, std::string source, char comment = '#');

  // Next token, or "" at the end of the text.
  std::string word();
  // Next token as an integer in [min, max]. \throw InputError otherwise.
  long long integer(const char* what, long long min = -(1ll << 62), long long max = 1ll << 62);
  // Next token as a double (nan and inf are accepted here; callers check finiteness).
  double real(const char* what);
  // Skips the rest of the current line.
  void skip_line();
  bool at_end();
  std::size_t position() const { return pos_; }
  int line() const { return line_; }
  [[noreturn]] void fail(const std::string& what) const;

 private:
  void skip_space();
  const std::string& text_;
  std::string source_;
  char comment_;
  std::size_t pos_ = 0;
  int line_ = 1;
};

}  // namespace ssq::io
