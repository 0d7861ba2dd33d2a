// SPDX-License-Identifier: GPL-3.0-or-later
// The Ogre XML (.mesh.xml) plug-in: Ogre's dialect both ways, plus meshpress extras in the
// namespace kNamespace that Ogre's tools ignore, so that binary -> XML -> binary is exact.
// The extras are documented in FORMAT.md beside this file.
#pragma once

#include <cstddef>
#include <cstdint>
#include <span>
#include <string_view>
#include <vector>

#include "src/base/diagnostics.h"
#include "src/base/output.h"
#include "src/base/status.h"
#include "src/model/asset.h"
#include "src/model/skeleton.h"

namespace meshpress::formats::ogre_xml {

inline constexpr std::string_view kNamespace = "urn:meshpress:ogre-xml:1";

// Parses a .mesh.xml document. Errors (kInvalidInput) carry "line N". XML written by Ogre or
// an exporter becomes the Asset OgreXMLConverter would build (see FORMAT.md, "Reading Ogre's
// dialect"); XML written by us becomes exactly the Asset it was written from.
//
// Documents of at least `bulk_min_bytes` have their <vertexbuffer> and <faces> contents
// parsed in batches of about `bulk_batch_bytes` (bulk.h): same result, same errors, bounded
// memory. The defaults are what `convert` uses; tests lower them to exercise batching.
struct XmlReadOptions {
  std::size_t bulk_min_bytes = 1 << 20;
  std::size_t bulk_batch_bytes = 256 * 1024;
  bool bulk = true;
};
Result<model::Asset> Read(std::span<const std::uint8_t> bytes, Diagnostics& diag,
                          const XmlReadOptions& options = {});

// Writes `asset` as XML: Ogre's elements and attributes for everything Ogre's dialect can
// say, namespaced extras for the rest. Floats use the shortest text that reads back to the
// same bits. The text goes into `out` 64 KB at a time; the second form gives it in memory.
Status Write(const model::Asset& asset, Diagnostics& diag, ByteOutput& out);
Result<std::vector<std::uint8_t>> Write(const model::Asset& asset, Diagnostics& diag);

// 100 for an XML document whose root element is <mesh>, 0 otherwise.
int Probe(std::span<const std::uint8_t> head);

// --- .skeleton.xml (ogre-skeleton-format.md section 4) ---------------------------------------

// Parses a .skeleton.xml document. Errors (kInvalidInput) carry "line N". Ogre's and
// exporters' documents become the Skeleton OgreXMLConverter would build from them (by its
// rules of 4.3, clear errors where it would guess); documents we wrote (with the extension
// attributes of 4.7) become exactly the Skeleton they were written from. model::CheckSkeleton
// applies as for the binary reader.
//
// Documents in a strict subset of XML 1.0 (skeleton_scan.h: what our writer and
// OgreXMLConverter write) are read from a compact tree of our own scanner; every other
// document, and every one that does not read, through tinyxml2, so results and errors are
// always tinyxml2's. `fast_path = false` reads through tinyxml2 only (tests, the fuzzer).
struct SkeletonXmlReadOptions {
  bool fast_path = true;
  // When set: whether the fast path gave the result.
  bool* used_fast_path = nullptr;
};
Result<model::Skeleton> ReadSkeleton(std::span<const std::uint8_t> bytes, Diagnostics& diag,
                                     const SkeletonXmlReadOptions& options = {});

// Writes `skeleton` in Ogre's dialect, which OgreXMLConverter reads, with the exact values in
// namespaced extension attributes (never extension elements inside <bones> or
// <bonehierarchy>), so that .skeleton -> .skeleton.xml -> .skeleton is byte-identical. As
// for Write, into `out` or in memory.
Status WriteSkeleton(const model::Skeleton& skeleton, Diagnostics& diag, ByteOutput& out);
Result<std::vector<std::uint8_t>> WriteSkeleton(const model::Skeleton& skeleton, Diagnostics& diag);

// 100 for an XML document whose root element is <skeleton>, 0 otherwise.
int ProbeSkeleton(std::span<const std::uint8_t> head);

}  // namespace meshpress::formats::ogre_xml
