// SPDX-License-Identifier: GPL-3.0-or-later
// The Ogre .material script reader, writer and probe hold to ogre-material-script.md: tokens,
// quotes, comments and lexer errors (section 1), statements and blocks (2), inheritance,
// variables, imports and names (3), material, pass and texture unit attributes (5, 6), values
// (7), RTSS blocks, program references and skipped objects (8), each rule on a script written
// in its test, and WriteScript's output reads back into the same materials.
#include "formats/ogre_material/ogre_material.h"

#include <gtest/gtest.h>

#include <array>
#include <cctype>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <initializer_list>
#include <map>
#include <optional>
#include <sstream>
#include <string>
#include <string_view>
#include <vector>

#include "src/base/diagnostics.h"
#include "src/base/status.h"
#include "src/model/material.h"

namespace meshpress {
namespace {

namespace om = formats::ogre_material;
using model::Material;
using model::Pass;
using model::ScriptProperty;
using model::TextureUnit;
using Strings = std::vector<std::string>;

// The name every script of these tests is read under.
constexpr char kFile[] = "test.material";

// --- reading ---------------------------------------------------------------------------------

std::vector<std::uint8_t> Bytes(std::string_view s) {
  return std::vector<std::uint8_t>(s.begin(), s.end());
}

Result<std::vector<Material>> Read(std::string_view script, Diagnostics* diag = nullptr,
                                   const om::ScriptReadOptions& options = {}) {
  Diagnostics ignored;
  const std::vector<std::uint8_t> bytes = Bytes(script);
  return om::ReadScript(bytes, kFile, diag != nullptr ? *diag : ignored, options);
}

// The materials of `script`; a test failure (and none) when the read fails.
std::vector<Material> ReadOk(std::string_view script, Diagnostics* diag = nullptr,
                             const om::ScriptReadOptions& options = {}) {
  Result<std::vector<Material>> r = Read(script, diag, options);
  if (!r.ok()) {
    ADD_FAILURE() << r.status().ToString() << "\nscript:\n" << script;
    return {};
  }
  return std::move(r).value();
}

const Material* Find(const std::vector<Material>& materials, std::string_view name) {
  for (const Material& m : materials)
    if (m.name == name) return &m;
  return nullptr;
}

// Technique t, pass p of material `name`; nullptr when there is none.
const Pass* PassOf(const std::vector<Material>& materials, std::string_view name, std::size_t t = 0,
                   std::size_t p = 0) {
  const Material* m = Find(materials, name);
  if (m == nullptr || t >= m->techniques.size() || p >= m->techniques[t].passes.size())
    return nullptr;
  return &m->techniques[t].passes[p];
}

// Unit u of the first pass of material `name`; nullptr when there is none.
const TextureUnit* UnitOf(const std::vector<Material>& materials, std::string_view name,
                          std::size_t u = 0) {
  const Pass* p = PassOf(materials, name);
  if (p == nullptr || u >= p->units.size()) return nullptr;
  return &p->units[u];
}

// A material M with one technique and one pass whose body is `body` (it starts on line 7).
std::string InPass(std::string_view body) {
  return "material M\n{\n  technique\n  {\n    pass\n    {\n" + std::string(body) +
         "\n    }\n  }\n}\n";
}

// The same with one texture unit in the pass whose body is `body` (it starts on line 9).
std::string InUnit(std::string_view body) {
  return InPass("      texture_unit\n      {\n" + std::string(body) + "\n      }");
}

// The pass of InPass(body); a test failure (and a default pass) when there is none.
Pass ReadPass(std::string_view body, Diagnostics* diag = nullptr) {
  const std::string script = InPass(body);
  const std::vector<Material> ms = ReadOk(script, diag);
  const Pass* p = PassOf(ms, "M");
  if (p == nullptr) {
    ADD_FAILURE() << "no pass in material M of:\n" << script;
    return {};
  }
  return *p;
}

// The unit of InUnit(body); a test failure (and a default unit) when there is none.
TextureUnit ReadUnit(std::string_view body, Diagnostics* diag = nullptr) {
  const std::string script = InUnit(body);
  const std::vector<Material> ms = ReadOk(script, diag);
  const TextureUnit* u = UnitOf(ms, "M");
  if (u == nullptr) {
    ADD_FAILURE() << "no texture unit in material M of:\n" << script;
    return {};
  }
  return *u;
}

// A material with a red first pass, as a base.
constexpr char kRedBase[] = R"(material Base
{
  technique
  {
    pass
    {
      diffuse 1 0 0
    }
  }
}
)";

// --- diagnostics and errors ------------------------------------------------------------------

std::string Lower(std::string_view s) {
  std::string r(s);
  for (char& c : r) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return r;
}

bool Mentions(std::string_view text, std::string_view word) {
  return Lower(text).find(Lower(word)) != std::string::npos;
}

enum class Kind { kWarning, kNote, kEither };

// Whether `diag` holds a warning (loss), a note (no loss) or either whose message mentions
// one of `words` (case-insensitive).
bool Reported(const Diagnostics& diag, Kind kind, std::initializer_list<std::string_view> words) {
  for (const Warning& w : diag.warnings()) {
    if (kind == Kind::kWarning && !w.loss) continue;
    if (kind == Kind::kNote && w.loss) continue;
    for (std::string_view word : words)
      if (Mentions(w.message, word)) return true;
  }
  return false;
}

bool HasWarning(const Diagnostics& diag, std::string_view word) {
  return Reported(diag, Kind::kWarning, {word});
}

bool HasNote(const Diagnostics& diag, std::string_view word) {
  return Reported(diag, Kind::kNote, {word});
}

// Every diagnostic, one a line, for failure messages.
std::string Dump(const Diagnostics& diag) {
  std::string s = "diagnostics:\n";
  for (const Warning& w : diag.warnings())
    s += std::string(w.loss ? "  warning " : "  note ") + w.part + ": " + w.message + "\n";
  return s;
}

// The read failed with kInvalidInput and its status names test.material and one of `lines`
// (located "file:line:column"); with no lines, the file name is enough.
::testing::AssertionResult InvalidAt(const Result<std::vector<Material>>& r,
                                     std::initializer_list<int> lines = {}) {
  if (r.ok())
    return ::testing::AssertionFailure()
           << "the read succeeded, with " << r->size() << " materials";
  const Status& s = r.status();
  const std::string text = s.ToString();
  if (s.code() != ErrorCode::kInvalidInput)
    return ::testing::AssertionFailure()
           << "error code " << static_cast<int>(s.code()) << ", not kInvalidInput: " << text;
  if (text.find(kFile) == std::string::npos)
    return ::testing::AssertionFailure() << "the error does not name " << kFile << ": " << text;
  if (lines.size() == 0) return ::testing::AssertionSuccess();
  for (int line : lines)
    if (text.find(std::string(kFile) + ":" + std::to_string(line) + ":") != std::string::npos)
      return ::testing::AssertionSuccess();
  std::string want;
  for (int line : lines) want += " " + std::string(kFile) + ":" + std::to_string(line) + ":";
  return ::testing::AssertionFailure() << "none of" << want << " in: " << text;
}

// --- values ----------------------------------------------------------------------------------

bool Near(float a, float b) { return std::fabs(a - b) <= 1e-6f * std::fmax(1.0f, std::fabs(b)); }

::testing::AssertionResult RgbaIs(const model::MaterialColour& c, std::array<float, 4> want) {
  for (std::size_t i = 0; i < 4; ++i) {
    if (!Near(c.rgba[i], want[i]))
      return ::testing::AssertionFailure()
             << "rgba " << c.rgba[0] << " " << c.rgba[1] << " " << c.rgba[2] << " " << c.rgba[3]
             << ", want " << want[0] << " " << want[1] << " " << want[2] << " " << want[3];
  }
  return ::testing::AssertionSuccess();
}

// --- comparing two materials field by field (ScriptPlace aside) -----------------------------

std::string Show(const std::string& s) { return "\"" + s + "\""; }
std::string Show(float f) {
  std::ostringstream o;
  o.precision(9);
  o << f;
  return o.str();
}
std::string Show(bool b) { return b ? "true" : "false"; }
std::string Show(int i) { return std::to_string(i); }
std::string Show(unsigned u) { return std::to_string(u); }
std::string Show(std::uint8_t u) { return std::to_string(unsigned{u}); }
template <typename T, std::size_t N>
std::string Show(const std::array<T, N>& a);
template <typename T>
std::string Show(const std::vector<T>& v);
template <typename T>
std::string Show(const std::optional<T>& o);
std::string Show(const model::MaterialColour& c) {
  return Show(c.rgba) + (c.vertex ? " vertexcolour" : "");
}
std::string Show(const ScriptProperty& p) { return p.name + " " + Show(p.values); }
std::string Show(const model::ProgramRef& r) { return r.cls + " " + r.name + " " + Show(r.params); }
template <typename T, std::size_t N>
std::string Show(const std::array<T, N>& a) {
  std::string s = "{";
  for (std::size_t i = 0; i < N; ++i) s += (i != 0 ? " " : "") + Show(a[i]);
  return s + "}";
}
template <typename T>
std::string Show(const std::vector<T>& v) {
  std::string s = "[";
  for (std::size_t i = 0; i < v.size(); ++i) s += (i != 0 ? ", " : "") + Show(v[i]);
  return s + "]";
}
template <typename T>
std::string Show(const std::optional<T>& o) {
  return o.has_value() ? Show(*o) : std::string("nullopt");
}

template <typename T>
bool Same(const T& a, const T& b) {
  return a == b;
}
bool Same(const model::MaterialColour& a, const model::MaterialColour& b) {
  return a.rgba == b.rgba && a.vertex == b.vertex;
}
bool Same(const ScriptProperty& a, const ScriptProperty& b) {
  return a.name == b.name && a.values == b.values;  // not `at`
}
template <typename T>
bool Same(const std::vector<T>& a, const std::vector<T>& b);
bool Same(const model::ProgramRef& a, const model::ProgramRef& b) {
  return a.cls == b.cls && a.name == b.name && Same(a.params, b.params);  // not `at`
}
template <typename T>
bool Same(const std::vector<T>& a, const std::vector<T>& b) {
  if (a.size() != b.size()) return false;
  for (std::size_t i = 0; i < a.size(); ++i)
    if (!Same(a[i], b[i])) return false;
  return true;
}

// Keeps the first difference found, by field path.
class Differ {
 public:
  template <typename T>
  void Check(const std::string& path, const T& a, const T& b) {
    if (first_.empty() && !Same(a, b)) first_ = path + ": " + Show(a) + " vs " + Show(b);
  }
  const std::string& first() const { return first_; }

