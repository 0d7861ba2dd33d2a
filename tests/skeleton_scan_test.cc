// SPDX-License-Identifier: GPL-3.0-or-later
// The .skeleton.xml reader's fast path (formats/ogre_xml/skeleton_scan.h): whatever the
// scanner accepts, tinyxml2 (as the reader configures it) parses to the same tree (names,
// lines, attributes and their values, children); every document reads to the same Skeleton,
// diagnostics and errors with and without the fast path; the corpus (our XML and
// OgreXMLConverter's) takes the fast path.
#include "formats/ogre_xml/skeleton_scan.h"

#include <gtest/gtest.h>
#include <tinyxml2.h>

#include <cctype>
#include <string>
#include <vector>

#include "formats/ogre_skeleton/ogre_skeleton.h"
#include "formats/ogre_xml/ogre_xml.h"
#include "tests/test_util.h"

namespace meshpress {
namespace {

namespace fs = std::filesystem;
namespace ox = formats::ogre_xml;

std::vector<std::uint8_t> Bytes(std::string_view s) { return {s.begin(), s.end()}; }

// "" when the scanner's tree of `doc` is tinyxml2's, else the first difference. Only for
// documents the scanner accepts.
std::string CompareTrees(const ox::XmlScan& t, const std::vector<std::uint8_t>& doc) {
  tinyxml2::XMLDocument x(true, tinyxml2::PRESERVE_WHITESPACE);
  if (x.Parse(reinterpret_cast<const char*>(doc.data()), doc.size()) != tinyxml2::XML_SUCCESS)
    return std::string("tinyxml2 refuses it: ") + x.ErrorStr();
  std::uint32_t count = 0;
  std::string diff;
  auto walk = [&](auto& self, const tinyxml2::XMLElement* e, std::uint32_t i) -> void {
    for (; e && diff.empty(); e = e->NextSiblingElement(), i = t.Next(i)) {
      const std::string at = "element " + std::to_string(i) + " <" + e->Name() + ">";
      if (i == ox::XmlScan::kNone) {
        diff = at + ": the scan has no such element";
        return;
      }
      ++count;
      if (t.Name(i) != e->Name()) diff = at + ": name " + std::string(t.Name(i));
      if (t.Line(i) != e->GetLineNum())
        diff =
            at + ": line " + std::to_string(t.Line(i)) + ", not " + std::to_string(e->GetLineNum());
      std::uint32_t a = t.AttrBegin(i);
      for (const tinyxml2::XMLAttribute* xa = e->FirstAttribute(); xa && diff.empty();
           xa = xa->Next(), ++a) {
        if (a >= t.AttrEnd(i) || t.AttrName(a) != xa->Name() || t.AttrValue(a) != xa->Value())
          diff = at + ": attribute " + xa->Name() + "=\"" + xa->Value() + "\" differs";
      }
      if (diff.empty() && a != t.AttrEnd(i)) diff = at + ": more attributes";
      if (!diff.empty()) return;
      const std::uint32_t child = t.FirstChild(i);
      if ((child == ox::XmlScan::kNone) != (e->FirstChildElement() == nullptr)) {
        diff = at + ": children differ";
        return;
      }
      if (child != ox::XmlScan::kNone) self(self, e->FirstChildElement(), child);
    }
    if (diff.empty() && i != ox::XmlScan::kNone) diff = "the scan has another sibling";
  };
  if (x.RootElement() == nullptr) return "tinyxml2 has no root";
  if (x.RootElement()->NextSiblingElement()) return "tinyxml2 has two roots";
  walk(walk, x.RootElement(), 0);
  if (diff.empty() && count != t.size())
    diff = std::to_string(t.size()) + " elements, tinyxml2 " + std::to_string(count);
  return diff;
}

std::string Warnings(const Diagnostics& d) {
  std::string s;
  for (const Warning& w : d.warnings())
    s += (w.loss ? "warn " : "note ") + w.part + ": " + w.message + "\n";
  return s;
}

// Reads `doc` both ways and expects the same outcome; the scanner's tree, when it accepts
// the document, must be tinyxml2's. Returns whether the fast path gave the result.
bool ExpectSameBothWays(const std::vector<std::uint8_t>& doc, const std::string& what) {
  ox::XmlScan tree;
  if (tree.Scan(doc)) {
    EXPECT_EQ(CompareTrees(tree, doc), "") << what;
  }
  Diagnostics fast_diag, slow_diag;
  bool used = false;
  ox::SkeletonXmlReadOptions fast;
  fast.used_fast_path = &used;
  ox::SkeletonXmlReadOptions slow;
  slow.fast_path = false;
  const Result<model::Skeleton> a = ox::ReadSkeleton(doc, fast_diag, fast);
  const Result<model::Skeleton> b = ox::ReadSkeleton(doc, slow_diag, slow);
  EXPECT_EQ(a.ok(), b.ok()) << what << "\n"
                            << (a.ok() ? b.status().ToString() : a.status().ToString());
  if (a.ok() && b.ok()) {
    EXPECT_TRUE(*a == *b) << what;
  } else if (!a.ok() && !b.ok()) {
    EXPECT_EQ(a.status().ToString(), b.status().ToString()) << what;
    EXPECT_FALSE(used) << what;
  }
  EXPECT_EQ(Warnings(fast_diag), Warnings(slow_diag)) << what;
  return used;
}

bool ExpectSameBothWays(std::string_view doc, const std::string& what) {
  return ExpectSameBothWays(Bytes(doc), what);
}

// A small document of Ogre's dialect.
const char* const kSmall = R"(<?xml version="1.0" encoding="UTF-8"?>
<skeleton blendmode="average">
	<bones>
		<bone id="0" name="Root">
			<position x="1" y="2" z="3" />
			<rotation angle="1.5">
				<axis x="0" y="0" z="1" />
			</rotation>
		</bone>
		<bone id="1" name="Arm">
			<position x="0.5" y="0" z="0" />
			<rotation angle="0.25">
				<axis x="1" y="0" z="0" />
			</rotation>
		</bone>
	</bones>
	<bonehierarchy>
		<boneparent bone="Arm" parent="Root" />
	</bonehierarchy>
	<animations>
		<animation name="Wave" length="1">
			<tracks>
				<track bone="Arm">
					<keyframes>
						<keyframe time="0">
							<translate x="0" y="0" z="0" />
							<rotate angle="0.5">
								<axis x="0" y="1" z="0" />
							</rotate>
						</keyframe>
					</keyframes>
				</track>
			</tracks>
		</animation>
	</animations>
</skeleton>
)";

std::string Replace(std::string s, const std::string& from, const std::string& to) {
  const std::size_t at = s.find(from);
  if (at == std::string::npos) {
    ADD_FAILURE() << "'" << from << "' not in the document";
    return s;
  }
  return s.replace(at, from.size(), to);
}

std::string ReplaceAll(std::string s, const std::string& from, const std::string& to) {
  for (std::size_t at = s.find(from); at != std::string::npos; at = s.find(from, at + to.size()))
    s.replace(at, from.size(), to);
  return s;
}

TEST(SkeletonScan, TheSmallDocumentTakesTheFastPath) {
  EXPECT_TRUE(ExpectSameBothWays(kSmall, "small"));
}

// Each construct outside the subset (and some inside), both ways; which path reads it is
// said where it matters.
TEST(SkeletonScan, ConstructsInAndOutsideTheSubsetReadAlike) {
  const std::string s = kSmall;
  struct Case {
    std::string name, doc;
    int fast;  // 1: the fast path reads it, 0: it must fall back, -1: either
  } cases[] = {
      {"doctype", Replace(s, "<skeleton", "<!DOCTYPE skeleton>\n<skeleton"), 0},
      {"doctype subset",
       Replace(s, "<skeleton", "<!DOCTYPE skeleton [ <!ENTITY a \"b\"> ]>\n<skeleton"), 0},
      {"cdata", Replace(s, "<bones>", "<bones><![CDATA[x]]>"), 0},
      {"comment inside", Replace(s, "<bones>", "<bones><!-- c -->"), 0},
      {"comment before", Replace(s, "<skeleton", "<!-- c\n\n -->\n<skeleton"), 1},
      {"comment after", s + "<!-- c -->\n", 1},
      {"comment with --", Replace(s, "<skeleton", "<!-- a -- b -->\n<skeleton"), 0},
      {"decl after a comment", "<!-- c -->\n" + s, 0},
      {"pi before root", Replace(s, "<skeleton", "<?pi x?>\n<skeleton"), 1},
      {"pi after root", s + "<?pi x?>\n", 0},
      {"pi inside", Replace(s, "<bones>", "<bones><?pi x?>"), 0},
      {"bom", "\xEF\xBB\xBF" + s, 1},
      {"blank then bom", " \xEF\xBB\xBF" + s, -1},
      {"no declaration", s.substr(s.find("<skeleton")), 1},
      {"entity in element name", Replace(s, "<bones>", "<bo&amp;nes>"), 0},
      {"entity in attribute name", Replace(s, "name=\"Root\"", "na&amp;me=\"Root\""), 0},
      {"non-ascii name", Replace(s, "<bones>", "<bones><b\xC3\xA9/>"), 0},
      {"tab in attribute", ReplaceAll(s, "\"Arm\"", "\"A\trm\""), 1},
      {"cr in attribute", ReplaceAll(s, "\"Arm\"", "\"A\rrm\""), 1},
      {"cr lf in attribute", ReplaceAll(s, "\"Arm\"", "\"A\r\nrm\""), 1},
      {"lf cr in attribute", ReplaceAll(s, "\"Arm\"", "\"A\n\rrm\""), 1},
      {"lf in attribute", ReplaceAll(s, "\"Arm\"", "\"A\n\nrm\""), 1},
      {"cr lf line ends", ReplaceAll(s, "\n", "\r\n"), 1},
      {"cr line ends", ReplaceAll(s, "\n", "\r"), 1},
      {"single quotes", ReplaceAll(s, "\"", "'"), 1},
      {"quote in value", ReplaceAll(s, "\"Arm\"", "'A\"rm'"), 1},
      {"entities", ReplaceAll(s, "\"Arm\"", "\"&lt;A&amp;r&gt;m&quot;&apos;\""), 1},
      {"char refs", ReplaceAll(s, "\"Arm\"", "\"&#65;&#x72;&#X6d;\""), -1},
      {"char refs ok", ReplaceAll(s, "\"Arm\"", "\"&#65;&#x72;&#x6D;&#9;&#13;&#xe9;&#x1F600;\""),
       1},
      {"char ref 0", ReplaceAll(s, "\"Arm\"", "\"&#0;\""), -1},
      {"char ref surrogate", ReplaceAll(s, "\"Arm\"", "\"&#xD800;\""), -1},
      {"char ref too big", ReplaceAll(s, "\"Arm\"", "\"&#x110000;\""), -1},
      {"char ref long", ReplaceAll(s, "\"Arm\"", "\"&#x00000000041;\""), -1},
      {"char ref empty", ReplaceAll(s, "\"Arm\"", "\"&#;&#x;\""), -1},
      {"char ref unterminated", ReplaceAll(s, "\"Arm\"", "\"&#65\""), -1},
      {"unknown entity", ReplaceAll(s, "\"Arm\"", "\"A&foo;rm\""), 0},
      {"bare ampersand", ReplaceAll(s, "\"Arm\"", "\"A&rm\""), 0},
      {"lt in value", ReplaceAll(s, "\"Arm\"", "\"A<rm\""), 0},
      {"gt in value", ReplaceAll(s, "\"Arm\"", "\"A>rm\""), 1},
      {"duplicate attribute", Replace(s, "name=\"Root\"", "name=\"Root\" name=\"Root\""), 0},
      {"no blank between attributes", Replace(s, "id=\"0\" name", "id=\"0\"name"), 0},
      {"blanks around =", Replace(s, "id=\"0\"", "id \n= \t\"0\""), 1},
      {"vertical tab", Replace(s, "id=\"0\" name", "id=\"0\"\vname"), 0},
      {"text", Replace(s, "<bones>", "<bones>x"), 0},
      {"text after root", s + "x", 0},
      {"second root", s + "<skeleton/>", 0},
      {"mismatched end", Replace(s, "</bones>", "</bone>"), 0},
      {"end tag with blank", Replace(s, "</bones>", "</bones \n>"), 1},
      {"end tag with blank first", Replace(s, "</bones>", "</ bones>"), 0},
      {"blank after <", Replace(s, "<bones>", "< bones>"), 0},
      {"unclosed", s.substr(0, s.rfind("</skeleton>")), 0},
      {"self-closing root", "<skeleton/>", -1},
      {"empty elements", Replace(s, "<animations>", "<animations></animations><x></x><animations>"),
       1},
      {"extension element", Replace(s, "<tracks>", "<mp:extra a='1'/><tracks>"), 1},
      {"unquoted", Replace(s, "id=\"0\"", "id=0"), 0},
      {"not skeleton", ReplaceAll(s, "skeleton", "mesh"), 0},
      {"no root", "<?xml version=\"1.0\"?>\n", 0},
      {"only blanks", " \n", 0},
      {"70 levels",
       Replace(s, "<tracks>",
               [] {
                 std::string d;
                 for (int i = 0; i < 70; ++i) d += "<d>";
                 for (int i = 0; i < 70; ++i) d += "</d>";
                 return d;
               }() +
                   "<tracks>"),
       0},
      {"latin-1 byte", ReplaceAll(s, "\"Arm\"", "\"A\xE9rm\""), 1},
      {"control byte", ReplaceAll(s, "\"Arm\"", "\"A\x01rm\""), 1},
      {"reader error", Replace(s, "<track bone=\"Arm\">", "<track bone=\"Leg\">"), 0},
  };
  for (const Case& c : cases) {
    const bool used = ExpectSameBothWays(c.doc, c.name);
    if (c.fast >= 0) {
      EXPECT_EQ(used, c.fast == 1) << c.name;
    }
  }
}

TEST(SkeletonScan, EveryPrefixAndEveryByteDroppedReadsAlike) {
  const std::string s = kSmall;
  for (std::size_t n = 0; n <= s.size(); ++n)
    ExpectSameBothWays(s.substr(0, n), "prefix " + std::to_string(n));
  for (std::size_t i = 0; i < s.size(); ++i)
    ExpectSameBothWays(std::string(s).erase(i, 1), "without byte " + std::to_string(i));
  // Every byte replaced by each of the characters that matter to the scanner.
  for (std::size_t i = 0; i < s.size(); i += 3)
    for (char c : {'<', '>', '"', '\'', '&', '/', '=', '\r', '?', '!', ' '}) {
      std::string m = s;
      m[i] = c;
      ExpectSameBothWays(m, "byte " + std::to_string(i) + " as " + std::string(1, c));
    }
}

// The corpus, our XML and OgreXMLConverter's: the same skeletons both ways, on the fast path.
class SkeletonScanCorpus : public ::testing::TestWithParam<std::string> {};

TEST_P(SkeletonScanCorpus, OursAndOgresXmlTakeTheFastPath) {
  const fs::path path = GetParam() == "Sinbad.skeleton"
                            ? testing::CorpusFile("ogre-media", "packs/Sinbad/Sinbad.skeleton")
                            : testing::CorpusFile("ogre-media", "models/" + GetParam());
  ASSERT_TRUE(fs::exists(path)) << path << " missing: the corpus is ../shared";
  const std::vector<std::uint8_t> binary = testing::ReadBytes(path);
  Diagnostics diag;
  Result<model::Skeleton> s = formats::ogre_skeleton::Read(binary, diag);
  ASSERT_TRUE(s.ok()) << s.status().ToString();
  Result<std::vector<std::uint8_t>> ours = ox::WriteSkeleton(*s, diag);
  ASSERT_TRUE(ours.ok()) << ours.status().ToString();
  EXPECT_TRUE(ExpectSameBothWays(*ours, "our XML of " + GetParam())) << "fell back";

  ASSERT_TRUE(testing::HaveProgram("OgreXMLConverter")) << "run tools/install-deps.sh";
  testing::TempDir dir;
  fs::copy_file(path, dir / "in.skeleton");
  testing::CommandResult r =
      testing::Run({"OgreXMLConverter", "-q", "-log", (dir / "log").string(),
                    (dir / "in.skeleton").string(), (dir / "ogre.skeleton.xml").string()},
                   dir.path());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_TRUE(ExpectSameBothWays(testing::ReadBytes(dir / "ogre.skeleton.xml"),
                                 "Ogre's XML of " + GetParam()))
      << "fell back";
}

INSTANTIATE_TEST_SUITE_P(Corpus, SkeletonScanCorpus,
                         ::testing::Values("ninja.skeleton", "robot.skeleton", "jaiqua.skeleton",
                                           "fish.skeleton", "penguin.skeleton",
                                           "spine.mesh.skeleton", "Sinbad.skeleton"),
                         [](const ::testing::TestParamInfo<std::string>& param) {
                           std::string n = param.param;
                           for (char& c : n)
                             if (!std::isalnum(static_cast<unsigned char>(c))) c = '_';
                           return n;
                         });

}  // namespace
}  // namespace meshpress
