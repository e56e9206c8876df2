// The checks every XML reader (URDF, SRDF, COLLADA) runs before TinyXML: text that is not
// UTF-8, or holds a NUL, is refused with the file, line and byte named. TinyXML 2.6 reads
// past the end of a text that ends inside a multi-byte character (the fuzzer's finding
// tests/data/truncated_utf8.xml); UTF-8 text is read as before.
#include <gtest/gtest.h>

#include <dwmpc/model/mesh_vertices.hpp>
#include <dwmpc/model/model_error.hpp>
#include <dwmpc/model/srdf.hpp>
#include <fstream>
#include <sstream>

#include "test_helpers.hpp"

namespace dwmpc {
namespace {

std::string fileBytes(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

const std::string kFinding = std::string(DWMPC_CONFIG_DIR) + "/../tests/data/truncated_utf8.xml";

TEST(XmlGuard, TheFuzzFindingIsRefusedByEveryReader) {
  const std::string bytes = fileBytes(kFinding);
  ASSERT_EQ(bytes.size(), 13u) << "the finding's file is missing or changed: " << kFinding;
  const std::string expected = ":1: a UTF-8 character cut off by the end of the file at byte 12";
  std::string m = test::messageOf<ModelError>([&] { loadUrdfString(bytes, "finding.urdf"); });
  EXPECT_NE(m.find("finding.urdf" + expected), std::string::npos) << m;
  const std::string srdf = test::writeTemp("finding.srdf", bytes);
  m = test::messageOf<ModelError>([&] { loadSrdfPostures(srdf); });
  EXPECT_NE(m.find("finding.srdf" + expected), std::string::npos) << m;
  const std::string dae = test::writeTemp("finding.dae", bytes);
  m = test::messageOf<ModelError>([&] { loadMeshVertices(dae); });
  EXPECT_NE(m.find("finding.dae" + expected), std::string::npos) << m;
}

TEST(XmlGuard, EachKindOfBadByteIsNamedWithItsLine) {
  const std::string head = "<robot name=\"r\">\n<!-- ";
  const std::string tail = " -->\n<link name=\"a\"/></robot>";
  const std::vector<std::pair<std::string, std::string>> cases = {
      {std::string("\x80", 1), "a byte that starts no UTF-8 character at byte 22"},
      {std::string("\xC0\xAF", 2), "a byte that starts no UTF-8 character"},         // overlong '/'
      {std::string("\xE0\x80\xAF", 3), "a byte sequence UTF-8 does not allow"},      // overlong
      {std::string("\xED\xA0\x80", 3), "a byte sequence UTF-8 does not allow"},      // surrogate
      {std::string("\xF4\x90\x80\x80", 4), "a byte sequence UTF-8 does not allow"},  // > U+10FFFF
      {std::string("\xE2\x86", 2), "an incomplete UTF-8 character"},
      {std::string("a\0b", 3), "a NUL byte at byte 23"},
  };
  for (const auto& [bad, what] : cases) {
    const std::string m = test::messageOf<ModelError>([&] { loadUrdfString(head + bad + tail, "bad.urdf"); });
    EXPECT_NE(m.find("bad.urdf:2: " + what), std::string::npos) << m;
    EXPECT_NE(m.find("expected UTF-8 text"), std::string::npos) << m;
  }
}

TEST(XmlGuard, Utf8TextIsReadAsBefore) {
  // Two-, three- and four-byte characters and a byte-order mark, in comments and names.
  const std::string text =
      "\xEF\xBB\xBF<robot name=\"q\"><!-- Fu\xC3\x9F \xE2\x86\x90 \xF0\x9F\xA6\xBF -->"
      "<group_state name=\"st\xC3\xA4nd\" group=\"all\"><joint name=\"j\" "
      "value=\"0.5\"/></group_state></robot>";
  const std::vector<SrdfPosture> postures = loadSrdfPostures(test::writeTemp("utf8.srdf", text));
  ASSERT_EQ(postures.size(), 1u);
  EXPECT_EQ(postures[0].name, "st\xC3\xA4nd");
  ASSERT_EQ(postures[0].joints.size(), 1u);
  EXPECT_DOUBLE_EQ(postures[0].joints[0].second, 0.5);
  const RobotModel model = loadUrdfString(
      "<robot name=\"r\"><!-- \xE2\x86\x90 --><link name=\"w\"/><joint name=\"j\" type=\"revolute\">"
      "<parent link=\"w\"/><child link=\"p\"/><axis xyz=\"0 1 0\"/>"
      "<limit lower=\"-1\" upper=\"1\" effort=\"5\" velocity=\"3\"/></joint><link name=\"p\"><inertial>"
      "<mass value=\"1\"/><inertia ixx=\"0.01\" ixy=\"0\" ixz=\"0\" iyy=\"0.01\" iyz=\"0\" izz=\"0.01\"/>"
      "</inertial></link></robot>",
      "utf8.urdf");
  EXPECT_EQ(model.jointNames(), std::vector<std::string>{"j"});
}

}  // namespace
}  // namespace dwmpc