 private:
  std::string first_;
};

int Size(std::size_t n) { return static_cast<int>(n); }

void CompareUnit(Differ& d, const std::string& at, const TextureUnit& a, const TextureUnit& b) {
  d.Check(at + "name", a.name, b.name);
  d.Check(at + "alias", a.alias, b.alias);
  d.Check(at + "texture", a.texture, b.texture);
  d.Check(at + "texture_type", a.texture_type, b.texture_type);
  d.Check(at + "mipmaps", a.mipmaps, b.mipmaps);
  d.Check(at + "gamma", a.gamma, b.gamma);
  d.Check(at + "frames", a.frames, b.frames);
  d.Check(at + "frame_duration", a.frame_duration, b.frame_duration);
  d.Check(at + "content_type", a.content_type, b.content_type);
  d.Check(at + "tex_coord_set", a.tex_coord_set, b.tex_coord_set);
  d.Check(at + "address", a.address, b.address);
  d.Check(at + "border", a.border, b.border);
  d.Check(at + "filtering", a.filtering, b.filtering);
  d.Check(at + "max_anisotropy", a.max_anisotropy, b.max_anisotropy);
  d.Check(at + "mipmap_bias", a.mipmap_bias, b.mipmap_bias);
  d.Check(at + "sampler_ref", a.sampler_ref, b.sampler_ref);
  d.Check(at + "colour_op", a.colour_op, b.colour_op);
  d.Check(at + "alpha_op", a.alpha_op, b.alpha_op);
  d.Check(at + "env_map", a.env_map, b.env_map);
  d.Check(at + "scroll", a.scroll, b.scroll);
  d.Check(at + "scale", a.scale, b.scale);
  d.Check(at + "rotate", a.rotate, b.rotate);
  d.Check(at + "transform", a.transform, b.transform);
  d.Check(at + "animations", a.animations, b.animations);
  d.Check(at + "rtss", a.rtss, b.rtss);
  d.Check(at + "other", a.other, b.other);
  d.Check(at + "unknown", a.unknown, b.unknown);
}

void ComparePass(Differ& d, const std::string& at, const Pass& a, const Pass& b) {
  d.Check(at + "name", a.name, b.name);
  d.Check(at + "ambient", a.ambient, b.ambient);
  d.Check(at + "diffuse", a.diffuse, b.diffuse);
  d.Check(at + "specular", a.specular, b.specular);
  d.Check(at + "emissive", a.emissive, b.emissive);
  d.Check(at + "shininess", a.shininess, b.shininess);
  d.Check(at + "scene_blend", a.scene_blend, b.scene_blend);
  d.Check(at + "separate_alpha_blend", a.separate_alpha_blend, b.separate_alpha_blend);
  d.Check(at + "depth_check", a.depth_check, b.depth_check);
  d.Check(at + "depth_write", a.depth_write, b.depth_write);
  d.Check(at + "depth_func", a.depth_func, b.depth_func);
  d.Check(at + "alpha_rejection", a.alpha_rejection, b.alpha_rejection);
  d.Check(at + "alpha_rejection_value", a.alpha_rejection_value, b.alpha_rejection_value);
  d.Check(at + "alpha_to_coverage", a.alpha_to_coverage, b.alpha_to_coverage);
  d.Check(at + "cull_hardware", a.cull_hardware, b.cull_hardware);
  d.Check(at + "cull_software", a.cull_software, b.cull_software);
  d.Check(at + "lighting", a.lighting, b.lighting);
  d.Check(at + "shading", a.shading, b.shading);
  d.Check(at + "polygon_mode", a.polygon_mode, b.polygon_mode);
  d.Check(at + "programs", a.programs, b.programs);
  d.Check(at + "rtss", a.rtss, b.rtss);
  d.Check(at + "other", a.other, b.other);
  d.Check(at + "unknown", a.unknown, b.unknown);
  d.Check(at + "units.size()", Size(a.units.size()), Size(b.units.size()));
  for (std::size_t u = 0; u < a.units.size() && u < b.units.size(); ++u)
    CompareUnit(d, at + "units[" + std::to_string(u) + "].", a.units[u], b.units[u]);
}

// "" when `a` and `b` are equal in every field but their ScriptPlaces and `parents` (what
// WriteScript keeps), else the first differing field by its path and both values.
std::string MaterialDifference(const Material& a, const Material& b) {
  Differ d;
  const std::string at = "material " + Show(a.name) + " ";
  d.Check(at + "name", a.name, b.name);
  d.Check(at + "receive_shadows", a.receive_shadows, b.receive_shadows);
  d.Check(at + "transparency_casts_shadows", a.transparency_casts_shadows,
          b.transparency_casts_shadows);
  d.Check(at + "other", a.other, b.other);
  d.Check(at + "unknown", a.unknown, b.unknown);
  d.Check(at + "techniques.size()", Size(a.techniques.size()), Size(b.techniques.size()));
  for (std::size_t t = 0; t < a.techniques.size() && t < b.techniques.size(); ++t) {
    const model::Technique& ta = a.techniques[t];
    const model::Technique& tb = b.techniques[t];
    const std::string tat = at + "techniques[" + std::to_string(t) + "].";
    d.Check(tat + "name", ta.name, tb.name);
    d.Check(tat + "scheme", ta.scheme, tb.scheme);
    d.Check(tat + "lod_index", ta.lod_index, tb.lod_index);
    d.Check(tat + "other", ta.other, tb.other);
    d.Check(tat + "unknown", ta.unknown, tb.unknown);
    d.Check(tat + "passes.size()", Size(ta.passes.size()), Size(tb.passes.size()));
    for (std::size_t p = 0; p < ta.passes.size() && p < tb.passes.size(); ++p)
      ComparePass(d, tat + "passes[" + std::to_string(p) + "].", ta.passes[p], tb.passes[p]);
  }
  return d.first();
}

// ReadScript(WriteScript(materials)) equals `materials`, field by field.
void ExpectRoundTrip(const std::vector<Material>& materials) {
  ASSERT_FALSE(materials.empty());
  const Result<std::string> text = om::WriteScript(materials);
  ASSERT_TRUE(text.ok()) << text.status().ToString();
  Diagnostics diag;
  const Result<std::vector<Material>> back = Read(*text, &diag);
  ASSERT_TRUE(back.ok()) << back.status().ToString() << "\nwritten:\n" << *text;
  ASSERT_EQ(back->size(), materials.size()) << "written:\n" << *text;
  for (std::size_t i = 0; i < materials.size(); ++i)
    EXPECT_EQ(MaterialDifference(materials[i], (*back)[i]), "") << "written:\n" << *text;
}

// Serves in-memory scripts to `import` by name and counts what was opened.
struct Files {
  std::map<std::string, std::string> scripts;
  std::map<std::string, int> opened;

  om::ScriptReadOptions Options() {
    om::ScriptReadOptions o;
    o.open = [this](const std::string& name) -> Result<std::vector<std::uint8_t>> {
      ++opened[name];
      const auto it = scripts.find(name);
      if (it == scripts.end()) return Status(ErrorCode::kIoError, "no file " + name);
      return Bytes(it->second);
    };
    return o;
  }
};

// === 1.1 tokens ==============================================================================

TEST(MaterialScript, ColonGluedToTheBaseNameInheritsNothing) {
  // `:Base` after a space is one WORD: a value of D, not a base. No error.
  Diagnostics diag;
  const std::vector<Material> ms =
      ReadOk(std::string(kRedBase) + "material D :Base\n{\n}\n", &diag);
  const Material* d = Find(ms, "D");
  ASSERT_NE(d, nullptr) << Dump(diag);
  EXPECT_TRUE(d->techniques.empty());
  EXPECT_TRUE(d->parents.empty());
  EXPECT_NE(Find(ms, "Base"), nullptr);
}

TEST(MaterialScript, ColonEndingTheNameOrStandingAloneInherits) {
  const std::vector<Material> ms = ReadOk(std::string(kRedBase) +
                                          "material D:Base\n{\n}\n"
                                          "material E : Base\n{\n}\n");
  for (const char* name : {"D", "E"}) {
    SCOPED_TRACE(name);
    const Material* m = Find(ms, name);
    ASSERT_NE(m, nullptr);
    EXPECT_EQ(m->parents, (Strings{"Base"}));
    const Pass* p = PassOf(ms, name);
    ASSERT_NE(p, nullptr);
    EXPECT_TRUE(RgbaIs(p->diffuse, {1, 0, 0, 1}));
  }
}

TEST(MaterialScript, LineEndsBetweenTheColonAndTheBaseAreSkipped) {
  const std::vector<Material> ms = ReadOk(std::string(kRedBase) + "material D :\nBase\n{\n}\n");
  const Pass* p = PassOf(ms, "D");
  ASSERT_NE(p, nullptr);
  EXPECT_TRUE(RgbaIs(p->diffuse, {1, 0, 0, 1}));
}

TEST(MaterialScript, DoubleSlashGluedToANumberIsNotAComment) {
  // `1//note` is one WORD read as 1 (prefix rule); the 0.5 after it is the alpha.
  const Pass p = ReadPass("diffuse 0.2 0.4 1//note 0.5");
  EXPECT_TRUE(RgbaIs(p.diffuse, {0.2f, 0.4f, 1, 0.5f}));
}

TEST(MaterialScript, DoubleSlashInsideATextureNameIsPartOfIt) {
  EXPECT_EQ(ReadUnit("texture foo//bar.png").texture, "foo//bar.png");
}

TEST(MaterialScript, UnquotedDrivePathKeepsOnlyTheDriveLetter) {
  EXPECT_EQ(ReadUnit(R"(texture C:\t\w.png)").texture, "C");
}

TEST(MaterialScript, QuotedDrivePathIsKeptWhole) {
  EXPECT_EQ(ReadUnit(R"(texture "C:\t\w.png")").texture, R"(C:\t\w.png)");
}

TEST(MaterialScript, BraceGluedToAKeywordOpensTheBlock) {
  const std::vector<Material> ms = ReadOk(R"(material M{
  technique{
    pass{
      diffuse 0 0 1
    }
  }
}
)");
  const Pass* p = PassOf(ms, "M");
  ASSERT_NE(p, nullptr);
  EXPECT_TRUE(RgbaIs(p->diffuse, {0, 0, 1, 1}));
}

TEST(MaterialScript, LineEndsAreLfCrOrCrLf) {
  for (const char* eol : {"\n", "\r", "\r\n"}) {
    SCOPED_TRACE(Show(std::string(eol) == "\n" ? "LF" : std::string(eol) == "\r" ? "CR" : "CRLF"));
    std::string script;
    for (const char* line :
         {"material M", "{", "  technique", "  {", "    pass", "    {", "      diffuse 0 0 1",
          "      ambient 0.5 0.5 0.5", "    }", "  }", "}"})
      script += std::string(line) + eol;
    const std::vector<Material> ms = ReadOk(script);
    const Pass* p = PassOf(ms, "M");
    ASSERT_NE(p, nullptr);
    EXPECT_TRUE(RgbaIs(p->diffuse, {0, 0, 1, 1}));
    EXPECT_TRUE(RgbaIs(p->ambient, {0.5f, 0.5f, 0.5f, 1}));
  }
}

TEST(MaterialScript, TabSeparatesTokens) {
  const Pass p = ReadPass("diffuse\t0\t0\t1");
  EXPECT_TRUE(RgbaIs(p.diffuse, {0, 0, 1, 1}));
}

// === 1.2 quoted strings ======================================================================

TEST(MaterialScript, QuotesPutSpacesIntoNames) {
  const std::vector<Material> ms = ReadOk(R"(material "Base Mat"
{
  technique
  {
    pass
    {
      diffuse 0 1 0
      texture_unit
      {
        texture "my file.png"
      }
    }
  }
}
material "1 - Default" : "Base Mat"
{
}
)");
  const TextureUnit* u = UnitOf(ms, "Base Mat");
  ASSERT_NE(u, nullptr);
  EXPECT_EQ(u->texture, "my file.png");
  const Material* m = Find(ms, "1 - Default");
  ASSERT_NE(m, nullptr);
  EXPECT_EQ(m->parents, (Strings{"Base Mat"}));
  const Pass* p = PassOf(ms, "1 - Default");
  ASSERT_NE(p, nullptr) << "quoted base name";
  EXPECT_TRUE(RgbaIs(p->diffuse, {0, 1, 0, 1}));
}

TEST(MaterialScript, BackslashQuoteInAQuoteIsAQuote) {
  const std::vector<Material> ms = ReadOk(R"(material "say \"hi\""
{
}
)");
  ASSERT_EQ(ms.size(), 1u);
  EXPECT_EQ(ms[0].name, R"(say "hi")");
}

TEST(MaterialScript, OtherBackslashesInAQuoteAreKept) {
  // `\t` and `\n` stay backslash-t and backslash-n.
  EXPECT_EQ(ReadUnit(R"(texture "dir\textures\new.png")").texture, R"(dir\textures\new.png)");
}

TEST(MaterialScript, QuoteMaySpanLines) {
  EXPECT_EQ(ReadUnit("texture \"two\nlines.png\"").texture, "two\nlines.png");
}

TEST(MaterialScript, BracesColonsAndDollarsInQuotesAreText) {
  Diagnostics diag;
  const std::vector<Material> ms = ReadOk(R"(material "A:B {x} $y"
{
  technique
  {
    pass
    {
      texture_unit
      {
        texture "$notavariable.png"
      }
    }
  }
}
material N
{
}
)",
                                          &diag);
  EXPECT_NE(Find(ms, "N"), nullptr) << "the braces in the quote do not count";
  const TextureUnit* u = UnitOf(ms, "A:B {x} $y");
  ASSERT_NE(u, nullptr);
  EXPECT_EQ(u->texture, "$notavariable.png");
  EXPECT_FALSE(Reported(diag, Kind::kEither, {"notavariable"})) << Dump(diag);
}

