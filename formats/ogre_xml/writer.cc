// SPDX-License-Identifier: GPL-3.0-or-later
// Ogre XML writer: streams text (no DOM), Ogre's elements for what its dialect can say and
// namespaced extras (FORMAT.md) for the rest, so that the XML reads back to the same Asset.
#include <array>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <string>

#include "formats/ogre_xml/dialect.h"
#include "formats/ogre_xml/ogre_xml.h"
#include "formats/ogre_xml/text.h"
#include "src/model/vertex_format.h"

namespace meshpress::formats::ogre_xml {
namespace {

using model::VertexElement;

bool ValidUtf8(const std::string& s) {
  const auto* p = reinterpret_cast<const unsigned char*>(s.data());
  std::size_t n = s.size(), i = 0;
  while (i < n) {
    unsigned char c = p[i];
    std::size_t len = c < 0x80         ? 1
                      : (c >> 5) == 6  ? 2
                      : (c >> 4) == 14 ? 3
                      : (c >> 3) == 30 ? 4
                                       : 0;
    if (len == 0 || i + len > n) return false;
    if (len == 1 && c < 0x20 && c != '\t') return false;  // not allowed in XML 1.0
    for (std::size_t k = 1; k < len; ++k)
      if ((p[i + k] >> 6) != 2) return false;
    i += len;
  }
  return true;
}

const char* OgreFlagName(std::uint16_t semantic) {
  switch (semantic) {
    case model::kPosition:
      return "positions";
    case model::kNormal:
      return "normals";
    case model::kTangent:
      return "tangents";
    case model::kBinormal:
      return "binormals";
    case model::kDiffuse:
      return "colours_diffuse";
    case model::kSpecular:
      return "colours_specular";
    default:
      return nullptr;
  }
}

std::string TexcoordDimensions(std::uint16_t type) {
  switch (type) {
    case model::kColour:
      return "colour";
    case model::kColourArgb:
      return "colour_argb";
    case model::kColourAbgr:
      return "colour_abgr";
    case model::kUByte4Norm:
      return "colour";
    case model::kUByte4:
      return "ubyte4";
    case model::kShort1:
      return "short1";
    case model::kShort2:
      return "short2";
    case model::kShort3:
      return "short3";
    case model::kShort4:
      return "short4";
    default:
      return "float" + std::to_string(model::TypeInfo(type).components);
  }
}

// The colour byte Ogre 1.12's XML reader makes of our text: float parse, * 255, truncate.
int OgreColourByte(float f) {
  float x = f * 255.0f;
  if (!(x >= 0)) return 0;
  return x >= 255.0f ? 255 : static_cast<int>(x);
}

// Text for one colour component of byte value b: the plain b/255 when Ogre's truncating
// reader gets b back from it, else the shortest decimal from which both Ogre's reader and
// ours (rounding) get b.
void AppendColourComponent(std::string& out, int b) {
  const double exact = b / 255.0;
  std::string s;
  AppendDouble(s, exact);
  float f = 0;
  if (ParseFloat(s, f) && OgreColourByte(f) == b) {
    out += s;
    return;
  }
  const double target = (b + 0.25) / 255.0;
  for (int digits = 1; digits <= 17; ++digits) {
    char buf[40];
    std::snprintf(buf, sizeof buf, "%.*g", digits, target);
    double d = 0;
    if (!ParseDouble(buf, d) || !ParseFloat(buf, f)) continue;
    if (OgreColourByte(f) == b && static_cast<int>(std::lround(d * 255.0)) == b) {
      out += buf;
      return;
    }
  }
  out += s;  // unreachable for 0..255; keeps the value exact for our reader anyway
}

// The output text, handed to the output a buffer at a time (OutputBuffer).
class TextOut {
 public:
  explicit TextOut(ByteOutput& out) : buffer_(out) {}
  void append(std::size_t n, char c) { buffer_.Fill(n, c); }
  void append(const char* b, const char* e) { buffer_.Put({b, static_cast<std::size_t>(e - b)}); }
  TextOut& operator+=(char c) {
    buffer_.Put(c);
    return *this;
  }
  TextOut& operator+=(std::string_view s) {
    buffer_.Put(s);
    return *this;
  }
  Status Finish() { return buffer_.Finish(); }

 private:
  OutputBuffer buffer_;
};

class XmlWriter {
 public:
  XmlWriter(const model::Asset& a, ByteOutput& out) : a_(a), out_(out) {}
  Status Run();

