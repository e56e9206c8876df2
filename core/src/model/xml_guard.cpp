#include "xml_guard.hpp"

#include <algorithm>
#include <cstddef>
#include <cstring>
#include <dwmpc/model/model_error.hpp>

namespace dwmpc::detail {

namespace {

/// Length of the UTF-8 sequence a lead byte opens, or 0 for a byte no sequence starts with.
int sequenceLength(unsigned char lead) {
  if (lead < 0x80) return 1;
  if (lead >= 0xC2 && lead <= 0xDF) return 2;
  if (lead >= 0xE0 && lead <= 0xEF) return 3;
  if (lead >= 0xF0 && lead <= 0xF4) return 4;
  return 0;
}

/// Refuses NUL bytes and anything that is not UTF-8 (RFC 3629: no overlong forms, no
/// surrogates, nothing above U+10FFFF).
void checkUtf8(const std::string& xml, const std::string& source) {
  int line = 1;
  auto refuse = [&](std::size_t at, const std::string& what) {
    throw ModelError(source + ":" + std::to_string(line) + ": " + what + " at byte " + std::to_string(at) +
                     " (expected UTF-8 text; save the file as UTF-8)");
  };
  for (std::size_t i = 0; i < xml.size();) {
    const auto lead = static_cast<unsigned char>(xml[i]);
    if (lead == 0) refuse(i, "a NUL byte");
    if (lead == '\n') ++line;
    const int length = sequenceLength(lead);
    if (length == 0) refuse(i, "a byte that starts no UTF-8 character");
    if (i + length > xml.size()) refuse(i, "a UTF-8 character cut off by the end of the file");
    for (int k = 1; k < length; ++k)
      if ((static_cast<unsigned char>(xml[i + k]) & 0xC0) != 0x80) refuse(i, "an incomplete UTF-8 character");
    if (length >= 3) {
      const auto second = static_cast<unsigned char>(xml[i + 1]);
      const bool overlong = (lead == 0xE0 && second < 0xA0) || (lead == 0xF0 && second < 0x90);
      const bool surrogate = lead == 0xED && second >= 0xA0;
      const bool too_large = lead == 0xF4 && second >= 0x90;
      if (overlong || surrogate || too_large) refuse(i, "a byte sequence UTF-8 does not allow");
    }
    i += length;
  }
}

/// Refuses nesting deeper than kMaxXmlDepth in one scan of the text.
void checkXmlDepth(const std::string& xml, const std::string& source) {
  int depth = 0, line = 1;
  const std::size_t n = xml.size();
  auto skipPast = [&](std::size_t& i, const char* end) {
    const std::size_t at = xml.find(end, i);
    for (std::size_t k = i; k < std::min(at, n); ++k) line += xml[k] == '\n';
    i = at == std::string::npos ? n : at + std::strlen(end);
  };
  for (std::size_t i = 0; i < n;) {
    const char c = xml[i];
    if (c == '\n') ++line;
    if (c != '<') {
      ++i;
      continue;
    }
    if (xml.compare(i, 4, "<!--") == 0) {
      skipPast(i, "-->");
    } else if (xml.compare(i, 9, "<![CDATA[") == 0) {
      skipPast(i, "]]>");
    } else if (i + 1 < n && (xml[i + 1] == '?' || xml[i + 1] == '!')) {
      skipPast(i, ">");
    } else if (i + 1 < n && xml[i + 1] == '/') {
      --depth;
      skipPast(i, ">");
    } else {
      // An opening tag: find its end outside quoted attribute values.
      std::size_t k = i + 1;
      char quote = 0;
      for (; k < n; ++k) {
        if (xml[k] == '\n') ++line;
        if (quote) {
          if (xml[k] == quote) quote = 0;
        } else if (xml[k] == '"' || xml[k] == '\'') {
          quote = xml[k];
        } else if (xml[k] == '>') {
          break;
        }
      }
      if (k < n && xml[k - 1] != '/' && ++depth > kMaxXmlDepth)
        throw ModelError(source + ":" + std::to_string(line) + ": XML elements nested more than " +
                         std::to_string(kMaxXmlDepth) + " deep (a URDF needs about 6, COLLADA about 12)");
      i = k + 1;
    }
  }
}

}  // namespace

void checkXmlInput(const std::string& xml, const std::string& source) {
  checkUtf8(xml, source);
  checkXmlDepth(xml, source);
}

}  // namespace dwmpc::detail