// === 1.3 comments ============================================================================

TEST(MaterialScript, LineCommentRunsToTheLineEnd) {
  const Pass p = ReadPass(
      "diffuse 0 0 1 // 1 0 0\n"
      "// ambient 0 0 0\n"
      "emissive 0.5 0.5 0.5 //the line end still ends the property\n"
      "specular 1 1 1 8");
  EXPECT_TRUE(RgbaIs(p.diffuse, {0, 0, 1, 1}));
  EXPECT_TRUE(RgbaIs(p.ambient, {1, 1, 1, 1}));
  EXPECT_TRUE(RgbaIs(p.emissive, {0.5f, 0.5f, 0.5f, 1}));
  EXPECT_TRUE(RgbaIs(p.specular, {1, 1, 1, 1}));
  EXPECT_FLOAT_EQ(p.shininess, 8);
}

TEST(MaterialScript, BlockCommentIsSkipped) {
  const Pass p = ReadPass("diffuse 0 /* 1 1 */ 0 1");
  EXPECT_TRUE(RgbaIs(p.diffuse, {0, 0, 1, 1}));
}

TEST(MaterialScript, SlashStarSlashIsACompleteComment) {
  const Pass p = ReadPass("diffuse 0.5 /*/ 0.25 0.25\nambient 0 0 0");
  EXPECT_TRUE(RgbaIs(p.diffuse, {0.5f, 0.25f, 0.25f, 1}));
  EXPECT_TRUE(RgbaIs(p.ambient, {0, 0, 0, 1}));
}

TEST(MaterialScript, BlockCommentAcrossLinesJoinsThemIntoOneProperty) {
  // One property `diffuse 0.5 0.5 0.5 ambient 0 0 0`: too many values, both colours default.
  Diagnostics diag;
  const Pass p = ReadPass("diffuse 0.5 0.5 0.5 /* x\n*/ ambient 0 0 0", &diag);
  EXPECT_TRUE(RgbaIs(p.diffuse, {1, 1, 1, 1}));
  EXPECT_TRUE(RgbaIs(p.ambient, {1, 1, 1, 1}));
  EXPECT_TRUE(HasWarning(diag, "diffuse")) << Dump(diag);
}

TEST(MaterialScript, HashIsAnOrdinaryCharacter) {
  const std::vector<Material> ms = ReadOk(R"(material Material#8
{
  technique
  {
    pass
    {
      texture_unit
      {
        texture tex#1.png
      }
    }
  }
}
material "Material #9"
{
}
)");
  const TextureUnit* u = UnitOf(ms, "Material#8");
  ASSERT_NE(u, nullptr);
  EXPECT_EQ(u->texture, "tex#1.png");
  EXPECT_NE(Find(ms, "Material #9"), nullptr);
}

// === 1.4 lexer errors ========================================================================

TEST(MaterialScript, UnmatchedCloseBraceIsAnErrorAtItsLine) {
  EXPECT_TRUE(InvalidAt(Read(R"(material M
{
}
}
material N
{
}
)"),
                        {4}));
}

TEST(MaterialScript, UnterminatedQuoteIsAnErrorAtTheQuotesLine) {
  EXPECT_TRUE(InvalidAt(Read(R"(material M
{
}
material "N
{
}
)"),
                        {4}));
}

TEST(MaterialScript, BackslashBeforeTheClosingQuoteLeavesTheQuoteOpen) {
  // `"C:\dir\"` never closes: no later quote in the file.
  EXPECT_TRUE(InvalidAt(Read(InUnit(R"(texture "C:\dir\")")), {9}));
}

TEST(MaterialScript, UnterminatedBlockCommentIsAnError) {
  // Located where it opens (line 3) or where the file ends (line 5).
  EXPECT_TRUE(InvalidAt(Read("material M\n{\n  /* never closed\n}\nmaterial N\n"), {3, 5}));
}

TEST(MaterialScript, EndOfFileInsideAnObjectIsAnError) {
  // Which line is named is not fixed by the spec: the header (1), the unclosed brace (2) or
  // the end of the file (8) are all accepted.
  EXPECT_TRUE(
      InvalidAt(Read("material M\n{\n  technique\n  {\n    pass\n    {\n    }\n  }"), {1, 2, 8}));
}

// === 2 parsing ===============================================================================

TEST(MaterialScript, OneLineBlockHoldsAProperty) {
  const std::vector<Material> ms = ReadOk(InPass("texture_unit { texture a.png }"));
  const TextureUnit* u = UnitOf(ms, "M");
  ASSERT_NE(u, nullptr);
  EXPECT_EQ(u->texture, "a.png");
}

TEST(MaterialScript, OnlyOnePropertyFitsBeforeAClosingBraceOnItsLine) {
  // One property `texture a.png colour_op add`: colour_op and add are invalid texture options.
  Diagnostics diag;
  const std::vector<Material> ms =
      ReadOk(InPass("texture_unit { texture a.png colour_op add }"), &diag);
  const TextureUnit* u = UnitOf(ms, "M");
  ASSERT_NE(u, nullptr);
  EXPECT_EQ(u->texture, "a.png");
  EXPECT_EQ(u->colour_op, (Strings{"modulate", "src_texture", "src_current"}));
  EXPECT_TRUE(HasWarning(diag, "texture")) << Dump(diag);
}

TEST(MaterialScript, WholeMaterialOnOneLine) {
  const std::vector<Material> ms =
      ReadOk("material M { technique { pass { diffuse 0 1 0 } } }\nmaterial N { }\n");
  const Pass* p = PassOf(ms, "M");
  ASSERT_NE(p, nullptr);
  EXPECT_TRUE(RgbaIs(p->diffuse, {0, 1, 0, 1}));
  EXPECT_NE(Find(ms, "N"), nullptr);
}

TEST(MaterialScript, BraceMayOpenOnALaterLine) {
  const std::vector<Material> ms = ReadOk(R"(material M

// the material's block
{
  technique
  /* the technique's block */
  {
    pass


    {
      diffuse 0 1 0
    }
  }
}
)");
  const Pass* p = PassOf(ms, "M");
  ASSERT_NE(p, nullptr);
  EXPECT_TRUE(RgbaIs(p->diffuse, {0, 1, 0, 1}));
}

TEST(MaterialScript, SingleWordStatementIsIgnoredAndReported) {
  Diagnostics diag;
  const Pass p = ReadPass("lighting\ndiffuse 0 1 0", &diag);
  EXPECT_TRUE(p.lighting);
  EXPECT_TRUE(RgbaIs(p.diffuse, {0, 1, 0, 1}));
  EXPECT_TRUE(Reported(diag, Kind::kEither, {"lighting"})) << Dump(diag);
}

TEST(MaterialScript, StatementStartingWithAQuoteIsIgnored) {
  // The QUOTE is skipped; what follows it does not make a texture.
  const TextureUnit u = ReadUnit("\"texture\" a.png");
  EXPECT_EQ(u.texture, "");
}

TEST(MaterialScript, UnknownPropertyIsKeptWithANote) {
  Diagnostics diag;
  const std::vector<Material> ms = ReadOk(R"(material M
{
  wibble on
  technique
  {
    wubble x
    pass
    {
      frobnicate 1 "two words"
      texture_unit
      {
        wobble 3
      }
    }
  }
}
)",
                                          &diag);
  const Material* m = Find(ms, "M");
  ASSERT_NE(m, nullptr);
  ASSERT_EQ(m->unknown.size(), 1u);
  EXPECT_EQ(m->unknown[0].name, "wibble");
  EXPECT_EQ(m->unknown[0].values, (Strings{"on"}));
  ASSERT_EQ(m->techniques.size(), 1u);
  ASSERT_EQ(m->techniques[0].unknown.size(), 1u);
  EXPECT_EQ(m->techniques[0].unknown[0].name, "wubble");
  const Pass* p = PassOf(ms, "M");
  ASSERT_NE(p, nullptr);
  ASSERT_EQ(p->unknown.size(), 1u);
  EXPECT_EQ(p->unknown[0].name, "frobnicate");
  EXPECT_EQ(p->unknown[0].values, (Strings{"1", "two words"}));
  EXPECT_EQ(p->unknown[0].at.file, kFile);
  EXPECT_EQ(p->unknown[0].at.line, 9);
  ASSERT_EQ(p->units.size(), 1u);
  ASSERT_EQ(p->units[0].unknown.size(), 1u);
  EXPECT_EQ(p->units[0].unknown[0].name, "wobble");
  EXPECT_EQ(p->units[0].unknown[0].values, (Strings{"3"}));
  EXPECT_EQ(p->units[0].unknown[0].at.line, 12);
  for (const char* name : {"wibble", "wubble", "frobnicate", "wobble"})
    EXPECT_TRUE(HasNote(diag, name)) << name << "\n" << Dump(diag);
  EXPECT_FALSE(diag.HasLoss()) << "kept, so nothing is lost\n" << Dump(diag);
}

TEST(MaterialScript, UnknownPropertyNotesAreOnePerNameWithACount) {
  Diagnostics diag;
  const Pass p = ReadPass("frobnicate 1\nfrobnicate 2", &diag);
  EXPECT_EQ(p.unknown.size(), 2u);
  int notes = 0;
  for (const Warning& w : diag.warnings())
    if (!w.loss && Mentions(w.message, "frobnicate")) {
      ++notes;
      EXPECT_TRUE(Mentions(w.message, "2")) << "the count: " << w.message;
    }
  EXPECT_EQ(notes, 1) << Dump(diag);
}

TEST(MaterialScript, UnknownObjectIsReportedNotAnError) {
  Diagnostics diag;
  const Pass p = ReadPass(
      "frob_block\n{\n  a 1\n}\n"
      "diffuse 0 0 1",
      &diag);
  EXPECT_TRUE(RgbaIs(p.diffuse, {0, 0, 1, 1}));
  EXPECT_TRUE(HasNote(diag, "frob_block")) << Dump(diag);
}

TEST(MaterialScript, KeywordsAreCaseSensitive) {
  Diagnostics diag;
  const std::vector<Material> ms = ReadOk(InPass("Lighting off") + "Material Upper\n{\n}\n", &diag);
  const Pass* p = PassOf(ms, "M");
  ASSERT_NE(p, nullptr);
  EXPECT_TRUE(p->lighting);
  ASSERT_EQ(p->unknown.size(), 1u);
  EXPECT_EQ(p->unknown[0].name, "Lighting");
  EXPECT_EQ(p->unknown[0].values, (Strings{"off"}));
  EXPECT_TRUE(HasNote(diag, "Lighting")) << Dump(diag);
  EXPECT_EQ(Find(ms, "Upper"), nullptr) << "`Material` is not `material`";
  EXPECT_TRUE(Reported(diag, Kind::kEither, {"Upper", "'Material'"})) << Dump(diag);
}

TEST(MaterialScript, SetWithoutAValueIsAnError) {
  EXPECT_TRUE(InvalidAt(Read("material M\n{\n  set $x\n}\n"), {3}));
  EXPECT_TRUE(InvalidAt(Read("set $x\nmaterial M\n{\n}\n"), {1}));
}

TEST(MaterialScript, ImportWithoutASourceIsAnError) {
  Files files;
  EXPECT_TRUE(InvalidAt(Read("import * from\n", nullptr, files.Options()), {1}));
}

// === 3.1 inheritance =========================================================================

TEST(MaterialScript, BasePropertiesStayUnlessOverridden) {
  const std::vector<Material> ms = ReadOk(R"(material Base
{
  receive_shadows off
  technique
  {
    pass
    {
      diffuse 1 0 0
      ambient 0.5 0.5 0.5
      lighting off
    }
  }
}
material D : Base
{
  technique
  {
    pass
    {
      diffuse 0 1 0
    }
  }
}
)");
  const Material* d = Find(ms, "D");
  ASSERT_NE(d, nullptr);
  EXPECT_FALSE(d->receive_shadows);
  ASSERT_EQ(d->techniques.size(), 1u);
  ASSERT_EQ(d->techniques[0].passes.size(), 1u);
  const Pass& p = d->techniques[0].passes[0];
  EXPECT_TRUE(RgbaIs(p.diffuse, {0, 1, 0, 1}));
  EXPECT_TRUE(RgbaIs(p.ambient, {0.5f, 0.5f, 0.5f, 1}));
  EXPECT_FALSE(p.lighting);
  const Pass* b = PassOf(ms, "Base");
  ASSERT_NE(b, nullptr);
  EXPECT_TRUE(RgbaIs(b->diffuse, {1, 0, 0, 1})) << "the base is not changed";
}

