#pragma once
// Private to core: what every XML input (URDF, SRDF, COLLADA) must pass before TinyXML
// reads it. TinyXML 2.6 recurses per element and, in UTF-8 mode, steps over a
// multi-byte sequence by its lead byte's length without looking for the end of the text:
// both are refused here first, with the file and line named.

#include <string>

namespace dwmpc::detail {

constexpr int kMaxXmlDepth = 64;  // element nesting (a URDF needs about 6)

/// Throws ModelError unless `xml` is UTF-8 without NUL bytes and nested at most
/// kMaxXmlDepth deep; `source` names the input in the message.
void checkXmlInput(const std::string& xml, const std::string& source);

}  // namespace dwmpc::detail