 private:
  // --- text primitives ---
  void Indent() {
    out_ += '\n';
    out_.append(depth_, '\t');
  }
  void Open(const char* name) {
    Indent();
    out_ += '<';
    out_ += name;
  }
  void EndEmpty() { out_ += " />"; }
  void EndOpen() {
    out_ += '>';
    ++depth_;
  }
  void Close(const char* name) {
    --depth_;
    Indent();
    out_ += "</";
    out_ += name;
    out_ += '>';
  }
  void AttrRaw(const char* name, std::string_view value) {
    out_ += ' ';
    out_ += name;
    out_ += "=\"";
    out_ += value;
    out_ += '"';
  }
  void AttrU(const char* name, std::uint64_t v) {
    out_ += ' ';
    out_ += name;
    out_ += "=\"";
    AppendUInt(out_, v);
    out_ += '"';
  }
  void AttrF(const char* name, float v) {
    out_ += ' ';
    out_ += name;
    out_ += "=\"";
    AppendFloat(out_, v);
    out_ += '"';
  }
  void AttrD(const char* name, double v) {
    out_ += ' ';
    out_ += name;
    out_ += "=\"";
    AppendDouble(out_, v);
    out_ += '"';
  }
  void AttrBool(const char* name, bool v) { AttrRaw(name, v ? "true" : "false"); }
  void AttrString(const char* name, const std::string& v);
  void Escaped(const std::string& v);
  void AttrOrder(const std::vector<std::uint16_t>& order) {
    if (order.empty()) return;
    std::string s;
    for (std::uint16_t id : order) {
      char buf[8];
      std::snprintf(buf, sizeof buf, "%s%04x", s.empty() ? "" : " ", id);
      s += buf;
    }
    AttrRaw("mp:order", s);
  }
  void TextIndices(const char* name, const model::IndexBuffer& ib);

  // --- parts ---
  void WriteGeometry(const char* tag, const model::VertexData& vd);
  void WriteBuffer(const model::VertexData& vd, const model::VertexBuffer& b);
  void WriteComponents(const VertexElement& e, const std::uint8_t* bytes, bool ogre_named);
  void WriteSubmesh(const model::SubMesh& sm);
  void WriteFaces(const model::SubMesh& sm);
  void WriteBoneAssignments(const std::vector<model::BoneAssignment>& list);
  void WriteLod(const model::Lod& lod);
  void WriteEdgeLists(const std::vector<model::EdgeListLod>& lists);
  void WritePoses(const std::vector<model::Pose>& poses);
  void WriteAnimations(const std::vector<model::Animation>& anims);
  void WriteTarget(std::uint16_t target) {
    if (target == 0) {
      AttrRaw("target", "mesh");
    } else {
      AttrRaw("target", "submesh");
      AttrU("index", target - 1u);
    }
  }
  void WriteExtras();