TEST(MaterialScript, NamedPassIsOverriddenByName) {
  const std::vector<Material> ms = ReadOk(R"(material Base
{
  technique
  {
    pass first
    {
      diffuse 1 0 0
    }
    pass second
    {
      diffuse 0 0 1
    }
  }
}
material D : Base
{
  technique
  {
    pass second
    {
      ambient 0 0 0
    }
  }
}
)");
  const Material* d = Find(ms, "D");
  ASSERT_NE(d, nullptr);
  ASSERT_EQ(d->techniques.size(), 1u);
  const std::vector<Pass>& passes = d->techniques[0].passes;
  ASSERT_EQ(passes.size(), 2u);
  EXPECT_EQ(passes[0].name, "first");
  EXPECT_TRUE(RgbaIs(passes[0].diffuse, {1, 0, 0, 1}));
  EXPECT_TRUE(RgbaIs(passes[0].ambient, {1, 1, 1, 1}));
  EXPECT_EQ(passes[1].name, "second");
  EXPECT_TRUE(RgbaIs(passes[1].diffuse, {0, 0, 1, 1}));
  EXPECT_TRUE(RgbaIs(passes[1].ambient, {0, 0, 0, 1}));
}

TEST(MaterialScript, UnnamedDerivedPassIsAppendedAfterANamedBasePass) {
  const std::vector<Material> ms = ReadOk(R"(material Base
{
  technique
  {
    pass main
    {
      diffuse 1 0 0
    }
  }
}
material D : Base
{
  technique
  {
    pass
    {
      diffuse 0 1 0
    }
  }
}
)");
  const Material* d = Find(ms, "D");
  ASSERT_NE(d, nullptr);
  ASSERT_EQ(d->techniques.size(), 1u);
  const std::vector<Pass>& passes = d->techniques[0].passes;
  ASSERT_EQ(passes.size(), 2u);
  EXPECT_EQ(passes[0].name, "main");
  EXPECT_TRUE(RgbaIs(passes[0].diffuse, {1, 0, 0, 1}));
  EXPECT_EQ(passes[1].name, "");
  EXPECT_TRUE(RgbaIs(passes[1].diffuse, {0, 1, 0, 1}));
}

TEST(MaterialScript, UnnamedUnitsPairByOrder) {
  const std::vector<Material> ms = ReadOk(R"(material Base
{
  technique
  {
    pass
    {
      texture_unit
      {
        texture a.png
      }
      texture_unit
      {
        texture b.png
      }
    }
  }
}
material D : Base
{
  technique
  {
    pass
    {
      texture_unit
      {
        colour_op add
      }
      texture_unit
      {
        scale 2 2
      }
      texture_unit
      {
        texture c.png
      }
    }
  }
}
)");
  const Pass* p = PassOf(ms, "D");
  ASSERT_NE(p, nullptr);
  ASSERT_EQ(p->units.size(), 3u);
  EXPECT_EQ(p->units[0].texture, "a.png");
  EXPECT_EQ(p->units[0].colour_op, (Strings{"add", "src_texture", "src_current"}));
  EXPECT_EQ(p->units[1].texture, "b.png");
  EXPECT_EQ(p->units[1].scale, (std::array<float, 2>{2, 2}));
  EXPECT_EQ(p->units[2].texture, "c.png");
  EXPECT_EQ(p->units[2].colour_op, (Strings{"modulate", "src_texture", "src_current"}));
}

TEST(MaterialScript, NamedUnitOverrideKeepsTheBaseSettings) {
  const std::vector<Material> ms = ReadOk(R"(material Base
{
  technique
  {
    pass
    {
      texture_unit diffuseMap
      {
        texture a.png
        scale 2 2
        scroll 0.5 0.25
        rotate 30
      }
    }
  }
}
material D : Base
{
  technique
  {
    pass
    {
      texture_unit diffuseMap
      {
        texture d.png
      }
    }
  }
}
)");
  const Pass* p = PassOf(ms, "D");
  ASSERT_NE(p, nullptr);
  ASSERT_EQ(p->units.size(), 1u);
  const TextureUnit& u = p->units[0];
  EXPECT_EQ(u.name, "diffuseMap");
  EXPECT_EQ(u.texture, "d.png");
  EXPECT_EQ(u.scale, (std::array<float, 2>{2, 2}));
  EXPECT_EQ(u.scroll, (std::array<float, 2>{0.5f, 0.25f}));
  EXPECT_FLOAT_EQ(u.rotate, 30);
}

TEST(MaterialScript, SeveralBasesAreMergedOneAfterTheOther) {
  // A's technique is copied into D, then B's unnamed technique and pass pair with it.
  const std::vector<Material> ms = ReadOk(R"(material A
{
  technique
  {
    pass
    {
      diffuse 1 0 0
    }
  }
}
material B
{
  transparency_casts_shadows on
  technique
  {
    pass
    {
      ambient 0.25 0.25 0.25
    }
  }
}
material D : A B
{
}
)");
  const Material* d = Find(ms, "D");
  ASSERT_NE(d, nullptr);
  EXPECT_EQ(d->parents, (Strings{"A", "B"}));
  EXPECT_TRUE(d->transparency_casts_shadows);
  ASSERT_EQ(d->techniques.size(), 1u);
  ASSERT_EQ(d->techniques[0].passes.size(), 1u);
  const Pass& p = d->techniques[0].passes[0];
  EXPECT_TRUE(RgbaIs(p.diffuse, {1, 0, 0, 1}));
  EXPECT_TRUE(RgbaIs(p.ambient, {0.25f, 0.25f, 0.25f, 1}));
}

TEST(MaterialScript, BaseDefinedLaterInTheFileIsFound) {
  Diagnostics diag;
  const std::vector<Material> ms =
      ReadOk("material D : Base\n{\n}\n" + std::string(kRedBase), &diag);
  ASSERT_EQ(ms.size(), 2u);
  EXPECT_EQ(ms[0].name, "D") << "file order";
  EXPECT_EQ(ms[1].name, "Base");
  const Pass* p = PassOf(ms, "D");
  ASSERT_NE(p, nullptr) << Dump(diag);
  EXPECT_TRUE(RgbaIs(p->diffuse, {1, 0, 0, 1}));
}

TEST(MaterialScript, MissingBaseGivesAnEmptyMaterialAndAWarning) {
  Diagnostics diag;
  const std::vector<Material> ms = ReadOk("material D : Nowhere\n{\n}\n", &diag);
  const Material* d = Find(ms, "D");
  ASSERT_NE(d, nullptr);
  EXPECT_TRUE(d->techniques.empty());
  EXPECT_EQ(d->parents, (Strings{"Nowhere"}));
  EXPECT_TRUE(HasWarning(diag, "Nowhere")) << Dump(diag);
}

TEST(MaterialScript, WildcardChildNameOverridesEveryMatchingChild) {
  const std::vector<Material> ms = ReadOk(R"(material Base
{
  technique
  {
    pass red_a
    {
      diffuse 1 0 0
    }
    pass red_b
    {
      diffuse 1 0 0
    }
    pass blue
    {
      diffuse 0 0 1
    }
  }
}
material D : Base
{
  technique
  {
    pass red*
    {
      ambient 0 0 0
    }
  }
}
)");
  const Material* d = Find(ms, "D");
  ASSERT_NE(d, nullptr);
  ASSERT_EQ(d->techniques.size(), 1u);
  const std::vector<Pass>& passes = d->techniques[0].passes;
  ASSERT_EQ(passes.size(), 3u) << "the wildcard pass itself is removed";
  EXPECT_EQ(passes[0].name, "red_a");
  EXPECT_EQ(passes[1].name, "red_b");
  EXPECT_EQ(passes[2].name, "blue");
  EXPECT_TRUE(RgbaIs(passes[0].ambient, {0, 0, 0, 1}));
  EXPECT_TRUE(RgbaIs(passes[1].ambient, {0, 0, 0, 1}));
  EXPECT_TRUE(RgbaIs(passes[2].ambient, {1, 1, 1, 1}));
  EXPECT_TRUE(RgbaIs(passes[0].diffuse, {1, 0, 0, 1}));
  EXPECT_TRUE(RgbaIs(passes[2].diffuse, {0, 0, 1, 1}));
}

TEST(MaterialScript, AbstractObjectsAreOnlyTemplates) {
  const std::vector<Material> ms = ReadOk(R"(abstract pass RedPass
{
  diffuse 1 0 0
}
abstract material Template
{
  receive_shadows off
}
material M : Template
{
  technique
  {
    pass : RedPass
    {
      ambient 0 0 0
    }
  }
}
)");
  ASSERT_EQ(ms.size(), 1u);
  EXPECT_EQ(ms[0].name, "M");
  EXPECT_FALSE(ms[0].receive_shadows);
  const Pass* p = PassOf(ms, "M");
  ASSERT_NE(p, nullptr);
  EXPECT_TRUE(RgbaIs(p->diffuse, {1, 0, 0, 1}));
  EXPECT_TRUE(RgbaIs(p->ambient, {0, 0, 0, 1}));
}

// === 3.2 variables ===========================================================================

TEST(MaterialScript, VariableValueIsRetokenized) {
  const std::vector<Material> ms = ReadOk(R"(material M
{
  set $c "1 0 0 0.5"
  technique
  {
    pass
    {
      diffuse $c
    }
  }
}
)");
  const Pass* p = PassOf(ms, "M");
  ASSERT_NE(p, nullptr);
  EXPECT_TRUE(RgbaIs(p->diffuse, {1, 0, 0, 0.5f}));
}

TEST(MaterialScript, InnermostVariableDefinitionWins) {
  const std::vector<Material> ms = ReadOk(R"(set $c "1 0 0"
material M
{
  set $c "0 1 0"
  technique
  {
    pass
    {
      set $c "0 0 1"
      diffuse $c
    }
    pass
    {
      diffuse $c
    }
  }
}
material N
{
  technique
  {
    pass
    {
      diffuse $c
    }
  }
}
)");
  const Pass* inner = PassOf(ms, "M", 0, 0);
  const Pass* material = PassOf(ms, "M", 0, 1);
  const Pass* file = PassOf(ms, "N");
  ASSERT_NE(inner, nullptr);
  ASSERT_NE(material, nullptr);
  ASSERT_NE(file, nullptr);
  EXPECT_TRUE(RgbaIs(inner->diffuse, {0, 0, 1, 1}));
  EXPECT_TRUE(RgbaIs(material->diffuse, {0, 1, 0, 1}));
  EXPECT_TRUE(RgbaIs(file->diffuse, {1, 0, 0, 1}));
}

TEST(MaterialScript, UndefinedVariableIsDroppedWithAWarning) {
  Diagnostics diag;
  const std::vector<Material> ms = ReadOk(InUnit("texture $nothere"), &diag);
  const TextureUnit* u = UnitOf(ms, "M");
  ASSERT_NE(u, nullptr) << "the unit is still created";
  EXPECT_EQ(u->texture, "");
  EXPECT_TRUE(HasWarning(diag, "nothere")) << Dump(diag);
}

TEST(MaterialScript, VariablesAreInheritedFromABase) {
  Diagnostics diag;
  const std::vector<Material> ms = ReadOk(R"(abstract material Template
{
  set $tex white.png
  technique
  {
    pass
    {
      texture_unit Albedo
      {
        texture $tex
      }
    }
  }
}
material Own : Template
{
  set $tex own.png
}
material Inherited : Template
{
}
)",
                                          &diag);
  ASSERT_EQ(ms.size(), 2u);
  const TextureUnit* own = UnitOf(ms, "Own");
  const TextureUnit* inherited = UnitOf(ms, "Inherited");
  ASSERT_NE(own, nullptr);
  ASSERT_NE(inherited, nullptr);
  EXPECT_EQ(own->name, "Albedo");
  EXPECT_EQ(own->texture, "own.png") << "the base's definition never overrides D's";
  EXPECT_EQ(inherited->texture, "white.png");
  EXPECT_FALSE(diag.HasLoss()) << Dump(diag);
}

