// SPDX-License-Identifier: GPL-3.0-or-later
// libFuzzer target for the skeleton readers: an input starting with '<' goes to the
// .skeleton.xml reader, any other to the binary .skeleton reader (both ways of reading
// lengths). Every input is rejected with a location or read, and the XML reader's fast path
// reads every input as its tinyxml2 path does; what is read is written back: a binary file
// comes back byte-identical (also through our XML), and every writer's output reads back to
// the same Skeleton.
#include <cstdint>
#include <cstdio>
#include <cstdlib>

#include "formats/ogre_skeleton/internal.h"
#include "formats/ogre_skeleton/ogre_skeleton.h"
#include "formats/ogre_xml/ogre_xml.h"

namespace {

namespace os = meshpress::formats::ogre_skeleton;
namespace ox = meshpress::formats::ogre_xml;
using meshpress::Diagnostics;
using meshpress::Result;
using meshpress::model::Skeleton;

[[noreturn]] void Fail(const char* what, const meshpress::Status& status = {}) {
  std::fprintf(stderr, "%s %s\n", what, status.ToString().c_str());
  std::abort();
}

Result<Skeleton> ReadBinary(std::span<const std::uint8_t> bytes, bool ignore_lengths) {
  Diagnostics diag;
  os::ReadOptions o;
  o.ignore_lengths = ignore_lengths;
  return os::Read(bytes, diag, o);
}

// What two readings of the same skeleton may differ in: the format that read it, an unknown
// version (written as v1.80) and a chunk order that is Ogre's anyway.
Skeleton Comparable(Skeleton s) {
  s.source.format.clear();
  const char* version = os::FindVersionByHeader(s.source.version);
  if (version == nullptr) s.source.version = version = meshpress::model::kSkeletonVersion180;
  if (s.chunk_order == meshpress::model::CanonicalSkeletonOrder(s)) s.chunk_order.clear();
  return s;
}

// Our XML of `s` (when it is written without a loss) reads back as `s`; gives the reading.
std::optional<Skeleton> ThroughXml(const Skeleton& s) {
  Diagnostics diag;
  Result<std::vector<std::uint8_t>> xml = ox::WriteSkeleton(s, diag);
  if (!xml.ok() || diag.HasLoss()) return std::nullopt;
  Diagnostics rdiag;
  Result<Skeleton> back = ox::ReadSkeleton(*xml, rdiag);
  if (!back.ok()) Fail("our own XML does not read back:", back.status());
  if (!(Comparable(*back) == Comparable(s))) Fail("the XML round trip changed the skeleton");
  return std::move(back).value();
}

// Writing `s` as a .skeleton (own version and byte order) and reading it back gives `s`;
// gives the bytes (none when the writer refuses the skeleton or names a loss).
std::optional<std::vector<std::uint8_t>> ThroughBinary(const Skeleton& s) {
  Diagnostics diag;
  Result<std::vector<std::uint8_t>> bytes = os::Write(s, {}, diag);
  if (!bytes.ok()) {
    if (bytes.status().code() != meshpress::ErrorCode::kProcessing)
      Fail("the writer fails:", bytes.status());
    return std::nullopt;  // more than 256 bones, a name with a line feed...
  }
  if (diag.HasLoss()) return std::nullopt;
  Result<Skeleton> back = ReadBinary(*bytes, true);
  if (!back.ok()) Fail("our own .skeleton does not read back:", back.status());
  if (!(Comparable(*back) == Comparable(s))) Fail("the .skeleton round trip changed the skeleton");
  return std::move(bytes).value();
}

void FuzzXml(std::span<const std::uint8_t> data) {
  Diagnostics diag;
  Result<Skeleton> s = ox::ReadSkeleton(data, diag);
  // The fast path (our scanner's tree) reads every document as the tinyxml2 path does: the
  // same skeleton, diagnostics and error.
  Diagnostics tiny_diag;
  ox::SkeletonXmlReadOptions tiny_only;
  tiny_only.fast_path = false;
  const Result<Skeleton> tiny = ox::ReadSkeleton(data, tiny_diag, tiny_only);
  if (s.ok() != tiny.ok()) Fail("the fast path and tinyxml2 disagree on success:", tiny.status());
  if (s.ok() && !(*s == *tiny)) Fail("the fast path reads another skeleton than tinyxml2");
  if (!s.ok() && s.status().ToString() != tiny.status().ToString())
    Fail("the fast path's error is not tinyxml2's:", s.status());
  if (!(diag.warnings() == tiny_diag.warnings()))
    Fail("the fast path's diagnostics are not tinyxml2's");
  if (!s.ok()) {
    if (s.status().code() == meshpress::ErrorCode::kInvalidInput &&
        s.status().location().rfind("line ", 0) != 0)
      Fail("an XML error without its line:", s.status());
    return;
  }
  ThroughXml(*s);
  ThroughBinary(*s);
}

void FuzzBinary(std::span<const std::uint8_t> data) {
  Result<Skeleton> exact = ReadBinary(data, false);
  Result<Skeleton> lenient = ReadBinary(data, true);
  for (const Result<Skeleton>* r : {&exact, &lenient})
    if (!r->ok() &&
        (r->status().location().rfind("offset 0x", 0) != 0 || r->status().message().empty()))
      Fail("an error without its offset:", r->status());
  // Exact lengths are a special case of lengths read as Ogre does.
  if (exact.ok() && (!lenient.ok() || !(*exact == *lenient)))
    Fail("ignore_lengths reads an exact file differently:", lenient.status());
  if (!lenient.ok()) return;
  std::optional<std::vector<std::uint8_t>> out = ThroughBinary(*lenient);
  if (!out) return;
  if (*out != std::vector<std::uint8_t>(data.begin(), data.end()))
    Fail("the rewrite is not byte-identical");
  // The other byte order holds the same skeleton (kept unknown chunks cannot be swapped).
  if (lenient->opaque_chunks.empty()) {
    Diagnostics diag;
    os::WriteOptions o;
    o.byte_order = lenient->source.byte_order == meshpress::ByteOrder::kBig
                       ? meshpress::ByteOrder::kLittle
                       : meshpress::ByteOrder::kBig;
    Result<std::vector<std::uint8_t>> swapped = os::Write(*lenient, o, diag);
    if (!swapped.ok()) Fail("the other byte order fails:", swapped.status());
    Result<Skeleton> back = ReadBinary(*swapped, true);
    if (!back.ok()) Fail("the other byte order does not read back:", back.status());
    back->source.byte_order = lenient->source.byte_order;
    if (!(*back == *lenient)) Fail("the other byte order changed the skeleton");
  }
  // .skeleton -> .skeleton.xml -> .skeleton is byte-identical.
  if (std::optional<Skeleton> x = ThroughXml(*lenient)) {
    Diagnostics diag;
    Result<std::vector<std::uint8_t>> again = os::Write(*x, {}, diag);
    if (!again.ok() || *again != *out) Fail("the XML round trip changed the bytes", again.status());
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  std::span<const std::uint8_t> in(data, size);
  if (size > 0 && data[0] == '<')
    FuzzXml(in);
  else
    FuzzBinary(in);
  return 0;
}