  const model::Asset& a_;
  TextOut out_;
  std::size_t depth_ = 0;
};

void XmlWriter::Escaped(const std::string& v) {
  for (char c : v) {
    switch (c) {
      case '&':
        out_ += "&amp;";
        break;
      case '<':
        out_ += "&lt;";
        break;
      case '>':
        out_ += "&gt;";
        break;
      case '"':
        out_ += "&quot;";
        break;
      case '\t':
        out_ += "&#9;";
        break;
      case '\r':
        out_ += "&#13;";
        break;
      case '\n':
        out_ += "&#10;";
        break;
      default:
        out_ += c;
    }
  }
}

// Names are bytes in the binary format; what is not valid XML text (bytes that are not UTF-8,
// control characters) is kept exactly in a hex twin attribute.
void XmlWriter::AttrString(const char* name, const std::string& v) {
  out_ += ' ';
  out_ += name;
  out_ += "=\"";
  if (ValidUtf8(v)) {
    Escaped(v);
    out_ += '"';
    return;
  }
  std::string printable;
  for (unsigned char c : v) printable += (c >= 0x20 && c < 0x7f) ? static_cast<char>(c) : '?';
  Escaped(printable);
  std::string_view local = name;
  if (local.starts_with("mp:")) local.remove_prefix(3);
  out_ += "\" mp:";
  out_ += local;
  out_ += "-hex=\"";
  out_ += ToHex(reinterpret_cast<const std::uint8_t*>(v.data()), v.size());
  out_ += '"';
}

void XmlWriter::TextIndices(const char* name, const model::IndexBuffer& ib) {
  Open(name);
  AttrU("count", ib.indices.size());
  AttrBool("use32bitindexes", ib.is_32bit);
  out_ += '>';
  for (std::size_t i = 0; i < ib.indices.size(); ++i) {
    if (i) out_ += (i % 16 == 0) ? '\n' : ' ';
    AppendUInt(out_, ib.indices[i]);
  }
  out_ += "</";
  out_ += name;
  out_ += '>';
}

Status XmlWriter::Run() {
  out_ += "<?xml version=\"1.0\"?>\n<mesh";
  AttrRaw("xmlns:mp", kNamespace);
  if (!a_.source.version.empty()) AttrString("mp:version", a_.source.version);
  AttrRaw("mp:endian", a_.source.byte_order == ByteOrder::kBig ? "big" : "little");
  if (a_.skeletally_animated != a_.skeleton.has_value())
    AttrBool("mp:skeletallyanimated", a_.skeletally_animated);
  if (!a_.submesh_names) AttrRaw("mp:submeshnames", "absent");
  AttrOrder(a_.child_order);
  out_ += '>';
  ++depth_;
  if (a_.shared_geometry) WriteGeometry("sharedgeometry", *a_.shared_geometry);
  if (!a_.submeshes.empty()) {
    Open("submeshes");
    EndOpen();
    for (const model::SubMesh& sm : a_.submeshes) WriteSubmesh(sm);
    Close("submeshes");
  }
  if (a_.skeleton) {
    Open("skeletonlink");
    AttrString("name", *a_.skeleton);
    EndEmpty();
  }
  if (!a_.shared_bone_assignments.empty()) WriteBoneAssignments(a_.shared_bone_assignments);
  if (a_.lod) WriteLod(*a_.lod);
  if (a_.submesh_names && !a_.submesh_names->empty()) {
    Open("submeshnames");
    EndOpen();
    for (const model::SubMeshName& n : *a_.submesh_names) {
      Open("submeshname");
      AttrString("name", n.name);
      AttrU("index", n.index);
      EndEmpty();
    }
    Close("submeshnames");
  }
  if (a_.poses) WritePoses(*a_.poses);
  if (a_.animations) WriteAnimations(*a_.animations);
  if (!a_.extremes.empty()) {
    Open("extremes");
    EndOpen();
    for (const model::Extremes& ex : a_.extremes) {
      Open("submesh_extremes");
      AttrU("index", ex.submesh);
      EndOpen();
      for (std::size_t i = 0; i + 2 < ex.points.size(); i += 3) {
        Open("position");
        AttrF("x", ex.points[i]);
        AttrF("y", ex.points[i + 1]);
        AttrF("z", ex.points[i + 2]);
        EndEmpty();
      }
      if (ex.points.size() % 3) return Status(ErrorCode::kProcessing, "extremes need x y z");
      Close("submesh_extremes");
    }
    Close("extremes");
  }
  WriteExtras();
  --depth_;
  out_ += "\n</mesh>\n";
  return out_.Finish();
}

void XmlWriter::WriteExtras() {
  if (a_.bounds) {
    const model::Bounds& b = *a_.bounds;
    Open("mp:bounds");
    AttrF("minx", b.min[0]);
    AttrF("miny", b.min[1]);
    AttrF("minz", b.min[2]);
    AttrF("maxx", b.max[0]);
    AttrF("maxy", b.max[1]);
    AttrF("maxz", b.max[2]);
    AttrF("radius", b.radius);
    EndEmpty();
  }
  if (a_.edge_lists) WriteEdgeLists(*a_.edge_lists);
  if (!a_.materials.empty()) {
    Open("mp:materials");
    EndOpen();
    for (const model::EmbeddedMaterial& m : a_.materials) {
      Open("mp:material");
      AttrString("name", m.name);
      auto colour = [&](const char* name, const std::optional<std::array<Float32, 3>>& c) {
        if (!c) return;
        std::string s;
        for (int k = 0; k < 3; ++k) {
          if (k) s += ' ';
          AppendFloat(s, (*c)[k]);
        }
        AttrRaw(name, s);
      };
      colour("ambient", m.ambient);
      colour("diffuse", m.diffuse);
      colour("specular", m.specular);
      if (m.texture) AttrString("texture", *m.texture);
      EndEmpty();
    }
    Close("mp:materials");
  }
  for (const model::OpaqueChunk& c : a_.opaque_chunks) {
    Open("mp:chunk");
    AttrU("id", c.id);
    out_ += '>';
    out_ += ToHex(c.bytes.data(), c.bytes.size());
    out_ += "</mp:chunk>";
  }
  if (!a_.trailing_bytes.empty()) {
    Open("mp:trailing");
    out_ += '>';
    out_ += ToHex(a_.trailing_bytes.data(), a_.trailing_bytes.size());
    out_ += "</mp:trailing>";
  }
}

void XmlWriter::WriteGeometry(const char* tag, const model::VertexData& vd) {
  Open(tag);
  AttrU("vertexcount", vd.vertex_count);
  AttrOrder(vd.child_order);
  EndOpen();
  Open("mp:declaration");
  EndOpen();
  for (const VertexElement& e : vd.elements) {
    Open("mp:element");
    AttrU("source", e.source);
    AttrU("type", e.type);
    AttrU("semantic", e.semantic);
    AttrU("offset", e.offset);
    AttrU("index", e.index);
    AttrRaw("typename", model::TypeInfo(e.type).name);
    EndEmpty();
  }
  Close("mp:declaration");
  for (const model::VertexBuffer& b : vd.buffers) WriteBuffer(vd, b);
  Close(tag);
}

void XmlWriter::WriteBuffer(const model::VertexData& vd, const model::VertexBuffer& b) {
  // The elements of this buffer in declaration order, and which of them Ogre can name: the
  // first of each semantic, every texture coordinate set.
  std::vector<const VertexElement*> els;
  std::vector<bool> named;
  bool seen[16] = {};
  for (const VertexElement& e : vd.elements) {
    if (e.source != b.bind_index) continue;
    els.push_back(&e);
    bool can = OgreElementName(e.semantic) != nullptr &&
               (e.semantic == model::kTexCoord || !seen[e.semantic]);
    if (e.semantic < 16) seen[e.semantic] = true;
    named.push_back(can);
  }
  Open("vertexbuffer");
  int texcoords = 0;
  for (std::size_t i = 0; i < els.size(); ++i) {
    if (!named[i]) continue;
    const VertexElement& e = *els[i];
    if (e.semantic == model::kTexCoord) {
      std::string attr = "texture_coord_dimensions_" + std::to_string(texcoords++);
      AttrRaw(attr.c_str(), TexcoordDimensions(e.type));
      continue;
    }
    AttrRaw(OgreFlagName(e.semantic), "true");
    if (e.semantic == model::kTangent && model::TypeInfo(e.type).components == 4)
      AttrRaw("tangent_dimensions", "4");
  }
  if (texcoords > 0) AttrU("texture_coords", static_cast<std::uint64_t>(texcoords));
  AttrU("mp:source", b.bind_index);
  AttrU("mp:stride", b.vertex_size);
  EndOpen();

  // Bytes no element covers exactly once cannot come back from values: then every vertex
  // carries its raw bytes as well.
  std::vector<int> cover(b.vertex_size, 0);
  for (const VertexElement* e : els)
    for (std::size_t k = 0; k < model::TypeInfo(e->type).size && e->offset + k < cover.size(); ++k)
      ++cover[e->offset + k];
  bool all_raw = false;
  for (int c : cover) all_raw = all_raw || c != 1;

  std::array<std::uint8_t, 32> check{};
  for (std::uint32_t v = 0; v < vd.vertex_count; ++v) {
    const std::uint8_t* vertex = b.data.data() + std::size_t{v} * b.vertex_size;
    bool raw = all_raw;
    for (std::size_t i = 0; i < els.size() && !raw; ++i) {
      const model::VertexTypeInfo& info = model::TypeInfo(els[i]->type);
      const std::uint8_t* p = vertex + els[i]->offset;
      model::EncodeElement(els[i]->type, model::DecodeElement(els[i]->type, p), check.data());
      raw = std::memcmp(check.data(), p, info.size) != 0;
    }
    Open("vertex");
    if (raw) AttrRaw("mp:bytes", ToHex(vertex, b.vertex_size));
    if (els.empty()) {
      EndEmpty();
      continue;
    }
    EndOpen();
    for (std::size_t i = 0; i < els.size(); ++i)
      WriteComponents(*els[i], vertex + els[i]->offset, named[i]);
    Close("vertex");
  }
  Close("vertexbuffer");
}

void XmlWriter::WriteComponents(const VertexElement& e, const std::uint8_t* bytes,
                                bool ogre_named) {
  const model::VertexTypeInfo& info = model::TypeInfo(e.type);
  std::array<double, 4> v = model::DecodeElement(e.type, bytes);
  auto number = [&](auto& s, double x) {
    if (IsFloatText(e.type)) {
      AppendFloat(s, static_cast<float>(x));
    } else {
      AppendDouble(s, x);
    }
  };
  auto attr = [&](const char* name, double x) {
    out_ += ' ';
    out_ += name;
    out_ += "=\"";
    number(out_, x);
    out_ += '"';
  };
  if (!ogre_named) {
    Open("mp:value");
    std::string s;
    for (int k = 0; k < info.components; ++k) {
      if (k) s += ' ';
      number(s, v[k]);
    }
    AttrRaw("v", s);
    EndEmpty();
    return;
  }
  const bool colour_semantic = e.semantic == model::kDiffuse || e.semantic == model::kSpecular;
  if (colour_semantic || (e.semantic == model::kTexCoord && IsColourType(e.type))) {
    Open(OgreElementName(e.semantic));
    std::string s;
    if (IsColourType(e.type)) {
      for (int k = 0; k < 4; ++k) {
        if (k) s += ' ';
        AppendColourComponent(s, static_cast<int>(std::lround(v[k] * 255.0)));
      }
    } else {
      for (int k = 0; k < info.components; ++k) {
        if (k) s += ' ';
        number(s, v[k]);
      }
    }
    AttrRaw(e.semantic == model::kTexCoord ? "u" : "value", s);
    EndEmpty();
    return;
  }
  Open(OgreElementName(e.semantic));
  if (e.semantic == model::kTexCoord) {
    static const char* const kNames[4] = {"u", "v", "w", "x"};
    double scale = TexcoordScale(e.type);
    for (int k = 0; k < info.components; ++k) {
      if (scale == 1.0) {
        attr(kNames[k], v[k]);
      } else {
        AttrD(kNames[k], v[k] / scale);
      }
    }
  } else {
    static const char* const kNames[4] = {"x", "y", "z", "w"};
    int ogre_components = (e.semantic == model::kTangent && info.components == 4) ? 4 : 3;
    for (int k = 0; k < info.components; ++k) attr(k < ogre_components ? kNames[k] : "mp:w", v[k]);
  }
  EndEmpty();
}

void XmlWriter::WriteFaces(const model::SubMesh& sm) {
  const auto& idx = sm.index.indices;
  const std::size_t n = idx.size();
  if (n == 0) return;
  const std::uint16_t op = sm.operation_or_default();
  auto face = [&](std::size_t i, int corners) {
    Open("face");
    static const char* const kNames[3] = {"v1", "v2", "v3"};
    for (int k = 0; k < corners; ++k) AttrU(kNames[k], idx[i + k]);
    EndEmpty();
  };
  if (op == model::kTriangleList && n % 3 == 0) {
    Open("faces");
    AttrU("count", n / 3);
    EndOpen();
    for (std::size_t i = 0; i < n; i += 3) face(i, 3);
    Close("faces");
  } else if ((op == model::kTriangleStrip || op == model::kTriangleFan) && n >= 3) {
    Open("faces");
    AttrU("count", n - 2);
    EndOpen();
    face(0, 3);
    for (std::size_t i = 3; i < n; ++i) face(i, 1);
    Close("faces");
  } else if (op == model::kLineList && n % 2 == 0) {
    Open("faces");
    AttrU("count", n / 2);
    EndOpen();
    for (std::size_t i = 0; i < n; i += 2) face(i, 2);
    Close("faces");
  } else {
    TextIndices("mp:indices", sm.index);
  }
}

void XmlWriter::WriteSubmesh(const model::SubMesh& sm) {
  Open("submesh");
  AttrString("material", sm.material);
  AttrBool("usesharedvertices", sm.use_shared_vertices);
  AttrBool("use32bitindexes", sm.index.is_32bit);
  const std::uint16_t op = sm.operation_or_default();
  std::string name = model::OperationName(op);
  bool ogre_knows = (op >= 1 && op <= 6) || (op >= 0x42 && op <= 0x45);
  if (ogre_knows) AttrRaw("operationtype", name);
  if (!sm.operation) {
    AttrRaw("mp:operation", "absent");
  } else if (!ogre_knows) {
    AttrU("mp:operation", op);
  }
  AttrOrder(sm.child_order);
  EndOpen();
  WriteFaces(sm);
  if (sm.geometry) WriteGeometry("geometry", *sm.geometry);
  if (!sm.texture_aliases.empty()) {
    Open("textures");
    EndOpen();
    for (const model::TextureAlias& t : sm.texture_aliases) {
      Open("texture");
      AttrString("alias", t.alias);
      AttrString("name", t.texture);
      EndEmpty();
    }
    Close("textures");
  }
  if (!sm.bone_assignments.empty()) WriteBoneAssignments(sm.bone_assignments);
  auto text_list = [&](const char* tag, auto const& values) {
    if (values.empty()) return;
    Open(tag);
    AttrU("count", values.size());
    out_ += '>';
    for (std::size_t i = 0; i < values.size(); ++i) {
      if (i) out_ += ' ';
      AppendUInt(out_, values[i]);
    }
    out_ += "</";
    out_ += tag;
    out_ += '>';
  };
  text_list("mp:smoothinggroups", sm.smoothing_groups);
  text_list("mp:faceflags", sm.face_flags);
  Close("submesh");
}

void XmlWriter::WriteBoneAssignments(const std::vector<model::BoneAssignment>& list) {
  Open("boneassignments");
  EndOpen();
  for (const model::BoneAssignment& ba : list) {
    Open("vertexboneassignment");
    AttrU("vertexindex", ba.vertex);
    AttrU("boneindex", ba.bone);
    AttrF("weight", ba.weight);
    EndEmpty();
  }
  Close("boneassignments");
}

void XmlWriter::WriteLod(const model::Lod& lod) {
  Open("levelofdetail");
  // v1.40/v1.30 store no strategy; their readers use distance_sphere and the square root of
  // the stored value, which is what Ogre's tools show.
  const bool old = lod.layout == model::LodLayout::kV1_4;
  AttrString("strategy", lod.strategy.value_or("distance_sphere"));
  AttrU("numlevels", lod.num_levels);
  bool any_manual = false;
  for (const model::LodLevel& l : lod.levels) any_manual = any_manual || l.manual;
  AttrBool("manual", any_manual);
  AttrRaw("mp:layout", lod.layout == model::LodLayout::kV1_100 ? "1.100"
                       : lod.layout == model::LodLayout::kV1_8 ? "1.8"
                                                               : "1.4");
  if (lod.layout != model::LodLayout::kV1_100) AttrBool("mp:manualflag", lod.manual_flag);
  EndOpen();
  for (std::size_t level = 0; level < lod.levels.size(); ++level) {
    const model::LodLevel& l = lod.levels[level];
    Open(l.manual ? "lodmanual" : "lodgenerated");
    AttrF("value",
          old ? static_cast<float>(std::sqrt(static_cast<double>(l.value))) : l.value.value);
    if (old) AttrF("mp:value", l.value);
    if (l.manual) {
      AttrString("meshname", l.manual_mesh_name);
      EndEmpty();
      continue;
    }
    EndOpen();
    for (std::size_t s = 0; s < l.submeshes.size(); ++s) {
      const model::LodSubmeshIndices& li = l.submeshes[s];
      // The indices this level uses, resolved through shared buffers as Ogre does.
      const model::IndexBuffer* buffer = &li.buffer;
      for (std::size_t ref = level, guard = 0;
           buffer && lod.levels[ref].submeshes.size() > s &&
           lod.levels[ref].submeshes[s].buffer_ref != model::LodSubmeshIndices::kOwnBuffer &&
           guard < lod.levels.size();
           ++guard) {
        std::uint32_t r = lod.levels[ref].submeshes[s].buffer_ref;
        if (r < 1 || r > ref) {
          buffer = nullptr;
          break;
        }
        ref = r - 1;
        buffer =
            lod.levels[ref].submeshes.size() > s ? &lod.levels[ref].submeshes[s].buffer : nullptr;
      }
      const bool main32 = s < a_.submeshes.size() && a_.submeshes[s].index.is_32bit;
      const bool plain = li.buffer_ref == model::LodSubmeshIndices::kOwnBuffer &&
                         li.index_start == 0 && li.buffer.indices.size() == li.index_count &&
                         li.index_count % 3 == 0 && li.buffer.is_32bit == main32;
      Open("lodfacelist");
      AttrU("submeshindex", s);
      AttrU("numfaces", li.index_count / 3);
      if (!plain) {
        AttrU("mp:indexcount", li.index_count);
        AttrU("mp:indexstart", li.index_start);
        if (li.buffer_ref != model::LodSubmeshIndices::kOwnBuffer)
          AttrU("mp:bufferref", li.buffer_ref);
      }
      EndOpen();
      if (buffer != nullptr) {
        const std::uint64_t end = std::uint64_t{li.index_start} + li.index_count / 3 * 3;
        for (std::uint64_t i = li.index_start; i + 3 <= end && i + 3 <= buffer->indices.size();
             i += 3) {
          Open("face");
          AttrU("v1", buffer->indices[i]);
          AttrU("v2", buffer->indices[i + 1]);
          AttrU("v3", buffer->indices[i + 2]);
          EndEmpty();
        }
      }
      if (!plain && li.buffer_ref == model::LodSubmeshIndices::kOwnBuffer)
        TextIndices("mp:indices", li.buffer);
      Close("lodfacelist");
    }
    Close("lodgenerated");
  }
  Close("levelofdetail");
}

void XmlWriter::WriteEdgeLists(const std::vector<model::EdgeListLod>& lists) {
  Open("mp:edgelists");
  EndOpen();
  for (const model::EdgeListLod& lod : lists) {
    Open("mp:edgelist");
    AttrU("lodindex", lod.lod_index);
    AttrBool("manual", lod.is_manual);
    if (lod.is_closed) AttrBool("closed", *lod.is_closed);
    if (lod.is_manual) {
      EndEmpty();
      continue;
    }
    EndOpen();
    Open("mp:triangles");
    AttrU("count", lod.triangles.size());
    out_ += '>';
    for (const model::EdgeTriangle& t : lod.triangles) {
      out_ += '\n';
      AppendUInt(out_, t.index_set);
      out_ += ' ';
      AppendUInt(out_, t.vertex_set);
      for (std::uint32_t i : t.vert_index) {
        out_ += ' ';
        AppendUInt(out_, i);
      }
      for (std::uint32_t i : t.shared_vert_index) {
        out_ += ' ';
        AppendUInt(out_, i);
      }
      for (Float32 f : t.normal) {
        out_ += ' ';
        AppendFloat(out_, f);
      }
    }
    out_ += "</mp:triangles>";
    for (const model::EdgeGroup& g : lod.groups) {
      Open("mp:edgegroup");
      AttrU("vertexset", g.vertex_set);
      if (g.tri_start) AttrU("tristart", *g.tri_start);
      if (g.tri_count) AttrU("tricount", *g.tri_count);
      AttrU("count", g.edges.size());
      out_ += '>';
      for (const model::Edge& e : g.edges) {
        out_ += '\n';
        AppendUInt(out_, e.tri_index[0]);
        for (std::uint32_t i : {e.tri_index[1], e.vert_index[0], e.vert_index[1],
                                e.shared_vert_index[0], e.shared_vert_index[1]}) {
          out_ += ' ';
          AppendUInt(out_, i);
        }
        out_ += e.degenerate ? " 1" : " 0";
      }
      out_ += "</mp:edgegroup>";
    }
    Close("mp:edgelist");
  }
  Close("mp:edgelists");
}

void XmlWriter::WritePoses(const std::vector<model::Pose>& poses) {
  Open("poses");
  if (poses.empty()) {
    EndEmpty();
    return;
  }
  EndOpen();
  for (const model::Pose& p : poses) {
    Open("pose");
    WriteTarget(p.target);
    AttrString("name", p.name);
    const bool normals = p.includes_normals.value_or(false);
    if (!p.includes_normals) {
      AttrRaw("mp:includesnormals", "absent");
    } else if (normals && p.vertices.empty()) {
      AttrBool("mp:includesnormals", true);
    }
    if (p.vertices.empty()) {
      EndEmpty();
      continue;
    }
    EndOpen();
    for (const model::PoseVertex& v : p.vertices) {
      Open("poseoffset");
      AttrU("index", v.index);
      AttrF("x", v.offset[0]);
      AttrF("y", v.offset[1]);
      AttrF("z", v.offset[2]);
      if (normals) {
        AttrF("nx", v.normal[0]);
        AttrF("ny", v.normal[1]);
        AttrF("nz", v.normal[2]);
      }
      EndEmpty();
    }
    Close("pose");
  }
  Close("poses");
}

void XmlWriter::WriteAnimations(const std::vector<model::Animation>& anims) {
  Open("animations");
  if (anims.empty()) {
    EndEmpty();
    return;
  }
  EndOpen();
  for (const model::Animation& anim : anims) {
    Open("animation");
    AttrString("name", anim.name);
    AttrF("length", anim.length);
    EndOpen();
    if (anim.base_info) {
      Open("baseinfo");
      AttrString("baseanimationname", anim.base_info->base_animation);
      AttrF("basekeyframetime", anim.base_info->base_time);
      EndEmpty();
    }
    Open("tracks");
    EndOpen();
    for (const model::AnimationTrack& track : anim.tracks) {
      Open("track");
      WriteTarget(track.target);
      AttrRaw("type", track.type == model::kPoseTrack ? "pose" : "morph");
      if (track.type != model::kMorphTrack && track.type != model::kPoseTrack)
        AttrU("mp:type", track.type);
      EndOpen();
      Open("keyframes");
      EndOpen();
      const std::uint16_t natural =
          track.type == model::kPoseTrack ? model::kPoseKeyframeChunk : model::kMorphKeyframeChunk;
      for (const model::Keyframe& kf : track.keyframes) {
        Open("keyframe");
        AttrF("time", kf.time);
        if (kf.kind != natural)
          AttrRaw("mp:kind", kf.kind == model::kPoseKeyframeChunk ? "pose" : "morph");
        const bool morph = kf.kind == model::kMorphKeyframeChunk;
        const bool normals = kf.includes_normals.value_or(false);
        if (morph && !kf.includes_normals) {
          AttrRaw("mp:includesnormals", "absent");
        } else if (morph && normals && kf.morph.empty()) {
          AttrBool("mp:includesnormals", true);
        }
        if ((morph && kf.morph.empty()) || (!morph && kf.pose_refs.empty())) {
          EndEmpty();
          continue;
        }
        EndOpen();
        if (morph) {
          const std::size_t step = normals ? 6 : 3;
          for (std::size_t i = 0; i + step <= kf.morph.size(); i += step) {
            Open("position");
            AttrF("x", kf.morph[i]);
            AttrF("y", kf.morph[i + 1]);
            AttrF("z", kf.morph[i + 2]);
            EndEmpty();
            if (normals) {
              Open("normal");
              AttrF("x", kf.morph[i + 3]);
              AttrF("y", kf.morph[i + 4]);
              AttrF("z", kf.morph[i + 5]);
              EndEmpty();
            }
          }
        } else {
          for (const model::PoseRef& ref : kf.pose_refs) {
            Open("poseref");
            AttrU("poseindex", ref.pose_index);
            AttrF("influence", ref.influence);
            EndEmpty();
          }
        }
        Close("keyframe");
      }
      Close("keyframes");
      Close("track");
    }
    Close("tracks");
    Close("animation");
  }
  Close("animations");
}

}  // namespace

Status Write(const model::Asset& asset, Diagnostics& /*diag*/, ByteOutput& out) {
  return XmlWriter(asset, out).Run();
}

Result<std::vector<std::uint8_t>> Write(const model::Asset& asset, Diagnostics& diag) {
  VectorOutput out;
  RETURN_IF_ERROR(Write(asset, diag, out));
  return std::move(out.bytes);
}

int Probe(std::span<const std::uint8_t> head) {
  std::string_view s(reinterpret_cast<const char*>(head.data()), head.size());
  if (s.starts_with("\xEF\xBB\xBF")) s.remove_prefix(3);
  // Skip the declaration, comments, processing instructions and blanks to the first element.
  for (std::size_t i = 0; i < s.size();) {
    char c = s[i];
    if (c == ' ' || c == '\t' || c == '\r' || c == '\n') {
      ++i;
      continue;
    }
    if (c != '<') return 0;
    if (s.compare(i, 4, "<!--") == 0) {
      std::size_t end = s.find("-->", i + 4);
      if (end == std::string_view::npos) return 0;
      i = end + 3;
      continue;
    }
    if (s.compare(i, 2, "<?") == 0 || s.compare(i, 2, "<!") == 0) {
      std::size_t end = s.find('>', i + 2);
      if (end == std::string_view::npos) return 0;
      i = end + 1;
      continue;
    }
    std::string_view rest = s.substr(i + 1);
    if (rest.starts_with("mesh") && rest.size() > 4 &&
        (rest[4] == '>' || rest[4] == ' ' || rest[4] == '\t' || rest[4] == '\r' ||
         rest[4] == '\n' || rest[4] == '/'))
      return 100;
    return 0;
  }
  return 0;
}

}  // namespace meshpress::formats::ogre_xml