TEST(MaterialScript, VariablesInAbstractObjectsAreNotExpandedThere) {
  Diagnostics diag;
  const std::vector<Material> ms = ReadOk(R"(abstract material Unused
{
  technique
  {
    pass
    {
      texture_unit
      {
        texture $undefinedvar
      }
    }
  }
}
material M
{
}
)",
                                          &diag);
  EXPECT_EQ(ms.size(), 1u);
  EXPECT_FALSE(Reported(diag, Kind::kEither, {"undefinedvar"})) << Dump(diag);
}

TEST(MaterialScript, SetTextureAliasReplacesTheTexturesOfThatAlias) {
  const std::vector<Material> ms = ReadOk(R"(material Base
{
  technique
  {
    pass
    {
      texture_unit
      {
        texture_alias DiffuseMap
        texture base.png
      }
      texture_unit DetailMap
      {
        texture detail.png
      }
      texture_unit
      {
        texture other.png
      }
    }
  }
}
material Derived : Base
{
  set_texture_alias DiffuseMap d.png
  set_texture_alias DetailMap dd.png
}
)");
  const Pass* d = PassOf(ms, "Derived");
  ASSERT_NE(d, nullptr);
  ASSERT_EQ(d->units.size(), 3u);
  EXPECT_EQ(d->units[0].alias, "DiffuseMap");
  EXPECT_EQ(d->units[0].texture, "d.png");
  EXPECT_EQ(d->units[1].texture, "dd.png") << "a unit's name counts as its alias";
  EXPECT_EQ(d->units[2].texture, "other.png");
  const Pass* b = PassOf(ms, "Base");
  ASSERT_NE(b, nullptr);
  ASSERT_EQ(b->units.size(), 3u);
  EXPECT_EQ(b->units[0].texture, "base.png");
  EXPECT_EQ(b->units[1].texture, "detail.png");
}

// === 3.3 imports =============================================================================

TEST(MaterialScript, ImportStarMakesObjectsAvailableButCreatesNone) {
  Files files;
  files.scripts["b.material"] = std::string(R"(material Shared
{
  technique
  {
    pass
    {
      diffuse 1 0 0
    }
  }
}
material Other
{
}
)");
  const std::vector<Material> ms = ReadOk(R"(import * from "b.material"
material A : Shared
{
}
)",
                                          nullptr, files.Options());
  ASSERT_EQ(ms.size(), 1u) << "imported objects are not translated";
  EXPECT_EQ(ms[0].name, "A");
  const Pass* p = PassOf(ms, "A");
  ASSERT_NE(p, nullptr);
  EXPECT_TRUE(RgbaIs(p->diffuse, {1, 0, 0, 1}));
  EXPECT_EQ(files.opened["b.material"], 1);
}

TEST(MaterialScript, ImportByNameMakesOnlyThatObjectAvailable) {
  Files files;
  files.scripts["b.material"] =
      std::string(kRedBase) + "material Other\n{\n  receive_shadows off\n}\n";
  Diagnostics diag;
  const std::vector<Material> ms = ReadOk(R"(import Base from b.material
material A : Base
{
}
material C : Other
{
}
)",
                                          &diag, files.Options());
  ASSERT_EQ(ms.size(), 2u);
  const Pass* p = PassOf(ms, "A");
  ASSERT_NE(p, nullptr);
  EXPECT_TRUE(RgbaIs(p->diffuse, {1, 0, 0, 1}));
  const Material* c = Find(ms, "C");
  ASSERT_NE(c, nullptr);
  EXPECT_TRUE(c->receive_shadows) << "Other was not imported";
  EXPECT_TRUE(HasWarning(diag, "Other")) << Dump(diag);
}

TEST(MaterialScript, ImportedScriptIsOpenedOncePerScript) {
  Files files;
  files.scripts["b.material"] =
      std::string(kRedBase) + "material Other\n{\n  receive_shadows off\n}\n";
  const std::vector<Material> ms = ReadOk(R"(import Base from b.material
import Other from b.material
material A : Base Other
{
}
)",
                                          nullptr, files.Options());
  const Material* a = Find(ms, "A");
  ASSERT_NE(a, nullptr);
  EXPECT_FALSE(a->receive_shadows);
  EXPECT_NE(PassOf(ms, "A"), nullptr);
  EXPECT_EQ(files.opened["b.material"], 1);
}

TEST(MaterialScript, ImportedScriptsResolveTheirOwnImportsAndInheritance) {
  Files files;
  files.scripts["b.material"] = R"(import * from c.material
material Mid : Leaf
{
  receive_shadows off
}
)";
  files.scripts["c.material"] = R"(material Leaf
{
  technique
  {
    pass
    {
      diffuse 0 1 0
    }
  }
}
)";
  const std::vector<Material> ms = ReadOk(R"(import Mid from b.material
material Top : Mid
{
}
)",
                                          nullptr, files.Options());
  ASSERT_EQ(ms.size(), 1u);
  EXPECT_FALSE(ms[0].receive_shadows);
  const Pass* p = PassOf(ms, "Top");
  ASSERT_NE(p, nullptr);
  EXPECT_TRUE(RgbaIs(p->diffuse, {0, 1, 0, 1}));
}

TEST(MaterialScript, DiamondImportIsNotACycle) {
  Files files;
  files.scripts["b.material"] = "import * from d.material\nmaterial B : D\n{\n}\n";
  files.scripts["c.material"] = "import * from d.material\nmaterial C : D\n{\n}\n";
  files.scripts["d.material"] =
      "material D\n{\n  technique\n  {\n    pass\n    {\n"
      "      diffuse 0 0 1\n    }\n  }\n}\n";
  const std::vector<Material> ms = ReadOk(R"(import * from b.material
import * from c.material
material X : B
{
}
material Y : C
{
}
)",
                                          nullptr, files.Options());
  ASSERT_EQ(ms.size(), 2u);
  for (const char* name : {"X", "Y"}) {
    SCOPED_TRACE(name);
    const Pass* p = PassOf(ms, name);
    ASSERT_NE(p, nullptr);
    EXPECT_TRUE(RgbaIs(p->diffuse, {0, 0, 1, 1}));
  }
}

TEST(MaterialScript, ImportCycleIsAnError) {
  Files files;
  files.scripts["b.material"] = "import * from c.material\nmaterial B\n{\n}\n";
  files.scripts["c.material"] = "import * from b.material\nmaterial C\n{\n}\n";
  const Result<std::vector<Material>> r =
      Read("import * from b.material\nmaterial A : B\n{\n}\n", nullptr, files.Options());
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.status().code(), ErrorCode::kInvalidInput) << r.status().ToString();
}

TEST(MaterialScript, ImportOfTheImportingScriptIsAnError) {
  // a imports b, b imports a.
  Files files;
  files.scripts[kFile] = "import * from b.material\nmaterial A\n{\n}\n";
  files.scripts["b.material"] = std::string("import * from ") + kFile + "\nmaterial B\n{\n}\n";
  const Result<std::vector<Material>> r = Read(files.scripts[kFile], nullptr, files.Options());
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.status().code(), ErrorCode::kInvalidInput) << r.status().ToString();
}

TEST(MaterialScript, ImportsNestedDeeperThanTheLimitAreAnError) {
  Files files;
  for (int i = 1; i <= 5; ++i)
    files.scripts["f" + std::to_string(i) + ".material"] =
        (i < 5 ? "import * from f" + std::to_string(i + 1) + ".material\n" : std::string()) +
        "material L" + std::to_string(i) + "\n{\n}\n";
  const std::string script = "import * from f1.material\nmaterial A\n{\n}\n";
  EXPECT_TRUE(Read(script, nullptr, files.Options()).ok()) << "5 deep, limit 16";
  om::ScriptReadOptions shallow = files.Options();
  shallow.max_import_depth = 2;
  const Result<std::vector<Material>> r = Read(script, nullptr, shallow);
  ASSERT_FALSE(r.ok()) << "5 deep, limit 2";
  EXPECT_EQ(r.status().code(), ErrorCode::kInvalidInput) << r.status().ToString();
}

TEST(MaterialScript, ImportThatCannotBeOpenedIsAWarning) {
  // Ogre logs it and goes on without the script's objects: what derives from them is empty.
  Files files;
  Diagnostics diag;
  const std::vector<Material> ms =
      ReadOk("import * from \"missing.material\"\nmaterial M : FromMissing\n{\n}\n", &diag,
             files.Options());
  const Material* m = Find(ms, "M");
  ASSERT_NE(m, nullptr);
  EXPECT_TRUE(m->techniques.empty());
  EXPECT_TRUE(HasWarning(diag, "missing.material")) << Dump(diag);
  EXPECT_EQ(files.opened["missing.material"], 1);
}

TEST(MaterialScript, ImportWithoutAnOpenCallbackIsNeverSilent) {
  // The header calls it an error (ScriptReadOptions::open) and a script that cannot be opened
  // (ReadScript: a warning); either is accepted, silence is not.
  Diagnostics diag;
  const Result<std::vector<Material>> r =
      Read("import * from b.material\nmaterial M\n{\n}\n", &diag);
  if (r.ok())
    EXPECT_TRUE(HasWarning(diag, "b.material")) << Dump(diag);
  else
    EXPECT_TRUE(InvalidAt(r, {1}));
}

TEST(MaterialScript, ImportOfAMissingObjectIsAWarning) {
  Files files;
  files.scripts["b.material"] = kRedBase;
  Diagnostics diag;
  const std::vector<Material> ms =
      ReadOk("import Nope from b.material\nmaterial M\n{\n}\n", &diag, files.Options());
  EXPECT_EQ(ms.size(), 1u);
  EXPECT_TRUE(HasWarning(diag, "Nope")) << Dump(diag);
}

// === 3.4 names ===============================================================================

TEST(MaterialScript, DuplicateMaterialNameIsAnError) {
  EXPECT_TRUE(InvalidAt(Read(R"(material M
{
}
material M
{
  receive_shadows off
}
)"),
                        {4}));
}

TEST(MaterialScript, MaterialNamesAreCaseSensitive) {
  const std::vector<Material> ms =
      ReadOk("material Examples/Robot\n{\n}\nmaterial examples/robot\n{\n}\n");
  EXPECT_EQ(ms.size(), 2u);
  EXPECT_NE(Find(ms, "Examples/Robot"), nullptr);
  EXPECT_NE(Find(ms, "examples/robot"), nullptr);
}

TEST(MaterialScript, MaterialWithoutANameIsAnError) {
  EXPECT_TRUE(InvalidAt(Read("material {\n}\n"), {1}));
}

// === 5 material and technique ================================================================

TEST(MaterialScript, MaterialAndTechniqueProperties) {
  const std::vector<Material> ms = ReadOk(R"(material M
{
  receive_shadows off
  transparency_casts_shadows on
  technique
  {
  }
  technique hi
  {
    scheme Alt
    lod_index 2
    pass lit
    {
    }
  }
}
)");
  const Material* m = Find(ms, "M");
  ASSERT_NE(m, nullptr);
  EXPECT_FALSE(m->receive_shadows);
  EXPECT_TRUE(m->transparency_casts_shadows);
  ASSERT_EQ(m->techniques.size(), 2u);
  EXPECT_EQ(m->techniques[0].name, "");
  EXPECT_EQ(m->techniques[0].scheme, "Default");
  EXPECT_EQ(m->techniques[0].lod_index, 0u);
  EXPECT_TRUE(m->techniques[0].passes.empty()) << "an empty technique is kept";
  EXPECT_EQ(m->techniques[1].name, "hi");
  EXPECT_EQ(m->techniques[1].scheme, "Alt");
  EXPECT_EQ(m->techniques[1].lod_index, 2u);
  ASSERT_EQ(m->techniques[1].passes.size(), 1u);
  EXPECT_EQ(m->techniques[1].passes[0].name, "lit");
}

