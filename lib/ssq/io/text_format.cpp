#include "ssq/io/text_format.h"

#include <charconv>

#include "ssq/util/errors.h"

namespace ssq::io {

void append_shortest(std::string& out, double x) {
  char buffer[32];
  auto result = std::to_chars(buffer, buffer + sizeof buffer, x);
  out.append(buffer, result.ptr);
}

TextScanner::TextScanner(const std::string& text, std::string source, char comment)
    : text_(text), source_(std::move(source)), comment_(comment) {}

void TextScanner::fail(const std::string& what) const {
  throw InputError(source_ + ": line " + std::to_string(line_) + ": " + what);
}

void TextScanner::skip_space() {
  while (pos_ < text_.size()) {
    char c = text_[pos_];
    if (c == '\n') {
      ++line_;
      ++pos_;
    } else if (c == ' ' || c == '\t' || c == '\r' || c == '\f' || c == '\v') {
      ++pos_;
    } else if (comment_ && c == comment_) {
      while (pos_ < text_.size() && text_[pos_] != '\n') ++pos_;
    } else {
      break;
    }
  }
}

bool TextScanner::at_end() {
  skip_space();
  return pos_ >= text_.size();
}

std::string TextScanner::word() {
  skip_space();
  std::size_t start = pos_;
  while (pos_ < text_.size() && !std::isspace(static_cast<unsigned char>(text_[pos_]))) ++pos_;
  return text_.substr(start, pos_ - start);
}

long long TextScanner::integer(const char* what, long long min, long long max) {
  std::string token = word();
  if (token.empty()) fail(std::string("unexpected end of file where a ") + what + " was expected");
  long long value = 0;
  auto result = std::from_chars(token.data(), token.data() + token.size(), value);
  if (result.ec != std::errc() || result.ptr != token.data() + token.size())
    fail(std::string("expected an integer ") + what + ", found '" + token.substr(0, 30) + "'");
  if (value < min || value > max)
    fail(std::string(what) + " " + token + " is out of range [" + std::to_string(min) + ", " + std::to_string(max) + "]");
  return value;
}

double TextScanner::real(const char* what) {
  std::string token = word();
  if (token.empty()) fail(std::string("unexpected end of file where a ") + what + " was expected");
  double value = 0;
  const char* begin = token.data();
  if (*begin == '+') ++begin;  // from_chars does not take a leading '+'
  auto result = std::from_chars(begin, token.data() + token.size(), value);
  if (result.ec == std::errc::result_out_of_range) fail(std::string(what) + " '" + token.substr(0, 30) + "' overflows a double");
  if (result.ec != std::errc() || result.ptr != token.data() + token.size())
    fail(std::string("expected a number (") + what + "), found '" + token.substr(0, 30) + "'");
  return value;
}

void TextScanner::skip_line() {
  while (pos_ < text_.size() && text_[pos_] != '\n') ++pos_;
  if (pos_ < text_.size()) {
    ++pos_;
    ++line_;
  }
}

}  // namespace ssq::io
