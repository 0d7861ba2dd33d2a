// SPDX-License-Identifier: GPL-3.0-or-later
// Ogre XML reader on tinyxml2. Our own documents (with the meshpress namespace) read back to
// exactly the Asset they were written from; Ogre's and exporters' documents are read the way
// OgreXMLConverter 1.12 reads them, but with clear errors (and the line) where it would guess.
#include <tinyxml2.h>

#include <algorithm>
#include <array>
#include <charconv>
#include <cmath>
#include <cstring>
#include <functional>
#include <limits>
#include <optional>
#include <string>

#include "formats/ogre_xml/bulk.h"
#include "formats/ogre_xml/dialect.h"
#include "formats/ogre_xml/ogre_xml.h"
#include "formats/ogre_xml/text.h"
#include "src/model/bounds.h"
#include "src/model/vertex_format.h"

namespace meshpress::formats::ogre_xml {
namespace {

using model::VertexElement;
using tinyxml2::XMLAttribute;
using tinyxml2::XMLElement;

// Ogre 1.12's texcoord type names (texture_coord_dimensions_N).
bool TexcoordType(std::string_view s, std::uint16_t& type) {
  static const struct {
    std::string_view name;
    std::uint16_t type;
  } kTypes[] = {{"1", model::kFloat1},
                {"2", model::kFloat2},
                {"3", model::kFloat3},
                {"4", model::kFloat4},
                {"float1", model::kFloat1},
                {"float2", model::kFloat2},
                {"float3", model::kFloat3},
                {"float4", model::kFloat4},
                {"short1", model::kShort1},
                {"short2", model::kShort2},
                {"short3", model::kShort3},
                {"short4", model::kShort4},
                {"ubyte4", model::kUByte4},
                {"colour", model::kColour},
                {"colour_argb", model::kColourArgb},
                {"colour_abgr", model::kColourAbgr},
                {"half1", model::kHalf1},
                {"half2", model::kHalf2},
                {"half3", model::kHalf3},
                {"half4", model::kHalf4}};
  for (const auto& t : kTypes)
    if (t.name == s) {
      type = t.type;
      return true;
    }
  return false;
}

bool OperationCode(std::string_view s, std::uint16_t& op) {
  static const struct {
    std::string_view name;
    std::uint16_t op;
  } kOps[] = {{"point_list", 1},           {"line_list", 2},         {"line_strip", 3},
              {"triangle_list", 4},        {"triangle_strip", 5},    {"triangle_fan", 6},
              {"line_list_adj", 0x42},     {"line_strip_adj", 0x43}, {"triangle_list_adj", 0x44},
              {"triangle_strip_adj", 0x45}};
  for (const auto& o : kOps)
    if (o.name == s) {
      op = o.op;
      return true;
    }
  return false;
}

class XmlReader {
 public:
  XmlReader(std::span<const std::uint8_t> bytes, Diagnostics& diag, const XmlReadOptions& options)
      : bytes_(bytes),
        options_(options),
        diag_(diag),
        doc_(true, tinyxml2::PRESERVE_WHITESPACE),
        batch_doc_(true, tinyxml2::PRESERVE_WHITESPACE) {}
  Result<model::Asset> Run();
  bool batched() const { return bulk_.has_value(); }

 private:
  // --- errors and attributes ---
  Status Error(const XMLElement* e, const std::string& message) const {
    return InvalidInput("<" + std::string(e->Name()) + ">: " + message,
                        "line " + std::to_string(Line(e)));
  }
  // Elements of a batch (see bulk.h) count their lines from the batch's first line.
  int Line(const XMLElement* e) const {
    return e->GetDocument() == &batch_doc_ ? e->GetLineNum() + batch_line_ - 1 : e->GetLineNum();
  }
  // The chunk cut out of `container` by the splitter, or nullptr (its children are in the DOM).
  const BulkChunk* ChunkOf(const XMLElement* container) const;
  // Visits the direct children of `container` named `child`, in order (the element passed to
  // `fn` lives until `fn` returns).
  Status ForEachChild(const XMLElement* container, const char* child,
                      const std::function<Status(const XMLElement*)>& fn);
  // Parses batch `b` of chunk `c` into batch_doc_, inside the chunk's container tags.
  Status ParseBatch(const BulkChunk& c, const BulkBatch& b);
  // Parses the chunks no ForEachChild visited: their XML must be well-formed all the same.
  Status ParseUnreadChunks();
  std::string Ns(const char* local) const { return prefix_ + local; }
  const XMLElement* Child(const XMLElement* e, const char* name) const {
    return e->FirstChildElement(name);
  }
  const XMLElement* NsChild(const XMLElement* e, const char* local) const {
    return ours_ ? e->FirstChildElement(Ns(local).c_str()) : nullptr;
  }
  const char* NsAttr(const XMLElement* e, const char* local) const {
    return ours_ ? e->Attribute(Ns(local).c_str()) : nullptr;
  }
  Status UInt(const XMLElement* e, const char* name, std::uint64_t max, std::uint64_t& v,
              bool required = true) const;
  template <typename T>
  Status UIntAs(const XMLElement* e, const char* name, T& v, bool required = true) const {
    std::uint64_t x = v;
    RETURN_IF_ERROR(UInt(e, name, std::numeric_limits<T>::max(), x, required));
    v = static_cast<T>(x);
    return Status::Ok();
  }
  Status Float(const XMLElement* e, const char* name, Float32& v, bool required = true) const;
  Status Bool(const XMLElement* e, const char* name, bool& v, bool fallback) const;
  Status String(const XMLElement* e, const char* name, std::string& v, bool required) const;
  Status Order(const XMLElement* e, std::vector<std::uint16_t>& order) const;
  Status TextUInts(const XMLElement* e, std::uint64_t max, std::vector<std::uint64_t>& out) const;
  Status TextIndices(const XMLElement* e, model::IndexBuffer& ib) const;

  // --- parts ---
  Status ReadGeometry(const XMLElement* g, model::VertexData& vd);
  Status ReadOgreLayout(const XMLElement* vb, std::uint16_t source, std::uint16_t& texcoord_set,
                        model::VertexData& vd, std::uint16_t& stride);
  Status ReadVertex(const XMLElement* vertex, const std::vector<const VertexElement*>& els,
                    std::uint8_t* out, std::uint16_t stride);
  Status ReadComponents(const XMLElement* e, const VertexElement& el, bool ogre_named,
                        std::uint8_t* out);
  Status ReadSubmesh(const XMLElement* s);
  Status ReadFaces(const XMLElement* s, model::SubMesh& sm);
  Status ReadBoneAssignments(const XMLElement* list, std::vector<model::BoneAssignment>& out);
  Status ReadLod(const XMLElement* lod);
  Status ReadEdgeLists(const XMLElement* lists);
  Status ReadPoses(const XMLElement* poses);
  Status ReadAnimations(const XMLElement* anims);
  Status ReadTarget(const XMLElement* e, std::uint16_t& target) const;
  Status ReadExtras(const XMLElement* root);
  Status CheckIndices(const XMLElement* e, const model::SubMesh& sm) const;