TEST(MaterialScript, PlacesNameTheFileLineAndColumn) {
  const std::vector<Material> ms = ReadOk(R"(// line 1
// line 2
material Placed
{
  technique
  {
    pass
    {
      texture_unit
      {
        frobnicate 1
      }
    }
  }
}
)");
  const Material* m = Find(ms, "Placed");
  ASSERT_NE(m, nullptr);
  EXPECT_EQ(m->at.file, kFile);
  EXPECT_EQ(m->at.line, 3);
  EXPECT_EQ(m->at.column, 1);
  ASSERT_EQ(m->techniques.size(), 1u);
  EXPECT_EQ(m->techniques[0].at.file, kFile);
  EXPECT_EQ(m->techniques[0].at.line, 5);
  const Pass* p = PassOf(ms, "Placed");
  ASSERT_NE(p, nullptr);
  EXPECT_EQ(p->at.line, 7);
  ASSERT_EQ(p->units.size(), 1u);
  EXPECT_EQ(p->units[0].at.line, 9);
  ASSERT_EQ(p->units[0].unknown.size(), 1u);
  EXPECT_EQ(p->units[0].unknown[0].at.file, kFile);
  EXPECT_EQ(p->units[0].unknown[0].at.line, 11);
}

// === 6.1 pass ================================================================================

TEST(MaterialScript, PassDefaults) {
  const Pass p = ReadPass("");
  EXPECT_TRUE(RgbaIs(p.ambient, {1, 1, 1, 1}));
  EXPECT_TRUE(RgbaIs(p.diffuse, {1, 1, 1, 1}));
  EXPECT_TRUE(RgbaIs(p.specular, {0, 0, 0, 1}));
  EXPECT_TRUE(RgbaIs(p.emissive, {0, 0, 0, 1}));
  EXPECT_FALSE(p.diffuse.vertex);
  EXPECT_FLOAT_EQ(p.shininess, 0);
  EXPECT_EQ(p.scene_blend, (std::array<std::string, 2>{"one", "zero"}));
  EXPECT_FALSE(p.separate_alpha_blend.has_value());
  EXPECT_TRUE(p.depth_check);
  EXPECT_TRUE(p.depth_write);
  EXPECT_EQ(p.depth_func, "less_equal");
  EXPECT_EQ(p.alpha_rejection, "always_pass");
  EXPECT_EQ(int{p.alpha_rejection_value}, 0);
  EXPECT_EQ(p.cull_hardware, "clockwise");
  EXPECT_EQ(p.cull_software, "back");
  EXPECT_TRUE(p.lighting);
  EXPECT_EQ(p.shading, "gouraud");
  EXPECT_EQ(p.polygon_mode, "solid");
  EXPECT_TRUE(p.units.empty());
}

TEST(MaterialScript, SpecularFiveValuesAreRgbaAndShininess) {
  const Pass p = ReadPass("specular 0.64 0.64 0.64 32 0");
  EXPECT_TRUE(RgbaIs(p.specular, {0.64f, 0.64f, 0.64f, 32}));
  EXPECT_FLOAT_EQ(p.shininess, 0);
}

TEST(MaterialScript, SpecularFourValuesAreRgbAndShininess) {
  const Pass p = ReadPass("specular 0.5 0.25 0.125 20");
  EXPECT_TRUE(RgbaIs(p.specular, {0.5f, 0.25f, 0.125f, 1}));
  EXPECT_FLOAT_EQ(p.shininess, 20);
}

TEST(MaterialScript, SpecularWithThreeNumbersIsInvalid) {
  Diagnostics diag;
  const Pass p = ReadPass("specular 0.5 0.5 0.5", &diag);
  EXPECT_TRUE(RgbaIs(p.specular, {0, 0, 0, 1}));
  EXPECT_FLOAT_EQ(p.shininess, 0);
  EXPECT_TRUE(HasWarning(diag, "specular")) << Dump(diag);
}

TEST(MaterialScript, SpecularVertexcolourTakesAShininess) {
  const Pass p = ReadPass("specular vertexcolour 10");
  EXPECT_TRUE(p.specular.vertex);
  EXPECT_FLOAT_EQ(p.shininess, 10);
}

TEST(MaterialScript, SceneBlendNamesExpandToFactors) {
  const struct {
    const char* form;
    std::array<std::string, 2> factors;
  } cases[] = {
      {"alpha_blend", {"src_alpha", "one_minus_src_alpha"}},
      {"add", {"one", "one"}},
      {"modulate", {"dest_colour", "zero"}},
      {"colour_blend", {"src_colour", "one_minus_src_colour"}},
      {"one_minus_dest_alpha dest_alpha", {"one_minus_dest_alpha", "dest_alpha"}},
      {"src_alpha one", {"src_alpha", "one"}},
  };
  for (const auto& c : cases) {
    SCOPED_TRACE(c.form);
    EXPECT_EQ(ReadPass(std::string("scene_blend ") + c.form).scene_blend, c.factors);
  }
}

TEST(MaterialScript, SceneBlendWithAnUnknownNameIsInvalid) {
  Diagnostics diag;
  const Pass p = ReadPass("scene_blend transparent", &diag);
  EXPECT_EQ(p.scene_blend, (std::array<std::string, 2>{"one", "zero"}));
  EXPECT_TRUE(diag.HasLoss()) << Dump(diag);
}

TEST(MaterialScript, SeparateSceneBlendSetsTheAlphaFactors) {
  Pass p = ReadPass("separate_scene_blend add alpha_blend");
  EXPECT_EQ(p.scene_blend, (std::array<std::string, 2>{"one", "one"}));
  ASSERT_TRUE(p.separate_alpha_blend.has_value());
  EXPECT_EQ(*p.separate_alpha_blend,
            (std::array<std::string, 2>{"src_alpha", "one_minus_src_alpha"}));
  p = ReadPass("separate_scene_blend src_alpha one_minus_src_alpha one zero");
  EXPECT_EQ(p.scene_blend, (std::array<std::string, 2>{"src_alpha", "one_minus_src_alpha"}));
  ASSERT_TRUE(p.separate_alpha_blend.has_value());
  EXPECT_EQ(*p.separate_alpha_blend, (std::array<std::string, 2>{"one", "zero"}));
}

TEST(MaterialScript, VertexcolourTracksTheVertexColour) {
  const Pass p = ReadPass("diffuse vertexcolour\nambient vertexcolour\nemissive vertexcolour");
  EXPECT_TRUE(p.diffuse.vertex);
  EXPECT_TRUE(p.ambient.vertex);
  EXPECT_TRUE(p.emissive.vertex);
  EXPECT_FALSE(p.specular.vertex);
}

TEST(MaterialScript, ThreeValueColourKeepsTheDefaultAlpha) {
  const Pass p = ReadPass("diffuse 0.1 0.2 0.3\nemissive 0.4 0.5 0.6\nambient 0.7 0.8 0.9 0.25");
  EXPECT_TRUE(RgbaIs(p.diffuse, {0.1f, 0.2f, 0.3f, 1}));
  EXPECT_TRUE(RgbaIs(p.emissive, {0.4f, 0.5f, 0.6f, 1}));
  EXPECT_TRUE(RgbaIs(p.ambient, {0.7f, 0.8f, 0.9f, 0.25f}));
}

TEST(MaterialScript, ColourWithOneTwoOrFiveValuesIsInvalid) {
  for (const char* values : {"0.5", "0.5 0.5", "0.5 0.5 0.5 0.5 0.5"}) {
    SCOPED_TRACE(values);
    Diagnostics diag;
    const Pass p = ReadPass(std::string("diffuse ") + values, &diag);
    EXPECT_TRUE(RgbaIs(p.diffuse, {1, 1, 1, 1}));
    EXPECT_TRUE(HasWarning(diag, "diffuse")) << Dump(diag);
  }
}

TEST(MaterialScript, AlphaRejectionValueIsTruncatedToEightBits) {
  const Pass p = ReadPass("alpha_rejection greater 300");
  EXPECT_EQ(p.alpha_rejection, "greater");
  EXPECT_EQ(int{p.alpha_rejection_value}, 44);
}

TEST(MaterialScript, CompareFunctionsAreKeywords) {
  const Pass p = ReadPass("alpha_rejection greater_equal 128\ndepth_func not_equal");
  EXPECT_EQ(p.alpha_rejection, "greater_equal");
  EXPECT_EQ(int{p.alpha_rejection_value}, 128);
  EXPECT_EQ(p.depth_func, "not_equal");
}

TEST(MaterialScript, CullHardwareNone) {
  EXPECT_EQ(ReadPass("cull_hardware none").cull_hardware, "none");
  EXPECT_EQ(ReadPass("cull_hardware anticlockwise").cull_hardware, "anticlockwise");
}

TEST(MaterialScript, LightingOff) { EXPECT_FALSE(ReadPass("lighting off").lighting); }

TEST(MaterialScript, DepthWriteOff) {
  const Pass p = ReadPass("depth_write off");
  EXPECT_FALSE(p.depth_write);
  EXPECT_TRUE(p.depth_check);
}

TEST(MaterialScript, OtherPassSettings) {
  const Pass p = ReadPass(
      "depth_check off\nshading flat\npolygon_mode wireframe\ncull_software none\n"
      "alpha_to_coverage on");
  EXPECT_FALSE(p.depth_check);
  EXPECT_EQ(p.shading, "flat");
  EXPECT_EQ(p.polygon_mode, "wireframe");
  EXPECT_EQ(p.cull_software, "none");
  EXPECT_TRUE(p.alpha_to_coverage);
}

TEST(MaterialScript, InvalidEnumerationKeepsTheDefault) {
  Diagnostics diag;
  const Pass p = ReadPass("cull_hardware sideways", &diag);
  EXPECT_EQ(p.cull_hardware, "clockwise");
  EXPECT_TRUE(Reported(diag, Kind::kWarning, {"cull_hardware", "sideways"})) << Dump(diag);
}

// === 6.2 texture unit ========================================================================

TEST(MaterialScript, UnitDefaults) {
  const TextureUnit u = ReadUnit("");
  EXPECT_EQ(u.name, "");
  EXPECT_EQ(u.texture, "");
  EXPECT_EQ(u.texture_type, "2d");
  EXPECT_FALSE(u.mipmaps.has_value());
  EXPECT_FALSE(u.gamma);
  EXPECT_TRUE(u.frames.empty());
  EXPECT_EQ(u.content_type, "named");
  EXPECT_EQ(u.tex_coord_set, 0u);
  EXPECT_EQ(u.address, (std::array<std::string, 3>{"wrap", "wrap", "wrap"}));
  EXPECT_EQ(u.filtering, (std::array<std::string, 3>{"linear", "linear", "point"}));
  EXPECT_EQ(u.colour_op, (Strings{"modulate", "src_texture", "src_current"}));
  EXPECT_EQ(u.alpha_op, (Strings{"modulate", "src_texture", "src_current"}));
  EXPECT_EQ(u.env_map, "off");
  EXPECT_EQ(u.scroll, (std::array<float, 2>{0, 0}));
  EXPECT_EQ(u.scale, (std::array<float, 2>{1, 1}));
  EXPECT_FLOAT_EQ(u.rotate, 0);
  EXPECT_FALSE(u.transform.has_value());
}

TEST(MaterialScript, TextureCubic) {
  const TextureUnit u = ReadUnit("texture sky.dds cubic");
  EXPECT_EQ(u.texture, "sky.dds");
  EXPECT_EQ(u.texture_type, "cubic");
}

TEST(MaterialScript, Texture2darrayIsASynonymOf2dArray) {
  EXPECT_EQ(ReadUnit("texture layers.dds 2darray").texture_type, "2d_array");
  EXPECT_EQ(ReadUnit("texture layers.dds 2d_array").texture_type, "2d_array");
}

TEST(MaterialScript, TextureNumberIsTheMipmapCount) {
  EXPECT_EQ(ReadUnit("texture x.png 0").mipmaps, std::optional<int>(0));
  EXPECT_EQ(ReadUnit("texture x.png 2d 4").mipmaps, std::optional<int>(4));
  EXPECT_EQ(ReadUnit("texture x.png unlimited").mipmaps, std::nullopt);
}

TEST(MaterialScript, TextureGamma) {
  TextureUnit u = ReadUnit("texture x.png gamma");
  EXPECT_EQ(u.texture, "x.png");
  EXPECT_TRUE(u.gamma);
  u = ReadUnit("texture x.png 2d 0 gamma");
  EXPECT_TRUE(u.gamma);
  EXPECT_EQ(u.mipmaps, std::optional<int>(0));
  EXPECT_FALSE(ReadUnit("texture x.png").gamma);
}

