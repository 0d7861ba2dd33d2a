// SPDX-License-Identifier: GPL-3.0-or-later
// The Ogre XML plug-in: binary -> XML -> binary is exact on every corpus file; Ogre's
// converter reads our XML; our reader reads Ogre's XML as Ogre does; bad XML gives an error
// with the line.
#include "formats/ogre_xml/ogre_xml.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cstring>
#include <sstream>

#include "formats/ogre_binary/ogre_binary.h"
#include "src/model/vertex_format.h"
#include "tests/asset_testing.h"
#include "tests/test_util.h"

namespace meshpress {
namespace {

namespace fs = std::filesystem;
namespace ob = formats::ogre_binary;
namespace ox = formats::ogre_xml;

std::vector<std::uint8_t> Bytes(std::string_view s) { return {s.begin(), s.end()}; }

model::Asset ReadBinary(const std::vector<std::uint8_t>& bytes) {
  Diagnostics diag;
  Result<model::Asset> a = ob::Read(bytes, diag);
  if (!a.ok()) ADD_FAILURE() << a.status().ToString();
  return a.ok() ? std::move(a).value() : model::Asset{};
}

std::vector<std::uint8_t> WriteBinary(const model::Asset& a) {
  Diagnostics diag;
  Result<std::vector<std::uint8_t>> b = ob::Write(a, {}, diag);
  if (!b.ok()) ADD_FAILURE() << b.status().ToString();
  return b.ok() ? std::move(b).value() : std::vector<std::uint8_t>{};
}

bool OgreCanRead(const fs::path& p) {
  std::string n = p.filename().string();
  return n != "models_lego.mesh" && n != "models_TestLevel_b0.mesh";
}
// Ogre 1.12's XML import fails on these (ogre-tools.md: material BaseWhite already exists, or
// one material name used twice in the file).
bool OgreCanImportXml(const fs::path& p) {
  static const char* const kFails[] = {"models_column.mesh",    "models_cornell.mesh",
                                       "models_cube.mesh",      "models_sphere.mesh",
                                       "models_uv_sphere.mesh", "models_ninja.mesh"};
  for (const char* f : kFails)
    if (p.filename() == f) return false;
  return OgreCanRead(p);
}

testing::CommandResult Converter(const fs::path& in, const fs::path& out,
                                 const testing::TempDir& dir) {
  return testing::Run(
      {"OgreXMLConverter", "-q", "-log", (dir / "log").string(), in.string(), out.string()},
      dir.path());
}

class XmlCorpus : public ::testing::TestWithParam<fs::path> {};

// Acceptance 1: the XML loses nothing.
TEST_P(XmlCorpus, BinaryToXmlToBinaryIsExact) {
  const std::vector<std::uint8_t> original = testing::ReadBytes(GetParam());
  model::Asset a = ReadBinary(original);
  const std::vector<std::uint8_t> direct = WriteBinary(a);
  Diagnostics diag;
  Result<std::vector<std::uint8_t>> xml = ox::Write(a, diag);
  ASSERT_TRUE(xml.ok()) << xml.status().ToString();
  EXPECT_TRUE(diag.empty());
  Result<model::Asset> back = ox::Read(*xml, diag);
  ASSERT_TRUE(back.ok()) << back.status().ToString();
  EXPECT_EQ(back->source.format, "ogre-xml");
  model::Asset expected = a;
  expected.source.format = "ogre-xml";
  EXPECT_EQ(testing::AssetDifference(expected, *back), "");
  EXPECT_EQ(testing::FirstDifference(direct, WriteBinary(*back)), "");
  // Our XML of our XML is the same text: the writer is deterministic and loses nothing.
  Result<std::vector<std::uint8_t>> again = ox::Write(*back, diag);
  ASSERT_TRUE(again.ok());
  EXPECT_EQ(testing::FirstDifference(*xml, *again), "");
}

// Ogre's XML with what its importer is known to change made comparable: it lays each buffer
// out in its own fixed order (6.4), so elements of a vertex and flags of a buffer are sorted;
// it gives every pose normals (pitfall 28), which are dropped where the original had none.
std::string OgreComparable(std::string xml, bool drop_pose_normals) {
  // (Parsed by hand: std::regex trips GCC 12's -Wmaybe-uninitialized in the sanitizer build.)
  if (drop_pose_normals)
    for (std::size_t at; (at = xml.find(" nx=\"")) != std::string::npos;) {
      std::size_t end = at;
      for (int quotes = 0; quotes < 6 && end < xml.size(); ++end) quotes += xml[end] == '"';
      xml.erase(at, end - at);  // nx="..." ny="..." nz="..."
    }
  std::vector<std::string> lines;
  std::stringstream ss(xml);
  for (std::string line; std::getline(ss, line);) lines.push_back(line);
  std::string out;
  for (std::size_t i = 0; i < lines.size(); ++i) {
    std::string& l = lines[i];
    if (l.find("<vertexbuffer ") != std::string::npos) {
      std::vector<std::string> attrs;  // name="value" pieces
      for (std::size_t at = l.find(' '); at != std::string::npos;) {
        std::size_t q1 = l.find('"', at), q2 = q1 == std::string::npos ? q1 : l.find('"', q1 + 1);
        if (q2 == std::string::npos) break;
        attrs.push_back(l.substr(at + 1, q2 - at));
        at = l.find(' ', q2);
      }
      std::sort(attrs.begin(), attrs.end());
      l = "<vertexbuffer";
      for (const std::string& a : attrs) l += " " + a;
    }
    if (l.find("<vertex>") != std::string::npos) {
      std::size_t j = i + 1;
      while (j < lines.size() && lines[j].find("</vertex>") == std::string::npos) ++j;
      std::sort(lines.begin() + static_cast<long>(i) + 1, lines.begin() + static_cast<long>(j));
    }
    out += l + "\n";
  }
  return out;
}

// Acceptance 2: OgreXMLConverter turns our XML into a binary that it sees as the original.
TEST_P(XmlCorpus, OgreConverterReadsOurXmlAsTheOriginal) {
  if (!OgreCanImportXml(GetParam())) GTEST_SKIP() << "Ogre 1.12 cannot convert this file";
  ASSERT_TRUE(testing::HaveProgram("OgreXMLConverter")) << "run tools/install-deps.sh";
  testing::TempDir dir;
  fs::copy_file(GetParam(), dir / "original.mesh");
  ASSERT_EQ(Converter(dir / "original.mesh", dir / "original.mesh.xml", dir).exit_code, 0);
  model::Asset a = ReadBinary(testing::ReadBytes(GetParam()));
  Diagnostics diag;
  testing::WriteBytes(dir / "ours.mesh.xml", ox::Write(a, diag).value());
  auto r = Converter(dir / "ours.mesh.xml", dir / "ogre.mesh", dir);
  ASSERT_EQ(r.exit_code, 0) << testing::ReadText(dir / "log");
  ASSERT_EQ(Converter(dir / "ogre.mesh", dir / "ogre.mesh.xml", dir).exit_code, 0);
  bool had_pose_normals = false;
  if (a.poses)
    for (const model::Pose& p : *a.poses) had_pose_normals |= p.includes_normals.value_or(false);
  EXPECT_EQ(OgreComparable(testing::ReadText(dir / "ogre.mesh.xml"), !had_pose_normals),
            OgreComparable(testing::ReadText(dir / "original.mesh.xml"), false));
}

// Acceptance 3: Ogre's own XML read by us gives what OgreXMLConverter makes of it, except
// what Ogre's importer changes by itself: it writes the submesh name table in hash-map order
// and gives every pose normals.
TEST_P(XmlCorpus, OgresXmlReadsAsOgreImportsIt) {
  if (!OgreCanImportXml(GetParam())) GTEST_SKIP() << "Ogre 1.12 cannot convert this file";
  testing::TempDir dir;
  fs::copy_file(GetParam(), dir / "original.mesh");
  ASSERT_EQ(Converter(dir / "original.mesh", dir / "ogre.mesh.xml", dir).exit_code, 0);
  ASSERT_EQ(Converter(dir / "ogre.mesh.xml", dir / "ogre.mesh", dir).exit_code, 0);
  model::Asset ogre = ReadBinary(testing::ReadBytes(dir / "ogre.mesh"));
  Diagnostics diag;
  Result<model::Asset> ours = ox::Read(testing::ReadBytes(dir / "ogre.mesh.xml"), diag);
  ASSERT_TRUE(ours.ok()) << ours.status().ToString();
  EXPECT_FALSE(diag.HasLoss());
  model::Asset mine = ReadBinary(WriteBinary(*ours));
  mine.source = ogre.source;
  auto by_index = [](const model::SubMeshName& x, const model::SubMeshName& y) {
    return std::tie(x.index, x.name) < std::tie(y.index, y.name);
  };
  for (model::Asset* a : {&mine, &ogre})
    if (a->submesh_names) std::sort(a->submesh_names->begin(), a->submesh_names->end(), by_index);
  if (mine.poses && ogre.poses && mine.poses->size() == ogre.poses->size())
    for (std::size_t i = 0; i < mine.poses->size(); ++i) {
      model::Pose& p = (*mine.poses)[i];
      if (p.includes_normals == false && (*ogre.poses)[i].includes_normals == true) {
        p.includes_normals = true;  // Ogre adds zero normals to poses that have none
        for (model::PoseVertex& v : p.vertices)
          for (int k = 0; k < 3; ++k) v.normal[k] = 0.0f;
      }
    }
  EXPECT_EQ(testing::AssetDifference(mine, ogre), "");
}

std::string Name(const ::testing::TestParamInfo<fs::path>& info) {
  std::string s = info.param.filename().string();
  for (char& c : s)
    if (!std::isalnum(static_cast<unsigned char>(c))) c = '_';
  return s;
}

INSTANTIATE_TEST_SUITE_P(Corpus, XmlCorpus, ::testing::ValuesIn(testing::CorpusFiles("ogre")),
                         Name);

// --- reading what exporters write -------------------------------------------------------------

const char* const kExporterXml = R"(<?xml version="1.0" encoding="UTF-8"?>
<!-- written by hand the way exporters do: CRLF, comments, attributes in any order -->
<mesh>
  <submeshes>
    <submesh material="Wall" >
      <faces>
        <face v3="2" v1="0" v2="1"/>
        <!-- a comment between faces -->
        <face v1="0" v2="2" v3="3"/>
      </faces>
      <geometry vertexcount="4">
        <vertexbuffer colours_diffuse="true" positions="true" normals="yes" texture_coords="1">
          <vertex><position x="0" y="0" z="0"/><normal x="0" y="0" z="1"/>
            <colour_diffuse value="1 0 0"/><texcoord u="0" v="0"/></vertex>
          <vertex><position x="1" y="0" z="0"/><normal x="0" y="0" z="1"/>
            <colour_diffuse value="0 1 0 0.5"/><texcoord v="0" u="1"/></vertex>
          <vertex><position x="1" y="1" z="0"/><normal x="0" y="0" z="1"/>
            <colour_diffuse value="0.0117647 0.2 0.4 1"/><texcoord u="1" v="1"/></vertex>
          <vertex><position z="0" y="1" x="0"/><normal x="0" y="0" z="1"/>
            <colour_diffuse value="1 1 1 1"/><texcoord u="0" v="1"/></vertex>
        </vertexbuffer>
      </geometry>
    </submesh>
    <submesh material="Strip" usesharedvertices="true" operationtype="triangle_strip">
      <faces count="2"><face v1="0" v2="1" v3="2"/><face v1="3"/></faces>
    </submesh>
  </submeshes>
  <sharedgeometry vertexcount="4">
    <vertexbuffer positions="true">
      <vertex><position x="0" y="0" z="1"/></vertex>
      <vertex><position x="1" y="0" z="1"/></vertex>
      <vertex><position x="0" y="1" z="1"/></vertex>
      <vertex><position x="1" y="1" z="1"/></vertex>
    </vertexbuffer>
  </sharedgeometry>
</mesh>
)";

std::string Crlf(std::string s) {
  std::string out;
  for (char c : s) {
    if (c == '\n') out += '\r';
    out += c;
  }
  return out;
}

TEST(XmlExporters, ReadsDefaultsNotationsCommentsAndCrlf) {
  Diagnostics diag;
  Result<model::Asset> a = ox::Read(Bytes(Crlf(kExporterXml)), diag);
  ASSERT_TRUE(a.ok()) << a.status().ToString();
  ASSERT_EQ(a->submeshes.size(), 2u);
  const model::SubMesh& wall = a->submeshes[0];
  EXPECT_FALSE(wall.use_shared_vertices);  // Ogre's default, whatever the DTD says
  EXPECT_EQ(wall.operation, model::kTriangleList);
  EXPECT_EQ(wall.index.indices, (std::vector<std::uint32_t>{0, 1, 2, 0, 2, 3}));
  const model::VertexData& g = *wall.geometry;
  // Ogre's fixed layout: position, normal, diffuse (packed ABGR), texcoord.
  ASSERT_EQ(g.elements.size(), 4u);
  EXPECT_EQ(g.elements[2].semantic, model::kDiffuse);
  EXPECT_EQ(g.elements[2].type, model::kColourAbgr);
  EXPECT_EQ(g.buffers[0].vertex_size, 12 + 12 + 4 + 8);
  const std::uint8_t* c0 = g.ElementBytes(g.elements[2], 0);
  EXPECT_EQ((std::vector<int>{c0[0], c0[1], c0[2], c0[3]}), (std::vector<int>{255, 0, 0, 255}))
      << "three values mean opaque";
  const std::uint8_t* c1 = g.ElementBytes(g.elements[2], 1);
  EXPECT_EQ(c1[3], 128);  // 0.5 * 255 rounded
  const std::uint8_t* c2 = g.ElementBytes(g.elements[2], 2);
  EXPECT_EQ(c2[0], 3)
      << "0.0117647 is 3/255 written with 6 digits: rounding, not Ogre's truncation";
  const model::SubMesh& strip = a->submeshes[1];
  EXPECT_TRUE(strip.use_shared_vertices);
  EXPECT_EQ(strip.operation, model::kTriangleStrip);
  EXPECT_EQ(strip.index.indices, (std::vector<std::uint32_t>{0, 1, 2, 3}));
  ASSERT_TRUE(a->bounds.has_value());  // computed from the positions, as Ogre does
  EXPECT_EQ(static_cast<float>(a->bounds->max[2]), 1.0f);
  EXPECT_TRUE(a->submesh_names.has_value());
}

// --- bad XML ----------------------------------------------------------------------------------

struct BadCase {
  const char* what;
  std::string xml;
  int line;  // where the error must point
};

std::string Replace(std::string s, const std::string& from, const std::string& to) {
  std::size_t at = s.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  if (at != std::string::npos) s.replace(at, from.size(), to);
  return s;
}

int LineOf(const std::string& s, const std::string& needle) {
  std::size_t at = s.find(needle);
  return 1 + static_cast<int>(std::count(s.begin(), s.begin() + static_cast<long>(at), '\n'));
}

TEST(XmlErrors, WrongInputGivesTheLine) {
  const std::string good = kExporterXml;
  std::vector<BadCase> cases = {
      {"unclosed tag", Replace(good, "</faces>\n      <geometry", "\n      <geometry"), 0},
      {"non-numeric attribute", Replace(good, R"(x="1" y="0" z="0")", R"(x="one" y="0" z="0")"),
       LineOf(good, R"(x="1" y="0" z="0")")},
      {"NaN attribute", Replace(good, R"(x="1" y="1" z="0")", R"(x="nan" y="1" z="0")"),
       LineOf(good, R"(x="1" y="1" z="0")")},
      {"infinite attribute", Replace(good, R"(u="1" v="1")", R"(u="inf" v="1")"),
       LineOf(good, R"(u="1" v="1")")},
      {"index beyond the vertices",
       Replace(good, R"(v1="0" v2="2" v3="3")", R"(v1="0" v2="2" v3="4")"),
       LineOf(good, "<faces>")},
      {"vertex count disagrees",
       Replace(good, R"(<geometry vertexcount="4">)", R"(<geometry vertexcount="5">)"),
       LineOf(good, "<vertexbuffer colours")},
      {"face count disagrees", Replace(good, R"(<faces count="2">)", R"(<faces count="3">)"),
       LineOf(good, R"(<faces count="2">)")},
      {"unknown operation", Replace(good, "triangle_strip", "triangle_soup"),
       LineOf(good, "triangle_strip")},
      {"missing texcoord component",
       Replace(good, R"(<texcoord u="1" v="1"/>)", R"(<texcoord u="1"/>)"),
       LineOf(good, R"(<texcoord u="1" v="1"/>)")},
      {"not a mesh", "<?xml version=\"1.0\"?>\n<skeleton/>\n", 2},
      // A stray end tag among the faces (found by fuzz_ogre_xml: parsed alone, a batch ended
      // there without an error).
      {"stray end tag", Replace(good, "<!-- a comment between faces -->", "</vertex>"),
       LineOf(good, "<faces>")},
      // NUL bytes between vertices (found by fuzz_ogre_xml: tinyxml2 alone stops at them).
      {"NUL bytes",
       Replace(good, "<vertex><position x=\"1\" y=\"0\"",
               std::string(5, '\0') + "<vertex><position x=\"1\" y=\"0\""),
       LineOf(good, "<vertex><position x=\"1\" y=\"0\"")},
      // Malformed XML in a second <faces>, which the reader does not read (found by
      // fuzz_ogre_xml: batched, that content was never parsed).
      {"malformed face in a second <faces>",
       Replace(good, "</faces>\n      <geometry",
               "</faces>\n<faces><face v1=\"0\" v1=\"1\"/></faces>\n      <geometry"),
       LineOf(good, "</faces>\n      <geometry") + 1},
      // Content that closes its container early: tinyxml2 reads "< /faces>" as an end tag,
      // and a batch then stopped silently at the container's own end tag (fuzz_ogre_xml).
      {"a container closed early by \"< /faces>\"",
       Replace(good, "</faces>\n      <geometry", "< /faces>\n</faces>\n      <geometry"),
       LineOf(good, "<submesh ")},  // tinyxml2 names the element the stray end tag meets
      {"empty document", "", 0},
  };
  // Whole-document parsing, and the batched parsing of big documents forced onto this small
  // one (one child per batch, and a few per batch): the same error at the same line.
  const ox::XmlReadOptions modes[] = {{}, {0, 1, true}, {0, 64, true}};
  for (const ox::XmlReadOptions& mode : modes)
    for (const BadCase& c : cases) {
      SCOPED_TRACE("batch bytes " + std::to_string(mode.bulk_batch_bytes));
      Diagnostics diag;
      Result<model::Asset> a = ox::Read(Bytes(c.xml), diag, mode);
      ASSERT_FALSE(a.ok()) << c.what;
      EXPECT_EQ(a.status().code(), ErrorCode::kInvalidInput) << c.what;
      EXPECT_NE(a.status().location().find("line "), std::string::npos) << c.what;
      if (c.line > 0) {
        EXPECT_EQ(a.status().location(), "line " + std::to_string(c.line))
            << c.what << ": " << a.status().ToString();
      }
    }
}

// Markup inside bulk elements that a naive splitter would misread: comments and CDATA that
// hold end tags, quoted attribute values with '>' and '<'-free tricks, CRLF, errors in late
// batches.
TEST(XmlBulk, BatchedParsingReadsWhatWholeParsingReads) {
  std::string tricky = Replace(kExporterXml, "<!-- a comment between faces -->",
                               "<!-- </faces> <face v1=\"9\"/> --><![CDATA[ </faces> ]]>");
  tricky = Replace(tricky, R"(<face v1="0" v2="2" v3="3"/>)",
                   R"(<face v1="0" v2="2" v3="3" note="a>b"   />)");
  tricky = Replace(tricky, "<vertex><position x=\"1\" y=\"1\" z=\"1\"/></vertex>",
                   "<vertex><position x=\"1\" y=\"1\" z=\"1\"/><!-- </vertexbuffer> --></vertex>");
  std::vector<std::string> docs = {kExporterXml, Crlf(kExporterXml), tricky, Crlf(tricky)};
  for (const char* name : {"models_sibenik.mesh", "models_ninja.mesh", "models_facial.mesh",
                           "models_ogrehead.mesh", "PCZAppMedia_room_nxpxnypynzpz.mesh"}) {
    Diagnostics diag;
    model::Asset a = ReadBinary(testing::ReadBytes(testing::CorpusFile("ogre", name)));
    std::vector<std::uint8_t> xml = ox::Write(a, diag).value();
    docs.emplace_back(xml.begin(), xml.end());
  }
  for (const std::string& doc : docs) {
    Diagnostics d0;
    Result<model::Asset> whole = ox::Read(Bytes(doc), d0, {.bulk = false});
    ASSERT_TRUE(whole.ok()) << whole.status().ToString();
    for (std::size_t batch : {std::size_t{1}, std::size_t{100}, std::size_t{256 * 1024}}) {
      Diagnostics d1;
      Result<model::Asset> batched = ox::Read(Bytes(doc), d1, {0, batch, true});
      ASSERT_TRUE(batched.ok()) << batch << ": " << batched.status().ToString();
      EXPECT_EQ(testing::AssetDifference(*whole, *batched), "") << batch;
      EXPECT_EQ(d0.warnings(), d1.warnings());
    }
  }
  // A malformed vertex deep inside the sibenik's big vertex buffer: the same line both ways.
  std::string& big = docs[4];
  const std::size_t at = big.find("<position", big.size() / 2);
  ASSERT_NE(at, std::string::npos);
  std::string broken = big;
  broken.replace(at, 9, "<position x=\"1\" x");  // duplicate attribute
  Diagnostics d;
  Result<model::Asset> w = ox::Read(Bytes(broken), d, {.bulk = false});
  Result<model::Asset> b = ox::Read(Bytes(broken), d);
  ASSERT_FALSE(w.ok());
  ASSERT_FALSE(b.ok());
  EXPECT_EQ(w.status().location(), b.status().location());
  EXPECT_EQ(b.status().location(), "line " + std::to_string(LineOf(broken, "<position x=\"1\" x")));
}

TEST(XmlErrors, EveryPrefixOfADocumentIsRejected) {
  model::Asset a = ReadBinary(testing::ReadBytes(testing::CorpusFile("ogre", "models_cube.mesh")));
  Diagnostics diag;
  std::vector<std::uint8_t> xml = ox::Write(a, diag).value();
  // The last bytes are "</mesh>\n": every shorter prefix is an unfinished document.
  for (std::size_t len = 0; len + 1 < xml.size(); ++len) {
    Result<model::Asset> r = ox::Read(std::span(xml).first(len), diag);
    ASSERT_FALSE(r.ok()) << "prefix " << len << " accepted";
    EXPECT_NE(r.status().location().find("line "), std::string::npos);
    r = ox::Read(std::span(xml).first(len), diag, {0, 32, true});  // batched
    ASSERT_FALSE(r.ok()) << "prefix " << len << " accepted in batches";
    EXPECT_NE(r.status().location().find("line "), std::string::npos);
  }
}

TEST(XmlErrors, CliExitsTwoAndLeavesNoOutput) {
  testing::TempDir dir;
  testing::WriteBytes(dir / "bad.mesh.xml", Bytes(Replace(kExporterXml, "</mesh>", "")));
  auto r = testing::Run({testing::MeshpressBinary(), "convert", (dir / "bad.mesh.xml").string(),
                         (dir / "out.mesh").string()});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("line "), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(dir / "out.mesh"));
  EXPECT_EQ(std::distance(fs::directory_iterator(dir.path()), fs::directory_iterator()), 1);
  // An .xml file whose root is not <mesh> is refused by its content.
  testing::WriteBytes(dir / "other.xml", Bytes("<?xml version=\"1.0\"?><skeleton/>"));
  EXPECT_EQ(
      testing::Run({testing::MeshpressBinary(), "info", (dir / "other.xml").string()}).exit_code,
      2);
}

TEST(XmlNumbers, FloatsSurviveBitForBit) {
  // Values that 6 significant digits (Ogre's writer) would change, plus -0 and subnormals.
  model::Asset a = ReadBinary(testing::ReadBytes(testing::CorpusFile("ogre", "models_cube.mesh")));
  model::VertexData& g = *a.submeshes[0].geometry;
  const float tricky[] = {0.1f,          1.0f / 3.0f, -0.0f,          1e-40f,
                          3.4028235e38f, 16777217.0f, 2.98023224e-08f};
  std::size_t k = 0;
  for (std::size_t i = 0; i + 4 <= g.buffers[0].data.size() && k < 7; i += 4 * 8, ++k)
    std::memcpy(g.buffers[0].data.data() + i, &tricky[k], 4);
  Diagnostics diag;
  Result<model::Asset> back = ox::Read(ox::Write(a, diag).value(), diag);
  ASSERT_TRUE(back.ok()) << back.status().ToString();
  EXPECT_EQ(back->submeshes[0].geometry->buffers[0].data, g.buffers[0].data);
}

}  // namespace
}  // namespace meshpress