  std::span<const std::uint8_t> bytes_;
  XmlReadOptions options_;
  Diagnostics& diag_;
  tinyxml2::XMLDocument doc_;
  std::optional<BulkSplit> bulk_;
  tinyxml2::XMLDocument batch_doc_;  // reused for every batch
  std::string batch_text_;           // a batch inside its container's tags
  std::vector<bool> parsed_chunks_;  // per chunk of bulk_: visited by ForEachChild
  int batch_line_ = 1;
  bool ours_ = false;
  std::string prefix_;
  std::string ns_value_, ns_w_ = "w";  // "mp:value" and "mp:w" in our documents
  model::Asset asset_;
};

Status XmlReader::UInt(const XMLElement* e, const char* name, std::uint64_t max, std::uint64_t& v,
                       bool required) const {
  const char* s = e->Attribute(name);
  if (s == nullptr)
    return required ? Error(e, std::string("missing attribute ") + name) : Status::Ok();
  if (!ParseUInt(s, max, v))
    return Error(e, std::string("attribute ") + name + "=\"" + s +
                        "\" is not an integer from 0 to " + std::to_string(max));
  return Status::Ok();
}

Status XmlReader::Float(const XMLElement* e, const char* name, Float32& v, bool required) const {
  const char* s = e->Attribute(name);
  if (s == nullptr)
    return required ? Error(e, std::string("missing attribute ") + name) : Status::Ok();
  float f = 0;
  if (!ParseFloat(s, f))
    return Error(e, std::string("attribute ") + name + "=\"" + s + "\" is not a finite number");
  v = f;
  return Status::Ok();
}

Status XmlReader::Bool(const XMLElement* e, const char* name, bool& v, bool fallback) const {
  const char* s = e->Attribute(name);
  v = fallback;
  if (s == nullptr) return Status::Ok();
  if (!ParseBool(s, v))
    return Error(e, std::string("attribute ") + name + "=\"" + s + "\" is not true or false");
  return Status::Ok();
}

Status XmlReader::String(const XMLElement* e, const char* name, std::string& v,
                         bool required) const {
  const char* s = e->Attribute(name);
  if (s == nullptr) {
    if (required) return Error(e, std::string("missing attribute ") + name);
    return Status::Ok();
  }
  v = s;
  if (ours_) {
    std::string twin =
        std::string(name).find(':') == std::string::npos
            ? Ns(name) + "-hex"
            : prefix_ + std::string(name).substr(std::string(name).find(':') + 1) + "-hex";
    if (const char* hex = e->Attribute(twin.c_str())) {
      if (!FromHex(hex, v)) return Error(e, "attribute " + twin + " is not hexadecimal");
    }
  }
  return Status::Ok();
}

Status XmlReader::Order(const XMLElement* e, std::vector<std::uint16_t>& order) const {
  const char* s = NsAttr(e, "order");
  if (s == nullptr) return Status::Ok();
  std::string_view rest = s;
  for (std::string_view tok = NextToken(rest); !tok.empty(); tok = NextToken(rest)) {
    unsigned value = 0;
    auto r = std::from_chars(tok.data(), tok.data() + tok.size(), value, 16);
    if (r.ec != std::errc() || r.ptr != tok.data() + tok.size() || value > 0xFFFF)
      return Error(e, "mp:order holds '" + std::string(tok) + "', not a chunk id");
    order.push_back(static_cast<std::uint16_t>(value));
  }
  return Status::Ok();
}

Status XmlReader::TextUInts(const XMLElement* e, std::uint64_t max,
                            std::vector<std::uint64_t>& out) const {
  const char* text = e->GetText();
  std::string_view rest = text ? text : "";
  for (std::string_view tok = NextToken(rest); !tok.empty(); tok = NextToken(rest)) {
    std::uint64_t v = 0;
    if (!ParseUInt(tok, max, v))
      return Error(e, "'" + std::string(tok) + "' is not a valid integer");
    out.push_back(v);
  }
  return Status::Ok();
}

Status XmlReader::TextIndices(const XMLElement* e, model::IndexBuffer& ib) const {
  std::uint64_t count = 0;
  RETURN_IF_ERROR(UInt(e, "count", 0xFFFFFFFFu, count));
  RETURN_IF_ERROR(Bool(e, "use32bitindexes", ib.is_32bit, false));
  std::vector<std::uint64_t> values;
  RETURN_IF_ERROR(TextUInts(e, ib.is_32bit ? 0xFFFFFFFFu : 0xFFFFu, values));
  if (values.size() != count)
    return Error(e, "count=\"" + std::to_string(count) + "\" but " + std::to_string(values.size()) +
                        " indices");
  ib.indices.assign(values.begin(), values.end());
  return Status::Ok();
}

const BulkChunk* XmlReader::ChunkOf(const XMLElement* container) const {
  if (!bulk_ || container->GetDocument() != &doc_) return nullptr;
  unsigned index = 0;
  if (container->QueryUnsignedAttribute(kBulkAttribute, &index) != tinyxml2::XML_SUCCESS ||
      index >= bulk_->chunks.size())
    return nullptr;
  const BulkChunk& c = bulk_->chunks[index];
  // Only the element the splitter marked (a document cannot borrow another's content).
  if (c.container != container->Name() || c.line != container->GetLineNum()) return nullptr;
  return &c;
}

Status XmlReader::ForEachChild(const XMLElement* container, const char* child,
                               const std::function<Status(const XMLElement*)>& fn) {
  const BulkChunk* c = ChunkOf(container);
  if (c == nullptr) {
    for (const XMLElement* e = container->FirstChildElement(child); e;
         e = e->NextSiblingElement(child))
      RETURN_IF_ERROR(fn(e));
    return Status::Ok();
  }
  parsed_chunks_[static_cast<std::size_t>(c - bulk_->chunks.data())] = true;
  for (const BulkBatch& b : c->batches) {
    RETURN_IF_ERROR(ParseBatch(*c, b));
    for (const XMLElement* e = batch_doc_.RootElement()->FirstChildElement(child); e;
         e = e->NextSiblingElement(child))
      RETURN_IF_ERROR(fn(e));
  }
  batch_doc_.Clear();
  return Status::Ok();
}

Status XmlReader::ParseBatch(const BulkChunk& c, const BulkBatch& b) {
  batch_line_ = b.line;
  // Inside its container, as in the whole document: at a document's top level tinyxml2
  // stops without an error at a stray end tag (fuzz_ogre_xml found "</vertex>" in <faces>).
  // The container's tags add no newline, so line numbers stay right.
  batch_text_.assign("<").append(c.container).append(">");
  batch_text_.append(reinterpret_cast<const char*>(bytes_.data()) + b.begin, b.end - b.begin);
  // A sentinel after the container: content that closes the container early (tinyxml2
  // reads "< /faces>" as an end tag) leaves nodes between the two, and a stray end tag after
  // that, where tinyxml2 stops silently, leaves the sentinel unread.
  batch_text_.append("</").append(c.container).append("><meshpress-batch-end/>");
  if (batch_doc_.Parse(batch_text_.data(), batch_text_.size()) == tinyxml2::XML_SUCCESS) {
    const tinyxml2::XMLNode* next =
        batch_doc_.RootElement() ? batch_doc_.RootElement()->NextSibling() : nullptr;
    if (batch_doc_.RootElement() == batch_doc_.FirstChild() && next != nullptr &&
        next->ToElement() != nullptr && std::strcmp(next->Value(), "meshpress-batch-end") == 0 &&
        next->NextSibling() == nullptr)
      return Status::Ok();
    return InvalidInput("a batch's content leaves its <" + c.container + ">",
                        "line " + std::to_string(b.line));
  }
  std::string what = batch_doc_.ErrorStr() ? batch_doc_.ErrorStr() : "malformed XML";
  // tinyxml2 names its own (batch) line in the text; the location is the document's.
  return InvalidInput("malformed XML in a batch: " + what,
                      "line " + std::to_string(batch_doc_.ErrorLineNum() + b.line - 1));
}

Status XmlReader::ParseUnreadChunks() {
  if (!bulk_) return Status::Ok();
  for (std::size_t i = 0; i < bulk_->chunks.size(); ++i)
    if (!parsed_chunks_[i])
      for (const BulkBatch& b : bulk_->chunks[i].batches)
        RETURN_IF_ERROR(ParseBatch(bulk_->chunks[i], b));
  batch_doc_.Clear();
  return Status::Ok();
}

Result<model::Asset> XmlReader::Run() {
  if (bytes_.empty()) return InvalidInput("empty file: not an Ogre XML mesh", "line 1");
  // XML allows no NUL character; tinyxml2 would stop reading at one as if the file ended.
  if (const void* nul = std::memchr(bytes_.data(), 0, bytes_.size())) {
    const auto* at = static_cast<const std::uint8_t*>(nul);
    const std::size_t line = 1 + static_cast<std::size_t>(std::count(bytes_.data(), at, '\n'));
    return InvalidInput("a NUL byte, which XML does not allow (a UTF-16 or binary file?)",
                        "line " + std::to_string(line));
  }
  if (options_.bulk) bulk_ = SplitBulk(bytes_, options_.bulk_min_bytes, options_.bulk_batch_bytes);
  if (bulk_) parsed_chunks_.assign(bulk_->chunks.size(), false);
  const char* text = bulk_ ? bulk_->skeleton.data() : reinterpret_cast<const char*>(bytes_.data());
  const std::size_t size = bulk_ ? bulk_->skeleton.size() : bytes_.size();
  if (doc_.Parse(text, size) != tinyxml2::XML_SUCCESS) {
    std::string what = doc_.ErrorStr() ? doc_.ErrorStr() : "malformed XML";
    return InvalidInput("malformed XML: " + what, "line " + std::to_string(doc_.ErrorLineNum()));
  }
  const XMLElement* root = doc_.RootElement();
  if (root == nullptr || std::strcmp(root->Name(), "mesh") != 0)
    return InvalidInput(
        std::string("the root element is <") + (root ? root->Name() : "") + ">, not <mesh>",
        "line " + std::to_string(root ? root->GetLineNum() : 1));
  for (const XMLAttribute* a = root->FirstAttribute(); a; a = a->Next()) {
    std::string_view n = a->Name();
    if (n.starts_with("xmlns:") && kNamespace == a->Value()) {
      ours_ = true;
      prefix_ = std::string(n.substr(6)) + ":";
      ns_value_ = Ns("value");
      ns_w_ = Ns("w");
    }
  }
  asset_.source.format = "ogre-xml";
  if (ours_) {
    RETURN_IF_ERROR(String(root, Ns("version").c_str(), asset_.source.version, false));
    if (const char* endian = NsAttr(root, "endian")) {
      if (std::strcmp(endian, "big") == 0) {
        asset_.source.byte_order = ByteOrder::kBig;
      } else if (std::strcmp(endian, "little") != 0) {
        return Error(root, "mp:endian must be little or big");
      }
    }
    RETURN_IF_ERROR(Order(root, asset_.child_order));
  }
  if (const XMLElement* g = Child(root, "sharedgeometry")) {
    asset_.shared_geometry.emplace();
    RETURN_IF_ERROR(ReadGeometry(g, *asset_.shared_geometry));
  }
  if (const XMLElement* list = Child(root, "submeshes"))
    for (const XMLElement* s = list->FirstChildElement("submesh"); s;
         s = s->NextSiblingElement("submesh"))
      RETURN_IF_ERROR(ReadSubmesh(s));
  if (const XMLElement* link = Child(root, "skeletonlink")) {
    std::string name;
    RETURN_IF_ERROR(String(link, "name", name, true));
    asset_.skeleton = std::move(name);
  }
  asset_.skeletally_animated = asset_.skeleton.has_value();
  if (ours_)
    RETURN_IF_ERROR(Bool(root, Ns("skeletallyanimated").c_str(), asset_.skeletally_animated,
                         asset_.skeletally_animated));
  if (const XMLElement* list = Child(root, "boneassignments"))
    RETURN_IF_ERROR(ReadBoneAssignments(list, asset_.shared_bone_assignments));
  for (const model::BoneAssignment& ba : asset_.shared_bone_assignments)
    if (!asset_.shared_geometry || ba.vertex >= asset_.shared_geometry->vertex_count)
      return Error(Child(root, "boneassignments"), "bone assignment for vertex " +
                                                       std::to_string(ba.vertex) +
                                                       " beyond the shared geometry");
  if (const XMLElement* lod = Child(root, "levelofdetail")) RETURN_IF_ERROR(ReadLod(lod));
  const char* names_absent = NsAttr(root, "submeshnames");
  if (names_absent == nullptr || std::strcmp(names_absent, "absent") != 0) {
    auto& names = asset_.submesh_names.emplace();
    if (const XMLElement* list = Child(root, "submeshnames"))
      for (const XMLElement* n = list->FirstChildElement("submeshname"); n;
           n = n->NextSiblingElement("submeshname")) {
        model::SubMeshName& entry = names.emplace_back();
        RETURN_IF_ERROR(String(n, "name", entry.name, true));
        RETURN_IF_ERROR(UIntAs(n, "index", entry.index));
        if (entry.index >= asset_.submeshes.size())
          return Error(n, "index " + std::to_string(entry.index) + " names no submesh");
      }
  }
  if (const XMLElement* poses = Child(root, "poses")) RETURN_IF_ERROR(ReadPoses(poses));
  if (const XMLElement* anims = Child(root, "animations")) RETURN_IF_ERROR(ReadAnimations(anims));
  if (const XMLElement* ex = Child(root, "extremes")) {
    for (const XMLElement* s = ex->FirstChildElement("submesh_extremes"); s;
         s = s->NextSiblingElement("submesh_extremes")) {
      model::Extremes& e = asset_.extremes.emplace_back();
      RETURN_IF_ERROR(UIntAs(s, "index", e.submesh));
      if (e.submesh >= asset_.submeshes.size())
        return Error(s, "index " + std::to_string(e.submesh) + " names no submesh");
      for (const XMLElement* p = s->FirstChildElement("position"); p;
           p = p->NextSiblingElement("position"))
        for (const char* c : {"x", "y", "z"}) RETURN_IF_ERROR(Float(p, c, e.points.emplace_back()));
    }
  }
  RETURN_IF_ERROR(ReadExtras(root));
  // Whole-document parsing rejects malformed XML anywhere, also in a <faces> or
  // <vertexbuffer> the reader does not visit (fuzz_ogre_xml found a second <faces>).
  RETURN_IF_ERROR(ParseUnreadChunks());
  // A document without our bounds gets what OgreXMLConverter writes: the box of all
  // positions and the largest distance from the origin, no padding, in float arithmetic.
  if (!ours_ || !NsChild(root, "bounds")) {
    std::optional<model::Bounds> b =
        model::ComputeBounds(asset_, model::BoundsArithmetic::kOgreFloat);
    if (b) asset_.bounds = b;  // (none without positions)
  }
  return std::move(asset_);
}

Status XmlReader::ReadGeometry(const XMLElement* g, model::VertexData& vd) {
  RETURN_IF_ERROR(UIntAs(g, "vertexcount", vd.vertex_count));
  RETURN_IF_ERROR(Order(g, vd.child_order));
  const XMLElement* decl = NsChild(g, "declaration");
  if (decl != nullptr) {
    for (const XMLElement* e = decl->FirstChildElement(Ns("element").c_str()); e;
         e = e->NextSiblingElement(Ns("element").c_str())) {
      VertexElement& el = vd.elements.emplace_back();
      RETURN_IF_ERROR(UIntAs(e, "source", el.source));
      RETURN_IF_ERROR(UIntAs(e, "type", el.type));
      RETURN_IF_ERROR(UIntAs(e, "semantic", el.semantic));
      RETURN_IF_ERROR(UIntAs(e, "offset", el.offset));
      RETURN_IF_ERROR(UIntAs(e, "index", el.index));
      if (!model::TypeInfo(el.type).known())
        return Error(e, "unknown vertex element type " + std::to_string(el.type));
    }
  }
  std::uint16_t texcoord_set = 0;
  std::uint16_t ordinal = 0;
  for (const XMLElement* vb = g->FirstChildElement("vertexbuffer"); vb;
       vb = vb->NextSiblingElement("vertexbuffer"), ++ordinal) {
    model::VertexBuffer& b = vd.buffers.emplace_back();
    if (decl != nullptr) {
      RETURN_IF_ERROR(UIntAs(vb, Ns("source").c_str(), b.bind_index));
      RETURN_IF_ERROR(UIntAs(vb, Ns("stride").c_str(), b.vertex_size));
    } else {
      b.bind_index = ordinal;
      RETURN_IF_ERROR(ReadOgreLayout(vb, ordinal, texcoord_set, vd, b.vertex_size));
    }
    for (std::size_t i = 0; i + 1 < vd.buffers.size(); ++i)
      if (vd.buffers[i].bind_index == b.bind_index)
        return Error(vb, "second vertex buffer for source " + std::to_string(b.bind_index));
    std::vector<const VertexElement*> els;
    for (const VertexElement& e : vd.elements) {
      if (e.source != b.bind_index) continue;
      if (e.offset + std::size_t{model::TypeInfo(e.type).size} > b.vertex_size)
        return Error(vb, "element at offset " + std::to_string(e.offset) +
                             " does not fit the stride " + std::to_string(b.vertex_size));
      els.push_back(&e);
    }
    // Count first, so the buffer is allocated once and a wrong vertexcount is an error
    // before anything is decoded. Batched, the count comes with the decoding, and a
    // vertexcount that the content cannot hold (a <vertex/> takes 9 bytes) is not allocated.
    const BulkChunk* chunk = ChunkOf(vb);
    std::uint64_t vertices = 0;
    if (chunk == nullptr) {
      for (const XMLElement* v = vb->FirstChildElement("vertex"); v;
           v = v->NextSiblingElement("vertex"))
        ++vertices;
    } else {
      const std::size_t bytes = chunk->batches.back().end - chunk->batches.front().begin;
      vertices = vd.vertex_count <= bytes / 9 ? vd.vertex_count : bytes / 9 + 1;
    }
    if (vertices != vd.vertex_count)
      return Error(vb, "vertexcount=\"" + std::to_string(vd.vertex_count) + "\" but " +
                           std::to_string(vertices) + " <vertex> elements");
    b.data.assign(std::size_t{vd.vertex_count} * b.vertex_size, 0);
    std::uint8_t* out = b.data.data();
    std::uint8_t* const out_end = out + b.data.size();
    const std::uint16_t stride = b.vertex_size;
    std::uint64_t read_count = 0;
    Status read = ForEachChild(vb, "vertex", [&](const XMLElement* v) {
      if (++read_count > vd.vertex_count || out + stride > out_end)
        return Error(vb, "more <vertex> elements than vertexcount=\"" +
                             std::to_string(vd.vertex_count) + "\"");
      Status s = ReadVertex(v, els, out, stride);
      out += stride;
      return s;
    });
    if (!read.ok()) return read;
    if (read_count != vd.vertex_count)
      return Error(vb, "vertexcount=\"" + std::to_string(vd.vertex_count) + "\" but " +
                           std::to_string(read_count) + " <vertex> elements");
    if (!read.ok()) return read;
  }
  for (const VertexElement& e : vd.elements)
    if (vd.FindBuffer(e.source) == nullptr)
      return Error(decl ? decl : g, "vertex element for source " + std::to_string(e.source) +
                                        ", which has no <vertexbuffer>");
  return Status::Ok();
}

// Ogre's own layout for a buffer described by flags: position, normal, tangent, binormal,
// diffuse, specular, texture coordinates, tightly packed (ogre-mesh-format.md 6.4).
Status XmlReader::ReadOgreLayout(const XMLElement* vb, std::uint16_t source,
                                 std::uint16_t& texcoord_set, model::VertexData& vd,
                                 std::uint16_t& stride) {
  std::uint32_t offset = 0;
  auto add = [&](std::uint16_t type, std::uint16_t semantic, std::uint16_t index) {
    vd.elements.push_back({source, type, semantic, static_cast<std::uint16_t>(offset), index});
    offset += model::TypeInfo(type).size;
  };
  bool flag = false;
  RETURN_IF_ERROR(Bool(vb, "positions", flag, false));
  if (flag) add(model::kFloat3, model::kPosition, 0);
  RETURN_IF_ERROR(Bool(vb, "normals", flag, false));
  if (flag) add(model::kFloat3, model::kNormal, 0);
  RETURN_IF_ERROR(Bool(vb, "tangents", flag, false));
  if (flag) {
    std::uint64_t dims = 3;
    RETURN_IF_ERROR(UInt(vb, "tangent_dimensions", 4, dims, false));
    if (dims != 3 && dims != 4) return Error(vb, "tangent_dimensions must be 3 or 4");
    add(dims == 4 ? model::kFloat4 : model::kFloat3, model::kTangent, 0);
  }
  RETURN_IF_ERROR(Bool(vb, "binormals", flag, false));
  if (flag) add(model::kFloat3, model::kBinormal, 0);
  // Ogre 1.12 on Linux stores XML colours as packed ABGR (code 11).
  RETURN_IF_ERROR(Bool(vb, "colours_diffuse", flag, false));
  if (flag) add(model::kColourAbgr, model::kDiffuse, 0);
  RETURN_IF_ERROR(Bool(vb, "colours_specular", flag, false));
  if (flag) add(model::kColourAbgr, model::kSpecular, 0);
  std::uint64_t sets = 0;
  RETURN_IF_ERROR(UInt(vb, "texture_coords", 8, sets, false));
  for (std::uint64_t i = 0; i < sets; ++i) {
    std::string attr = "texture_coord_dimensions_" + std::to_string(i);
    const char* dims = vb->Attribute(attr.c_str());
    std::uint16_t type = model::kFloat2;
    if (dims != nullptr && !TexcoordType(dims, type))
      return Error(vb, attr + "=\"" + dims + "\" is not a texture coordinate type");
    add(type, model::kTexCoord, texcoord_set++);
  }
  if (offset > 0xFFFF) return Error(vb, "vertex too large");
  stride = static_cast<std::uint16_t>(offset);
  return Status::Ok();
}

Status XmlReader::ReadVertex(const XMLElement* vertex, const std::vector<const VertexElement*>& els,
                             std::uint8_t* out, std::uint16_t stride) {
  // (Most vertices have no attributes: skip the lookup then.)
  if (const char* raw = vertex->FirstAttribute() ? NsAttr(vertex, "bytes") : nullptr) {
    std::string bytes;
    if (!FromHex(raw, bytes) || bytes.size() != stride)
      return Error(vertex, "mp:bytes must hold " + std::to_string(stride) + " bytes in hex");
    std::memcpy(out, bytes.data(), stride);
    return Status::Ok();
  }
  // Children in order; each element takes the next unused child of its name.
  std::array<const XMLElement*, 32> kids{};
  std::size_t n = 0;
  for (const XMLElement* c = vertex->FirstChildElement(); c && n < kids.size();
       c = c->NextSiblingElement())
    kids[n++] = c;
  std::array<bool, 32> used{};
  bool seen[16] = {};
  const std::string& value_name = ns_value_;
  for (const VertexElement* e : els) {
    const char* name = OgreElementName(e->semantic);
    bool named = name != nullptr && (e->semantic == model::kTexCoord || !seen[e->semantic]);
    if (e->semantic < 16) seen[e->semantic] = true;
    const char* wanted = named ? name : value_name.c_str();
    const XMLElement* hit = nullptr;
    for (std::size_t i = 0; i < n && hit == nullptr; ++i)
      if (!used[i] && std::strcmp(kids[i]->Name(), wanted) == 0) {
        used[i] = true;
        hit = kids[i];
      }
    if (hit == nullptr)
      return Error(vertex, std::string("missing <") + (named ? name : value_name.c_str()) +
                               "> for " + std::string(model::SemanticName(e->semantic)));
    RETURN_IF_ERROR(ReadComponents(hit, *e, named, out + e->offset));
  }
  return Status::Ok();
}

Status XmlReader::ReadComponents(const XMLElement* x, const VertexElement& el, bool ogre_named,
                                 std::uint8_t* out) {
  const model::VertexTypeInfo& info = model::TypeInfo(el.type);
  std::array<double, 4> v = {0, 0, 0, 1};
  auto number = [&](std::string_view s, double& d) {
    if (IsFloatText(el.type)) {
      float f = 0;
      if (!ParseFloat(s, f)) return false;
      d = f;
      return true;
    }
    return ParseDouble(s, d);
  };
  auto list = [&](const char* attr, int want, int at_least) -> Status {
    const char* s = x->Attribute(attr);
    if (s == nullptr) return Error(x, std::string("missing attribute ") + attr);
    std::string_view rest = s;
    int k = 0;
    for (std::string_view tok = NextToken(rest); !tok.empty(); tok = NextToken(rest), ++k) {
      if (k >= want) return Error(x, std::string("too many values in ") + attr);
      if (!number(tok, v[k]))
        return Error(x, std::string(attr) + ": '" + std::string(tok) + "' is not a finite number");
    }
    if (k < at_least)
      return Error(x, std::string(attr) + " needs " + std::to_string(at_least) + " values");
    return Status::Ok();
  };
  const bool colour_semantic = el.semantic == model::kDiffuse || el.semantic == model::kSpecular;
  if (!ogre_named) {
    RETURN_IF_ERROR(list("v", info.components, info.components));
  } else if (colour_semantic || (el.semantic == model::kTexCoord && IsColourType(el.type))) {
    const char* attr = el.semantic == model::kTexCoord ? "u" : "value";
    if (IsColourType(el.type)) {
      v[3] = 1.0;  // "r g b" means opaque
      RETURN_IF_ERROR(list(attr, 4, 3));
    } else {
      RETURN_IF_ERROR(list(attr, info.components, info.components));
    }
  } else if (el.semantic == model::kTexCoord) {
    static const char* const kNames[4] = {"u", "v", "w", "x"};
    const double scale = TexcoordScale(el.type);
    // One pass over the attributes instead of a lookup per component (this is the hot loop
    // of big documents).
    const char* values[4] = {};
    for (const XMLAttribute* a = x->FirstAttribute(); a; a = a->Next()) {
      const char* n = a->Name();
      if (n[0] == 0 || n[1] != 0) continue;
      const int k = n[0] == 'u' ? 0 : n[0] == 'v' ? 1 : n[0] == 'w' ? 2 : n[0] == 'x' ? 3 : -1;
      if (k >= 0) values[k] = a->Value();
    }
    for (int k = 0; k < info.components; ++k) {
      const char* s = values[k];
      if (s == nullptr) return Error(x, std::string("missing attribute ") + kNames[k]);
      bool ok = scale == 1.0 ? number(s, v[k]) : ParseDouble(s, v[k]);
      if (!ok) return Error(x, std::string(kNames[k]) + "=\"" + s + "\" is not a finite number");
      if (scale != 1.0) v[k] = std::round(v[k] * scale);
    }
  } else {
    static const char* const kNames[4] = {"x", "y", "z", "w"};
    int ogre_components = (el.semantic == model::kTangent && info.components == 4) ? 4 : 3;
    const std::string& w = ns_w_;
    const char* values[4] = {};  // one pass over the attributes, as for texture coordinates
    for (const XMLAttribute* a = x->FirstAttribute(); a; a = a->Next()) {
      const char* n = a->Name();
      int k = -1;
      if (n[0] != 0 && n[1] == 0) k = n[0] == 'x' ? 0 : n[0] == 'y' ? 1 : n[0] == 'z' ? 2 : -1;
      if (k < 0 && info.components == 4 &&
          std::strcmp(n, ogre_components == 4 ? "w" : w.c_str()) == 0)
        k = 3;
      if (k >= 0) values[k] = a->Value();
    }
    for (int k = 0; k < info.components; ++k) {
      const char* name = k < ogre_components ? kNames[k] : w.c_str();
      const char* s = values[k];
      if (s == nullptr) return Error(x, std::string("missing attribute ") + name);
      if (!number(s, v[k]))
        return Error(x, std::string(name) + "=\"" + s + "\" is not a finite number");
    }
  }
  model::EncodeElement(el.type, v, out);
  return Status::Ok();
}

Status XmlReader::CheckIndices(const XMLElement* e, const model::SubMesh& sm) const {
  const model::VertexData* g = asset_.GeometryOf(sm);
  std::uint64_t count = g ? g->vertex_count : 0;
  for (std::uint32_t i : sm.index.indices) {
    if (i >= count)
      return Error(e, "index " + std::to_string(i) + " is beyond the " + std::to_string(count) +
                          " vertices");
    if (!sm.index.is_32bit && i > 0xFFFF)
      return Error(e, "index " + std::to_string(i) + " needs use32bitindexes=\"true\"");
  }
  return Status::Ok();
}

Status XmlReader::ReadSubmesh(const XMLElement* s) {
  model::SubMesh& sm = asset_.submeshes.emplace_back();
  if (s->Attribute("material") == nullptr)
    diag_.Note("material", "line " + std::to_string(s->GetLineNum()) +
                               ": submesh without material; its material name is empty");
  RETURN_IF_ERROR(String(s, "material", sm.material, false));
  RETURN_IF_ERROR(Bool(s, "usesharedvertices", sm.use_shared_vertices, false));
  RETURN_IF_ERROR(Bool(s, "use32bitindexes", sm.index.is_32bit, false));
  std::uint16_t op = model::kTriangleList;
  if (const char* name = s->Attribute("operationtype"))
    if (!OperationCode(name, op))
      return Error(s, std::string("unknown operationtype=\"") + name + "\"");
  sm.operation = op;
  if (const char* raw = NsAttr(s, "operation")) {
    if (std::strcmp(raw, "absent") == 0) {
      sm.operation.reset();
    } else {
      RETURN_IF_ERROR(UIntAs(s, Ns("operation").c_str(), op));
      sm.operation = op;
    }
  }
  RETURN_IF_ERROR(Order(s, sm.child_order));
  if (const XMLElement* g = Child(s, "geometry")) {
    if (sm.use_shared_vertices) return Error(g, "a submesh that uses shared vertices has geometry");
    sm.geometry.emplace();
    RETURN_IF_ERROR(ReadGeometry(g, *sm.geometry));
  } else if (!sm.use_shared_vertices) {
    return Error(s, "submesh has neither <geometry> nor usesharedvertices=\"true\"");
  } else if (!asset_.shared_geometry) {
    return Error(s, "usesharedvertices=\"true\" but there is no <sharedgeometry>");
  }
  RETURN_IF_ERROR(ReadFaces(s, sm));
  if (const XMLElement* textures = Child(s, "textures"))
    for (const XMLElement* t = textures->FirstChildElement("texture"); t;
         t = t->NextSiblingElement("texture")) {
      model::TextureAlias& ta = sm.texture_aliases.emplace_back();
      RETURN_IF_ERROR(String(t, "alias", ta.alias, true));
      RETURN_IF_ERROR(String(t, "name", ta.texture, true));
    }
  if (const XMLElement* list = Child(s, "boneassignments")) {
    RETURN_IF_ERROR(ReadBoneAssignments(list, sm.bone_assignments));
    const model::VertexData* g = asset_.GeometryOf(sm);
    for (const model::BoneAssignment& ba : sm.bone_assignments)
      if (g == nullptr || ba.vertex >= g->vertex_count)
        return Error(list, "bone assignment for vertex " + std::to_string(ba.vertex) +
                               " beyond the submesh's vertices");
  }
  auto text_list = [&](const char* local, auto& out, std::uint64_t max) -> Status {
    const XMLElement* e = NsChild(s, local);
    if (e == nullptr) return Status::Ok();
    std::vector<std::uint64_t> values;
    RETURN_IF_ERROR(TextUInts(e, max, values));
    out.assign(values.begin(), values.end());
    return Status::Ok();
  };
  RETURN_IF_ERROR(text_list("smoothinggroups", sm.smoothing_groups, 0xFFFFFFFFu));
  RETURN_IF_ERROR(text_list("faceflags", sm.face_flags, 0xFFFFu));
  return Status::Ok();
}

Status XmlReader::ReadFaces(const XMLElement* s, model::SubMesh& sm) {
  if (const XMLElement* raw = NsChild(s, "indices")) {
    bool wide = sm.index.is_32bit;
    RETURN_IF_ERROR(TextIndices(raw, sm.index));
    if (sm.index.is_32bit != wide)
      return Error(raw, "use32bitindexes disagrees with the submesh's");
    return CheckIndices(raw, sm);
  }
  const XMLElement* faces = Child(s, "faces");
  if (faces == nullptr) return Status::Ok();
  const std::uint16_t op = sm.operation_or_default();
  const bool strip = op == model::kTriangleStrip || op == model::kTriangleFan;
  int corners = op == model::kLineList ? 2 : 3;
  if (op != model::kTriangleList && !strip && op != model::kLineList)
    return Error(faces, "<faces> cannot describe operationtype " + model::OperationName(op));
  const BulkChunk* chunk = ChunkOf(faces);
  std::uint64_t count = 0;
  if (chunk == nullptr) {
    for (const XMLElement* f = faces->FirstChildElement("face"); f;
         f = f->NextSiblingElement("face"))
      ++count;
  } else {  // batched: counted while reading; reserve no more than the content can hold
    const std::size_t bytes = chunk->batches.back().end - chunk->batches.front().begin;
    RETURN_IF_ERROR(UInt(faces, "count", 0xFFFFFFFFu, count, false));
    count = std::min<std::uint64_t>(count, bytes / 7);
  }
  std::uint64_t stated = count;
  RETURN_IF_ERROR(UInt(faces, "count", 0xFFFFFFFFu, stated, false));
  if (chunk == nullptr && stated != count)
    return Error(faces, "count=\"" + std::to_string(stated) + "\" but " + std::to_string(count) +
                            " <face> elements");
  sm.index.indices.reserve(strip ? count + 2 : count * corners);
  static const char* const kNames[3] = {"v1", "v2", "v3"};
  bool first = true;
  std::uint64_t read_count = 0;
  Status read = ForEachChild(faces, "face", [&](const XMLElement* f) {
    int want = strip && !first ? 1 : corners;
    first = false;
    for (int k = 0; k < want; ++k) {
      std::uint64_t v = 0;
      Status st = UInt(f, kNames[k], 0xFFFFFFFFu, v);
      if (!st.ok()) return st;
      sm.index.indices.push_back(static_cast<std::uint32_t>(v));
    }
    ++read_count;
    return Status::Ok();
  });
  if (!read.ok()) return read;
  if (chunk != nullptr && faces->Attribute("count") && read_count != stated)
    return Error(faces, "count=\"" + std::to_string(stated) + "\" but " +
                            std::to_string(read_count) + " <face> elements");
  return CheckIndices(faces, sm);
}

Status XmlReader::ReadBoneAssignments(const XMLElement* list,
                                      std::vector<model::BoneAssignment>& out) {
  for (const XMLElement* e = list->FirstChildElement("vertexboneassignment"); e;
       e = e->NextSiblingElement("vertexboneassignment")) {
    model::BoneAssignment& ba = out.emplace_back();
    RETURN_IF_ERROR(UIntAs(e, "vertexindex", ba.vertex));
    RETURN_IF_ERROR(UIntAs(e, "boneindex", ba.bone));
    RETURN_IF_ERROR(Float(e, "weight", ba.weight));
  }
  return Status::Ok();
}

Status XmlReader::ReadLod(const XMLElement* e) {
  model::Lod& lod = asset_.lod.emplace();
  lod.layout = model::LodLayout::kV1_100;
  if (const char* layout = NsAttr(e, "layout")) {
    std::string_view l = layout;
    if (l == "1.8") {
      lod.layout = model::LodLayout::kV1_8;
    } else if (l == "1.4") {
      lod.layout = model::LodLayout::kV1_4;
    } else if (l != "1.100") {
      return Error(e, "mp:layout must be 1.100, 1.8 or 1.4");
    }
  }
  if (lod.layout != model::LodLayout::kV1_4) {
    std::string strategy = "distance_sphere";  // Ogre's default when the attribute is absent
    RETURN_IF_ERROR(String(e, "strategy", strategy, false));
    lod.strategy = std::move(strategy);
  }
  RETURN_IF_ERROR(UIntAs(e, "numlevels", lod.num_levels));
  if (ours_) RETURN_IF_ERROR(Bool(e, Ns("manualflag").c_str(), lod.manual_flag, false));
  for (const XMLElement* l = e->FirstChildElement(); l; l = l->NextSiblingElement()) {
    std::string_view name = l->Name();
    if (name != "lodmanual" && name != "lodgenerated") continue;
    model::LodLevel& level = lod.levels.emplace_back();
    level.manual = name == "lodmanual";
    if (NsAttr(l, "value")) {
      RETURN_IF_ERROR(Float(l, Ns("value").c_str(), level.value));
    } else if (l->Attribute("value") == nullptr && l->Attribute("fromdepthsquared")) {
      Float32 sq;
      RETURN_IF_ERROR(Float(l, "fromdepthsquared", sq));
      level.value = std::sqrt(static_cast<float>(sq));
    } else {
      RETURN_IF_ERROR(Float(l, "value", level.value));
    }
    if (level.manual) {
      RETURN_IF_ERROR(String(l, "meshname", level.manual_mesh_name, true));
      continue;
    }
    level.submeshes.resize(asset_.submeshes.size());
    for (std::size_t s = 0; s < asset_.submeshes.size(); ++s)
      level.submeshes[s].buffer.is_32bit = asset_.submeshes[s].index.is_32bit;
    for (const XMLElement* f = l->FirstChildElement("lodfacelist"); f;
         f = f->NextSiblingElement("lodfacelist")) {
      std::uint64_t s = 0, faces = 0;
      RETURN_IF_ERROR(UInt(f, "submeshindex", 0xFFFF, s));
      if (s >= asset_.submeshes.size()) return Error(f, "submeshindex names no submesh");
      RETURN_IF_ERROR(UInt(f, "numfaces", 0xFFFFFFFFu / 3, faces));
      model::LodSubmeshIndices& li = level.submeshes[s];
      std::uint64_t count = 0;
      for (const XMLElement* face = f->FirstChildElement("face"); face;
           face = face->NextSiblingElement("face"))
        ++count;
      if (count != faces)
        return Error(f, "numfaces=\"" + std::to_string(faces) + "\" but " + std::to_string(count) +
                            " <face> elements");
      li.index_count = static_cast<std::uint32_t>(faces * 3);
      if (const XMLElement* raw = NsChild(f, "indices")) {
        RETURN_IF_ERROR(TextIndices(raw, li.buffer));
      } else if (!NsAttr(f, "bufferref")) {
        li.buffer.indices.reserve(faces * 3);
        for (const XMLElement* face = f->FirstChildElement("face"); face;
             face = face->NextSiblingElement("face"))
          for (const char* c : {"v1", "v2", "v3"}) {
            std::uint64_t v = 0;
            RETURN_IF_ERROR(UInt(face, c, li.buffer.is_32bit ? 0xFFFFFFFFu : 0xFFFF, v));
            li.buffer.indices.push_back(static_cast<std::uint32_t>(v));
          }
      }
      if (ours_) {
        RETURN_IF_ERROR(UIntAs(f, Ns("indexcount").c_str(), li.index_count, false));
        RETURN_IF_ERROR(UIntAs(f, Ns("indexstart").c_str(), li.index_start, false));
        RETURN_IF_ERROR(UIntAs(f, Ns("bufferref").c_str(), li.buffer_ref, false));
        if (li.buffer_ref != model::LodSubmeshIndices::kOwnBuffer &&
            (li.buffer_ref < 1 || li.buffer_ref >= lod.levels.size()))
          return Error(f, "mp:bufferref must name an earlier level");
      }
    }
  }
  if (lod.levels.size() + 1 != std::max<std::size_t>(lod.num_levels, 1))
    return Error(e, "numlevels=\"" + std::to_string(lod.num_levels) + "\" but " +
                        std::to_string(lod.levels.size()) + " reduced levels");
  return Status::Ok();
}

Status XmlReader::ReadTarget(const XMLElement* e, std::uint16_t& target) const {
  const char* t = e->Attribute("target");
  if (t == nullptr) return Error(e, "missing attribute target");
  if (std::strcmp(t, "mesh") == 0) {
    target = 0;
    return Status::Ok();
  }
  if (std::strcmp(t, "submesh") != 0) return Error(e, "target must be mesh or submesh");
  std::uint64_t index = 0;
  RETURN_IF_ERROR(UInt(e, "index", 0xFFFE, index));
  if (index >= asset_.submeshes.size()) return Error(e, "index names no submesh");
  target = static_cast<std::uint16_t>(index + 1);
  return Status::Ok();
}

Status XmlReader::ReadPoses(const XMLElement* list) {
  auto& poses = asset_.poses.emplace();
  for (const XMLElement* p = list->FirstChildElement("pose"); p;
       p = p->NextSiblingElement("pose")) {
    model::Pose& pose = poses.emplace_back();
    RETURN_IF_ERROR(ReadTarget(p, pose.target));
    RETURN_IF_ERROR(String(p, "name", pose.name, false));
    const model::VertexData* g = asset_.TargetGeometry(pose.target);
    bool normals = false;
    for (const XMLElement* v = p->FirstChildElement("poseoffset"); v;
         v = v->NextSiblingElement("poseoffset")) {
      model::PoseVertex& pv = pose.vertices.emplace_back();
      RETURN_IF_ERROR(UIntAs(v, "index", pv.index));
      if (g == nullptr || pv.index >= g->vertex_count)
        return Error(v, "index " + std::to_string(pv.index) + " beyond the target's vertices");
      RETURN_IF_ERROR(Float(v, "x", pv.offset[0]));
      RETURN_IF_ERROR(Float(v, "y", pv.offset[1]));
      RETURN_IF_ERROR(Float(v, "z", pv.offset[2]));
      bool has = v->Attribute("nx") != nullptr;
      if (pose.vertices.size() > 1 && has != normals)
        return Error(v, "some offsets of this pose have normals (nx ny nz), others not");
      normals = has;
      if (has) {
        RETURN_IF_ERROR(Float(v, "nx", pv.normal[0]));
        RETURN_IF_ERROR(Float(v, "ny", pv.normal[1]));
        RETURN_IF_ERROR(Float(v, "nz", pv.normal[2]));
      }
    }
    pose.includes_normals = normals;
    if (const char* flag = NsAttr(p, "includesnormals")) {
      if (std::strcmp(flag, "absent") == 0) {
        if (normals) return Error(p, "normals in a pose marked without them");
        pose.includes_normals.reset();
      } else {
        bool b = false;
        RETURN_IF_ERROR(Bool(p, Ns("includesnormals").c_str(), b, false));
        pose.includes_normals = b;
      }
    }
  }
  return Status::Ok();
}

Status XmlReader::ReadAnimations(const XMLElement* list) {
  auto& anims = asset_.animations.emplace();
  for (const XMLElement* a = list->FirstChildElement("animation"); a;
       a = a->NextSiblingElement("animation")) {
    model::Animation& anim = anims.emplace_back();
    RETURN_IF_ERROR(String(a, "name", anim.name, true));
    RETURN_IF_ERROR(Float(a, "length", anim.length));
    if (const XMLElement* bi = Child(a, "baseinfo")) {
      model::AnimationBaseInfo& info = anim.base_info.emplace();
      RETURN_IF_ERROR(String(bi, "baseanimationname", info.base_animation, true));
      RETURN_IF_ERROR(Float(bi, "basekeyframetime", info.base_time));
    }
    const XMLElement* tracks = Child(a, "tracks");
    if (tracks == nullptr) continue;
    for (const XMLElement* t = tracks->FirstChildElement("track"); t;
         t = t->NextSiblingElement("track")) {
      model::AnimationTrack& track = anim.tracks.emplace_back();
      RETURN_IF_ERROR(ReadTarget(t, track.target));
      const char* type = t->Attribute("type");
      if (type == nullptr || (std::strcmp(type, "morph") != 0 && std::strcmp(type, "pose") != 0))
        return Error(t, "type must be morph or pose");
      track.type = std::strcmp(type, "pose") == 0 ? model::kPoseTrack : model::kMorphTrack;
      if (ours_) RETURN_IF_ERROR(UIntAs(t, Ns("type").c_str(), track.type, false));
      const model::VertexData* g = asset_.TargetGeometry(track.target);
      const XMLElement* keys = Child(t, "keyframes");
      if (keys == nullptr) continue;
      for (const XMLElement* k = keys->FirstChildElement("keyframe"); k;
           k = k->NextSiblingElement("keyframe")) {
        model::Keyframe& kf = track.keyframes.emplace_back();
        RETURN_IF_ERROR(Float(k, "time", kf.time));
        kf.kind = track.type == model::kPoseTrack ? model::kPoseKeyframeChunk
                                                  : model::kMorphKeyframeChunk;
        if (const char* kind = NsAttr(k, "kind"))
          kf.kind = std::strcmp(kind, "pose") == 0 ? model::kPoseKeyframeChunk
                                                   : model::kMorphKeyframeChunk;
        if (kf.kind == model::kPoseKeyframeChunk) {
          for (const XMLElement* r = k->FirstChildElement("poseref"); r;
               r = r->NextSiblingElement("poseref")) {
            model::PoseRef& ref = kf.pose_refs.emplace_back();
            RETURN_IF_ERROR(UIntAs(r, "poseindex", ref.pose_index));
            if (!asset_.poses || ref.pose_index >= asset_.poses->size())
              return Error(r, "poseindex names no pose");
            ref.influence = 1.0f;
            RETURN_IF_ERROR(Float(r, "influence", ref.influence, false));
          }
          continue;
        }
        bool normals = Child(k, "normal") != nullptr;
        std::uint64_t positions = 0;
        for (const XMLElement* c = k->FirstChildElement(); c; c = c->NextSiblingElement()) {
          std::string_view name = c->Name();
          if (name != "position" && name != "normal") continue;
          if (name == "position") ++positions;
          for (const char* axis : {"x", "y", "z"})
            RETURN_IF_ERROR(Float(c, axis, kf.morph.emplace_back()));
        }
        if (g == nullptr || positions != g->vertex_count)
          return Error(k, "morph keyframe has " + std::to_string(positions) +
                              " positions, its target " + std::to_string(g ? g->vertex_count : 0) +
                              " vertices");
        if (normals && kf.morph.size() != positions * 6)
          return Error(k, "morph keyframe needs a normal after every position");
        kf.includes_normals = normals;
        if (const char* flag = NsAttr(k, "includesnormals")) {
          if (std::strcmp(flag, "absent") == 0) {
            kf.includes_normals.reset();
          } else {
            bool b = false;
            RETURN_IF_ERROR(Bool(k, Ns("includesnormals").c_str(), b, false));
            kf.includes_normals = b;
          }
        }
      }
    }
  }
  return Status::Ok();
}

Status XmlReader::ReadEdgeLists(const XMLElement* list) {
  auto& lists = asset_.edge_lists.emplace();
  const std::string lod_name = Ns("edgelist"), tri_name = Ns("triangles"),
                    group_name = Ns("edgegroup");
  for (const XMLElement* e = list->FirstChildElement(lod_name.c_str()); e;
       e = e->NextSiblingElement(lod_name.c_str())) {
    model::EdgeListLod& lod = lists.emplace_back();
    RETURN_IF_ERROR(UIntAs(e, "lodindex", lod.lod_index));
    RETURN_IF_ERROR(Bool(e, "manual", lod.is_manual, false));
    if (e->Attribute("closed")) {
      bool closed = false;
      RETURN_IF_ERROR(Bool(e, "closed", closed, false));
      lod.is_closed = closed;
    }
    if (lod.is_manual) continue;
    if (const XMLElement* t = e->FirstChildElement(tri_name.c_str())) {
      std::uint64_t count = 0;
      RETURN_IF_ERROR(UInt(t, "count", 0xFFFFFFFFu, count));
      const char* text = t->GetText();
      std::string_view rest = text ? text : "";
      lod.triangles.reserve(std::min<std::uint64_t>(count, rest.size() / 24 + 1));
      for (std::uint64_t i = 0; i < count; ++i) {
        model::EdgeTriangle& tri = lod.triangles.emplace_back();
        std::uint32_t* ints[8] = {&tri.index_set,
                                  &tri.vertex_set,
                                  &tri.vert_index[0],
                                  &tri.vert_index[1],
                                  &tri.vert_index[2],
                                  &tri.shared_vert_index[0],
                                  &tri.shared_vert_index[1],
                                  &tri.shared_vert_index[2]};
        for (std::uint32_t* p : ints) {
          std::uint64_t v = 0;
          if (!ParseUInt(NextToken(rest), 0xFFFFFFFFu, v)) return Error(t, "bad edge triangle");
          *p = static_cast<std::uint32_t>(v);
        }
        for (Float32& f : tri.normal) {
          float x = 0;
          if (!ParseFloat(NextToken(rest), x)) return Error(t, "bad edge triangle normal");
          f = x;
        }
      }
      if (!NextToken(rest).empty()) return Error(t, "more edge triangles than count");
    }
    for (const XMLElement* g = e->FirstChildElement(group_name.c_str()); g;
         g = g->NextSiblingElement(group_name.c_str())) {
      model::EdgeGroup& group = lod.groups.emplace_back();
      RETURN_IF_ERROR(UIntAs(g, "vertexset", group.vertex_set));
      if (g->Attribute("tristart")) {
        std::uint32_t v = 0;
        RETURN_IF_ERROR(UIntAs(g, "tristart", v));
        group.tri_start = v;
      }
      if (g->Attribute("tricount")) {
        std::uint32_t v = 0;
        RETURN_IF_ERROR(UIntAs(g, "tricount", v));
        group.tri_count = v;
      }
      std::vector<std::uint64_t> values;
      std::uint64_t count = 0;
      RETURN_IF_ERROR(UInt(g, "count", 0xFFFFFFFFu, count));
      RETURN_IF_ERROR(TextUInts(g, 0xFFFFFFFFu, values));
      if (values.size() != count * 7) return Error(g, "edge group needs 7 numbers per edge");
      group.edges.resize(count);
      for (std::size_t i = 0; i < count; ++i) {
        const std::uint64_t* v = &values[i * 7];
        model::Edge& edge = group.edges[i];
        edge.tri_index[0] = static_cast<std::uint32_t>(v[0]);
        edge.tri_index[1] = static_cast<std::uint32_t>(v[1]);
        edge.vert_index[0] = static_cast<std::uint32_t>(v[2]);
        edge.vert_index[1] = static_cast<std::uint32_t>(v[3]);
        edge.shared_vert_index[0] = static_cast<std::uint32_t>(v[4]);
        edge.shared_vert_index[1] = static_cast<std::uint32_t>(v[5]);
        if (v[6] > 1) return Error(g, "degenerate flag must be 0 or 1");
        edge.degenerate = v[6] != 0;
      }
    }
  }
  return Status::Ok();
}

Status XmlReader::ReadExtras(const XMLElement* root) {
  if (!ours_) return Status::Ok();
  if (const XMLElement* b = NsChild(root, "bounds")) {
    model::Bounds& bd = asset_.bounds.emplace();
    RETURN_IF_ERROR(Float(b, "minx", bd.min[0]));
    RETURN_IF_ERROR(Float(b, "miny", bd.min[1]));
    RETURN_IF_ERROR(Float(b, "minz", bd.min[2]));
    RETURN_IF_ERROR(Float(b, "maxx", bd.max[0]));
    RETURN_IF_ERROR(Float(b, "maxy", bd.max[1]));
    RETURN_IF_ERROR(Float(b, "maxz", bd.max[2]));
    RETURN_IF_ERROR(Float(b, "radius", bd.radius));
  }
  if (const XMLElement* e = NsChild(root, "edgelists")) RETURN_IF_ERROR(ReadEdgeLists(e));
  if (const XMLElement* list = NsChild(root, "materials"))
    for (const XMLElement* m = list->FirstChildElement(Ns("material").c_str()); m;
         m = m->NextSiblingElement(Ns("material").c_str())) {
      model::EmbeddedMaterial& mat = asset_.materials.emplace_back();
      RETURN_IF_ERROR(String(m, "name", mat.name, true));
      auto colour = [&](const char* name, std::optional<std::array<Float32, 3>>& out) -> Status {
        const char* s = m->Attribute(name);
        if (s == nullptr) return Status::Ok();
        std::string_view rest = s;
        auto& c = out.emplace();
        for (Float32& f : c) {
          float x = 0;
          if (!ParseFloat(NextToken(rest), x)) return Error(m, std::string(name) + " needs r g b");
          f = x;
        }
        return Status::Ok();
      };
      RETURN_IF_ERROR(colour("ambient", mat.ambient));
      RETURN_IF_ERROR(colour("diffuse", mat.diffuse));
      RETURN_IF_ERROR(colour("specular", mat.specular));
      if (m->Attribute("texture")) {
        std::string t;
        RETURN_IF_ERROR(String(m, "texture", t, true));
        mat.texture = std::move(t);
      }
    }
  for (const XMLElement* c = root->FirstChildElement(Ns("chunk").c_str()); c;
       c = c->NextSiblingElement(Ns("chunk").c_str())) {
    model::OpaqueChunk& chunk = asset_.opaque_chunks.emplace_back();
    RETURN_IF_ERROR(UIntAs(c, "id", chunk.id));
    std::string bytes;
    if (!FromHex(c->GetText() ? c->GetText() : "", bytes) || bytes.size() < 6)
      return Error(c, "chunk bytes must be hexadecimal, header included");
    chunk.bytes.assign(bytes.begin(), bytes.end());
  }
  if (const XMLElement* t = NsChild(root, "trailing")) {
    std::string bytes;
    if (!FromHex(t->GetText() ? t->GetText() : "", bytes)) return Error(t, "not hexadecimal");
    asset_.trailing_bytes.assign(bytes.begin(), bytes.end());
  }
  return Status::Ok();
}

}  // namespace

Result<model::Asset> Read(std::span<const std::uint8_t> bytes, Diagnostics& diag,
                          const XmlReadOptions& options) {
  if (options.bulk) {
    // Batched first; on any error, the whole document again, so that what is reported is
    // always what whole-document parsing reports (bulk.h).
    Diagnostics batched_diag;
    XmlReader reader(bytes, batched_diag, options);
    Result<model::Asset> r = reader.Run();
    if (r.ok() || !reader.batched()) {
      for (const Warning& w : batched_diag.warnings())
        w.loss ? diag.Warn(w.part, w.message) : diag.Note(w.part, w.message);
      return r;
    }
  }
  XmlReadOptions whole = options;
  whole.bulk = false;
  XmlReader reader(bytes, diag, whole);
  return reader.Run();
}

}  // namespace meshpress::formats::ogre_xml