TEST(MaterialScript, AnimTextureShortFormNumbersTheFrames) {
  const TextureUnit u = ReadUnit("anim_texture flame.jpg 3 1.5");
  EXPECT_EQ(u.frames, (Strings{"flame_0.jpg", "flame_1.jpg", "flame_2.jpg"}));
  EXPECT_FLOAT_EQ(u.frame_duration, 1.5f);
  EXPECT_EQ(u.texture, "flame_0.jpg");
}

TEST(MaterialScript, AnimTextureLongFormListsTheFrames) {
  const TextureUnit u = ReadUnit("anim_texture a.png b.png c.png 2");
  EXPECT_EQ(u.frames, (Strings{"a.png", "b.png", "c.png"}));
  EXPECT_FLOAT_EQ(u.frame_duration, 2);
  EXPECT_EQ(u.texture, "a.png");
}

TEST(MaterialScript, TexAddressModeOneValueSetsEveryAxis) {
  EXPECT_EQ(ReadUnit("tex_address_mode clamp").address,
            (std::array<std::string, 3>{"clamp", "clamp", "clamp"}));
}

TEST(MaterialScript, TexAddressModeTwoValuesGiveWTheValueOfU) {
  EXPECT_EQ(ReadUnit("tex_address_mode mirror clamp").address,
            (std::array<std::string, 3>{"mirror", "clamp", "mirror"}));
}

TEST(MaterialScript, TexAddressModeThreeValues) {
  EXPECT_EQ(ReadUnit("tex_address_mode wrap clamp border").address,
            (std::array<std::string, 3>{"wrap", "clamp", "border"}));
}

TEST(MaterialScript, FilteringNamesExpandToMinMagMip) {
  const struct {
    const char* form;
    std::array<std::string, 3> filtering;
  } cases[] = {
      {"none", {"point", "point", "none"}},
      {"bilinear", {"linear", "linear", "point"}},
      {"trilinear", {"linear", "linear", "linear"}},
      {"anisotropic", {"anisotropic", "anisotropic", "linear"}},
      {"point linear none", {"point", "linear", "none"}},
      {"anisotropic linear point", {"anisotropic", "linear", "point"}},
  };
  for (const auto& c : cases) {
    SCOPED_TRACE(c.form);
    EXPECT_EQ(ReadUnit(std::string("filtering ") + c.form).filtering, c.filtering);
  }
}

TEST(MaterialScript, SamplerValues) {
  const TextureUnit u = ReadUnit("max_anisotropy 8\nmipmap_bias -0.5\ntex_border_colour 1 0 0");
  EXPECT_EQ(u.max_anisotropy, 8u);
  EXPECT_FLOAT_EQ(u.mipmap_bias, -0.5f);
  EXPECT_EQ(u.border, (std::array<float, 4>{1, 0, 0, 1}));
}

TEST(MaterialScript, SamplerRefNamesASampler) {
  const std::vector<Material> ms =
      ReadOk("sampler Crisp\n{\n  filtering none\n}\n" + InUnit("sampler_ref Crisp"));
  EXPECT_EQ(ms.size(), 1u) << "a sampler is not a material";
  const TextureUnit* u = UnitOf(ms, "M");
  ASSERT_NE(u, nullptr);
  EXPECT_EQ(u->sampler_ref, "Crisp");
}

TEST(MaterialScript, ColourOpShortFormsAreColourOpEx) {
  const struct {
    const char* form;
    Strings op;
  } cases[] = {
      {"add", {"add", "src_texture", "src_current"}},
      {"replace", {"source1", "src_texture", "src_current"}},
      {"alpha_blend", {"blend_texture_alpha", "src_texture", "src_current"}},
      {"modulate", {"modulate", "src_texture", "src_current"}},
  };
  for (const auto& c : cases) {
    SCOPED_TRACE(c.form);
    const TextureUnit u = ReadUnit(std::string("colour_op ") + c.form);
    EXPECT_EQ(u.colour_op, c.op);
    EXPECT_EQ(u.alpha_op, (Strings{"modulate", "src_texture", "src_current"}));
  }
}

TEST(MaterialScript, ColourOpExIsStoredAsWritten) {
  EXPECT_EQ(ReadUnit("colour_op_ex blend_manual src_texture src_current 0.25").colour_op,
            (Strings{"blend_manual", "src_texture", "src_current", "0.25"}));
  EXPECT_EQ(ReadUnit("colour_op_ex source1 src_manual src_current 1 0 0").colour_op,
            (Strings{"source1", "src_manual", "src_current", "1", "0", "0"}));
}

TEST(MaterialScript, AlphaOpExIsStoredAsWritten) {
  const TextureUnit u = ReadUnit("alpha_op_ex source1 src_manual src_current 0.5");
  EXPECT_EQ(u.alpha_op, (Strings{"source1", "src_manual", "src_current", "0.5"}));
  EXPECT_EQ(u.colour_op, (Strings{"modulate", "src_texture", "src_current"}));
}

TEST(MaterialScript, EnvMapSpherical) {
  EXPECT_EQ(ReadUnit("env_map spherical").env_map, "spherical");
  EXPECT_EQ(ReadUnit("env_map cubic_reflection").env_map, "cubic_reflection");
}

TEST(MaterialScript, ScrollScaleRotate) {
  const TextureUnit u = ReadUnit("scroll 0.5 0.25\nscale 2 3\nrotate 45");
  EXPECT_EQ(u.scroll, (std::array<float, 2>{0.5f, 0.25f}));
  EXPECT_EQ(u.scale, (std::array<float, 2>{2, 3}));
  EXPECT_FLOAT_EQ(u.rotate, 45);
  EXPECT_FALSE(u.transform.has_value());
}

TEST(MaterialScript, ScrollOrScaleWithOneNumberIsInvalid) {
  // Ogre 1.12.10 crashes on these; the reader warns and keeps the default.
  Diagnostics diag;
  TextureUnit u = ReadUnit("scroll 1", &diag);
  EXPECT_EQ(u.scroll, (std::array<float, 2>{0, 0}));
  EXPECT_TRUE(HasWarning(diag, "scroll")) << Dump(diag);
  diag.Clear();
  u = ReadUnit("scale 2", &diag);
  EXPECT_EQ(u.scale, (std::array<float, 2>{1, 1}));
  EXPECT_TRUE(HasWarning(diag, "scale")) << Dump(diag);
}

TEST(MaterialScript, TransformIsSixteenNumbersRowMajor) {
  const TextureUnit u = ReadUnit("transform 1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16");
  ASSERT_TRUE(u.transform.has_value());
  for (std::size_t i = 0; i < 16; ++i)
    EXPECT_FLOAT_EQ((*u.transform)[i], static_cast<float>(i + 1)) << i;
}

TEST(MaterialScript, TexCoordSet) { EXPECT_EQ(ReadUnit("tex_coord_set 1").tex_coord_set, 1u); }

TEST(MaterialScript, ContentTypeShadow) {
  EXPECT_EQ(ReadUnit("content_type shadow").content_type, "shadow");
}

TEST(MaterialScript, NamedUnit) {
  const std::vector<Material> ms =
      ReadOk(InPass("texture_unit Albedo\n{\n  texture a.png\n}\ntexture_unit\n{\n}"));
  const Pass* p = PassOf(ms, "M");
  ASSERT_NE(p, nullptr);
  ASSERT_EQ(p->units.size(), 2u);
  EXPECT_EQ(p->units[0].name, "Albedo");
  EXPECT_EQ(p->units[1].name, "");
}

// === 7.1 values ==============================================================================

TEST(MaterialScript, CommaDecimalReadsAsTheIntegerPartWithAWarning) {
  Diagnostics diag;
  const Pass p = ReadPass("diffuse 0,5 0,5 0,5", &diag);
  EXPECT_TRUE(RgbaIs(p.diffuse, {0, 0, 0, 1}));
  EXPECT_TRUE(HasWarning(diag, "comma")) << Dump(diag);
}

TEST(MaterialScript, FloatSuffixIsIgnored) {
  Diagnostics diag;
  const Pass p = ReadPass("diffuse 1.0f 0.5f 0.25f", &diag);
  EXPECT_TRUE(RgbaIs(p.diffuse, {1, 0.5f, 0.25f, 1}));
  EXPECT_TRUE(diag.HasLoss()) << "a number with trailing characters\n" << Dump(diag);
}

TEST(MaterialScript, ValuesOutsideZeroToOneAreKept) {
  const Pass p = ReadPass("diffuse 2 -1 0.5 1.19");
  EXPECT_TRUE(RgbaIs(p.diffuse, {2, -1, 0.5f, 1.19f}));
}

TEST(MaterialScript, TokenWithoutANumericPrefixIsInvalid) {
  Diagnostics diag;
  const Pass p = ReadPass("diffuse red 0 0", &diag);
  EXPECT_TRUE(RgbaIs(p.diffuse, {1, 1, 1, 1}));
  EXPECT_TRUE(HasWarning(diag, "diffuse")) << Dump(diag);
}

TEST(MaterialScript, BooleansAreOnTrueYesOffFalseNo) {
  for (const char* word : {"on", "true", "yes"}) {
    SCOPED_TRACE(word);
    EXPECT_TRUE(ReadPass(std::string("alpha_to_coverage ") + word).alpha_to_coverage);
  }
  for (const char* word : {"off", "false", "no"}) {
    SCOPED_TRACE(word);
    EXPECT_FALSE(ReadPass(std::string("lighting ") + word).lighting);
  }
}

TEST(MaterialScript, OneAndZeroAreNotBooleans) {
  Diagnostics diag;
  EXPECT_TRUE(ReadPass("lighting 0", &diag).lighting);
  EXPECT_TRUE(HasWarning(diag, "lighting")) << Dump(diag);
  diag.Clear();
  EXPECT_FALSE(ReadPass("alpha_to_coverage 1", &diag).alpha_to_coverage);
  EXPECT_TRUE(HasWarning(diag, "alpha_to_coverage")) << Dump(diag);
}

TEST(MaterialScript, IntegersUseBaseZero) {
  EXPECT_EQ(ReadUnit("tex_coord_set 010").tex_coord_set, 8u);
  EXPECT_EQ(ReadUnit("tex_coord_set 0x10").tex_coord_set, 16u);
  EXPECT_EQ(ReadUnit("tex_coord_set 08").tex_coord_set, 0u);
  EXPECT_EQ(ReadUnit("max_anisotropy 0x10").max_anisotropy, 16u);
}

// === 8 RTSS, programs, other objects =========================================================

TEST(MaterialScript, RtshaderSystemBlockInAPassIsKept) {
  Diagnostics diag;
  const Pass p =
      ReadPass("rtshader_system { lighting_stage metal_roughness texture mr.png }", &diag);
  ASSERT_EQ(p.rtss.size(), 1u);
  EXPECT_EQ(p.rtss[0].name, "lighting_stage");
  EXPECT_EQ(p.rtss[0].values, (Strings{"metal_roughness", "texture", "mr.png"}));
  EXPECT_TRUE(p.unknown.empty());
  EXPECT_FALSE(diag.HasLoss()) << Dump(diag);
}

TEST(MaterialScript, RtshaderSystemBlockInAUnitIsKept) {
  const TextureUnit u = ReadUnit(
      "texture n.png\nrtshader_system\n{\n  normal_map tangent_space\n  layered_blend "
      "overlay\n}");
  EXPECT_EQ(u.texture, "n.png");
  ASSERT_EQ(u.rtss.size(), 2u);
  EXPECT_EQ(u.rtss[0].name, "normal_map");
  EXPECT_EQ(u.rtss[0].values, (Strings{"tangent_space"}));
  EXPECT_EQ(u.rtss[1].name, "layered_blend");
  EXPECT_EQ(u.rtss[1].values, (Strings{"overlay"}));
}

TEST(MaterialScript, ProgramRefsAreKeptInPrograms) {
  const Pass p = ReadPass(
      "vertex_program_ref Foo\n{\n  param_named x float 1\n}\n"
      "fragment_program_ref Bar\n{\n}");
  ASSERT_EQ(p.programs.size(), 2u);
  EXPECT_EQ(p.programs[0].cls, "vertex_program_ref");
  EXPECT_EQ(p.programs[0].name, "Foo");
  ASSERT_EQ(p.programs[0].params.size(), 1u);
  EXPECT_EQ(p.programs[0].params[0].name, "param_named");
  EXPECT_EQ(p.programs[0].params[0].values, (Strings{"x", "float", "1"}));
  EXPECT_EQ(p.programs[1].cls, "fragment_program_ref");
  EXPECT_EQ(p.programs[1].name, "Bar");
  EXPECT_TRUE(p.programs[1].params.empty());
  EXPECT_TRUE(p.unknown.empty());
}

TEST(MaterialScript, TopLevelProgramsAndOtherScriptObjectsAreSkippedWithANote) {
  Diagnostics diag;
  const std::vector<Material> ms = ReadOk(R"(vertex_program Foo glsl
{
  source foo.vert
  default_params
  {
    param_named_auto world world_matrix
  }
}
compositor Bloom
{
  technique
  {
    texture rt0 target_width target_height PF_A8R8G8B8
  }
}
particle_system Smoke
{
  material M
  emitter Point
  {
    rate 10
  }
}
material M
{
}
)",
                                          &diag);
  ASSERT_EQ(ms.size(), 1u);
  EXPECT_EQ(ms[0].name, "M");
  EXPECT_TRUE(ms[0].techniques.empty()) << "the compositor's technique is not M's";
  EXPECT_TRUE(Reported(diag, Kind::kNote, {"vertex_program", "Foo"})) << Dump(diag);
  EXPECT_TRUE(Reported(diag, Kind::kNote, {"compositor", "Bloom"})) << Dump(diag);
  EXPECT_TRUE(Reported(diag, Kind::kNote, {"particle_system", "Smoke"})) << Dump(diag);
}

TEST(MaterialScript, BuiltInMaterialsAreWhite) {
  const std::optional<Material> lit = model::BuiltInMaterial("BaseWhite");
  ASSERT_TRUE(lit.has_value());
  EXPECT_EQ(lit->name, "BaseWhite");
  ASSERT_EQ(lit->techniques.size(), 1u);
  ASSERT_EQ(lit->techniques[0].passes.size(), 1u);
  EXPECT_TRUE(lit->techniques[0].passes[0].lighting);
  EXPECT_TRUE(RgbaIs(lit->techniques[0].passes[0].diffuse, {1, 1, 1, 1}));
  const std::optional<Material> unlit = model::BuiltInMaterial("BaseWhiteNoLighting");
  ASSERT_TRUE(unlit.has_value());
  ASSERT_EQ(unlit->techniques.size(), 1u);
  ASSERT_EQ(unlit->techniques[0].passes.size(), 1u);
  EXPECT_FALSE(unlit->techniques[0].passes[0].lighting);
  EXPECT_FALSE(model::BuiltInMaterial("basewhite").has_value());
  EXPECT_FALSE(model::BuiltInMaterial("Examples/Robot").has_value());
}

// === writing =================================================================================

constexpr char kEverything[] = R"(set $red "1 0 0"
abstract material Template
{
  set $tex base.png
  receive_shadows off
  technique
  {
    pass main
    {
      ambient 0.2 0.2 0.2
      diffuse $red
      specular 0.5 0.5 0.5 1 12.5
      texture_unit Albedo
      {
        texture $tex
        scale 2 2
        tex_address_mode clamp mirror
        filtering trilinear
      }
    }
  }
}
material "Round Trip 1" : Template
{
  set $tex detail.png
  frobnicate_material 1
  technique
  {
    pass main
    {
      scene_blend alpha_blend
      depth_write off
      cull_hardware none
      frobnicate 1 "two words"
      texture_unit Albedo
      {
        colour_op_ex blend_manual src_texture src_current 0.25
        scroll 0.5 0.25
        rotate 30
        rtshader_system
        {
          normal_map tangent_space
        }
      }
      texture_unit
      {
        anim_texture flame.jpg 3 1.5
        tex_coord_set 1
        env_map spherical
        colour_op add
        alpha_op_ex source1 src_manual src_current 0.5
        mipmap_bias -0.5
        max_anisotropy 8
        tex_border_colour 1 0 0 0.5
        wobble 3
      }
      rtshader_system
      {
        lighting_stage metal_roughness texture mr.png
        texturing_stage late_add_blend
      }
      vertex_program_ref Foo
      {
        param_named x float 1
      }
    }
    pass
    {
      lighting off
      emissive vertexcolour
      diffuse 0.1 0.2 0.3 0.4
      specular vertexcolour 7
      alpha_rejection greater_equal 128
      separate_scene_blend src_alpha one_minus_src_alpha one zero
      texture_unit
      {
        texture "sky box.dds" cubic 0 gamma
      }
      texture_unit
      {
        texture_alias DiffuseMap
        texture a.png
        transform 1 0 0 0 0 1 0 0 0 0 1 0 0.5 0.25 0 1
      }
      texture_unit shadow
      {
        content_type shadow
        filtering none
        tex_address_mode border
      }
    }
  }
  technique lod1
  {
    scheme Alt
    lod_index 1
    wubble x
    pass
    {
      polygon_mode wireframe
      shading flat
      depth_func greater
      depth_check off
      cull_software none
      alpha_to_coverage on
    }
  }
}
material Examples/Plain
{
}
material "Material #8"
{
  transparency_casts_shadows on
  technique
  {
    pass
    {
      diffuse 0.8 0.8 0.8 1.0
      specular 0.5 0.0 0 0 0
      scene_blend add
    }
  }
}
)";

TEST(MaterialScriptWrite, RoundTripKeepsEveryField) {
  const std::vector<Material> ms = ReadOk(kEverything);
  ASSERT_EQ(ms.size(), 3u);
  ExpectRoundTrip(ms);
}

TEST(MaterialScriptWrite, RoundTripOfInheritedAndVariableMaterialsIsFlat) {
  const std::vector<Material> ms = ReadOk(R"(set $c "0 0 1 0.5"
abstract material Template
{
  set $tex white.png
  technique
  {
    pass
    {
      diffuse $c
      texture_unit Albedo
      {
        texture $tex
        scale 2 2
      }
    }
    pass named
    {
      ambient 0 0 0
    }
  }
}
material Own : Template
{
  set $tex own.png
  set_texture_alias Albedo aliased.png
  technique
  {
    pass
    {
      lighting off
    }
  }
}
material Inherited : Template
{
}
)");
  ASSERT_EQ(ms.size(), 2u);
  ExpectRoundTrip(ms);
  const Result<std::string> text = om::WriteScript(ms);
  ASSERT_TRUE(text.ok()) << text.status().ToString();
  EXPECT_EQ(text->find('$'), std::string::npos) << "no variables:\n" << *text;
  EXPECT_EQ(text->find("abstract"), std::string::npos) << "no templates:\n" << *text;
  EXPECT_EQ(text->find("Template"), std::string::npos) << "no inheritance:\n" << *text;
}

TEST(MaterialScriptWrite, RoundTripOfAMaterialMadeInCode) {
  Material m;
  m.name = "Made/In Code";
  m.receive_shadows = false;
  model::Technique& t = m.techniques.emplace_back();
  t.scheme = "Alt";
  Pass& p = t.passes.emplace_back();
  p.name = "only";
  p.diffuse.rgba = {0.1f, 1.0f / 3.0f, 1e-7f, 0.999f};
  p.ambient.rgba = {123456.789f, 0, 0.5f, 1};
  p.specular = {{0.25f, 0.5f, 0.75f, 1}, false};
  p.shininess = 64;
  p.scene_blend = {"one_minus_dest_colour", "src_colour"};
  p.alpha_rejection = "greater";
  p.alpha_rejection_value = 200;
  TextureUnit& u = p.units.emplace_back();
  u.texture = "a texture.png";
  u.mipmaps = 3;
  u.tex_coord_set = 2;
  u.scroll = {0.1f, -0.2f};
  u.rotate = 12.5f;
  u.filtering = {"anisotropic", "linear", "point"};
  u.max_anisotropy = 16;
  ExpectRoundTrip({m});
  const std::optional<Material> lit = model::BuiltInMaterial("BaseWhite");
  const std::optional<Material> unlit = model::BuiltInMaterial("BaseWhiteNoLighting");
  ASSERT_TRUE(lit.has_value() && unlit.has_value());
  ExpectRoundTrip({*lit, *unlit});
}

TEST(MaterialScriptWrite, QuotesANameWithSpaces) {
  Material m;
  m.name = "1 - Default";
  const Result<std::string> text = om::WriteScript({m});
  ASSERT_TRUE(text.ok()) << text.status().ToString();
  EXPECT_NE(text->find("\"1 - Default\""), std::string::npos) << *text;
}

TEST(MaterialScriptWrite, RefusesNamesThatCannotBeWritten) {
  for (const char* name : {"", "say \"hi\"", "ends in a backslash\\"}) {
    SCOPED_TRACE(Show(std::string(name)));
    Material m;
    m.name = name;
    const Result<std::string> text = om::WriteScript({m});
    ASSERT_FALSE(text.ok());
    EXPECT_EQ(text.status().code(), ErrorCode::kUnsupported) << text.status().ToString();
  }
}

// === probing =================================================================================

TEST(MaterialScriptProbe, ScriptStartingWithCommentsThenMaterial) {
  EXPECT_EQ(
      om::Probe(Bytes("// exported by hand\n/* a block\n   comment */\n\n  material M\n{\n}\n")),
      100);
}

TEST(MaterialScriptProbe, OtherTopLevelKeywords) {
  for (const char* head :
       {"abstract material T\n{\n}\n", "import * from \"a.material\"\n", "set $x 1\n",
        "vertex_program V glsl\n{\n}\n", "material M\r\n{\r\n}\r\n"}) {
    SCOPED_TRACE(head);
    EXPECT_EQ(om::Probe(Bytes(head)), 100);
  }
}

TEST(MaterialScriptProbe, XmlBinaryAndOtherTextAreNotScripts) {
  EXPECT_EQ(om::Probe(Bytes("<?xml version=\"1.0\"?>\n<mesh>\n</mesh>\n")), 0);
  EXPECT_EQ(om::Probe(Bytes("<mesh>\n  <submeshes>\n")), 0);
  const std::string binary("\x00\x10[MeshSerializer_v1.100]\n", 26);
  EXPECT_EQ(om::Probe(Bytes(binary)), 0);
  EXPECT_EQ(om::Probe(Bytes("")), 0);
  EXPECT_EQ(om::Probe(Bytes("solid cube\n  facet normal 0 0 1\n")), 0);
}

}  // namespace
}  // namespace meshpress

namespace meshpress {
namespace {

// Found by fuzz_ogre_material: a one-frame anim_texture (`NAME 1 DURATION`) must be written
// in the short form, the only one that reads back as one frame.
TEST(MaterialScriptWrite, OneFrameAnimTextureRoundTrips) {
  const std::string script =
      "material M { technique { pass { texture_unit { anim_texture dance.png 1 2 } } } }\n";
  Diagnostics diag;
  Result<std::vector<model::Material>> a = formats::ogre_material::ReadScript(
      std::vector<std::uint8_t>(script.begin(), script.end()), "a.material", diag);
  ASSERT_TRUE(a.ok()) << a.status().ToString();
  const model::TextureUnit& u = (*a)[0].techniques[0].passes[0].units[0];
  ASSERT_EQ(u.frames, std::vector<std::string>{"dance_0.png"});
  Result<std::string> text = formats::ogre_material::WriteScript(*a);
  ASSERT_TRUE(text.ok());
  Result<std::vector<model::Material>> b = formats::ogre_material::ReadScript(
      std::vector<std::uint8_t>(text->begin(), text->end()), "b.material", diag);
  ASSERT_TRUE(b.ok()) << b.status().ToString();
  const model::TextureUnit& v = (*b)[0].techniques[0].passes[0].units[0];
  EXPECT_EQ(v.frames, u.frames) << *text;
  EXPECT_EQ(v.frame_duration, u.frame_duration) << *text;
}

}  // namespace
}  // namespace meshpress
