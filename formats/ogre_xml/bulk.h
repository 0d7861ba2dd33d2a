// SPDX-License-Identifier: GPL-3.0-or-later
// Bulk elements of an Ogre XML document (<vertexbuffer>, <faces>) parsed in batches.
//
// tinyxml2 builds a DOM of the whole document; for a 17 MB mesh that is ~150 MB of fresh
// memory, and on these machines page faults, not parsing, are then most of the time. So
// the reader parses a skeleton: the document with the content of each bulk element cut
// out (its newlines kept, so every line number stays right) and an attribute naming the
// cut. The content is then handed to tinyxml2 in batches of whole child elements, each
// parsed into one reused XMLDocument, so memory stays bounded by a batch.
//
// The splitter does not parse the content. Outside bulk elements it scans tags (comments,
// CDATA, processing instructions, declarations and quoted attribute values included) to find
// them; a bulk element's content ends at the first "</name" and its batches end before a
// child's start tag ("<vertex", "<face"), both found with memmem. A cut that falls inside a
// comment, CDATA or a nested element of the child's name leaves a batch malformed, which
// tinyxml2 rejects; the reader then reads the whole document without batches (as it does
// on any error in batched mode), so results and error messages are always those of
// whole-document parsing.
#pragma once

#include <cstddef>
#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <vector>

namespace meshpress::formats::ogre_xml {

// The attribute the skeleton gives each cut element: its chunk index.
inline constexpr const char* kBulkAttribute = "meshpress-bulk-chunk";

struct BulkBatch {
  std::size_t begin = 0, end = 0;  // byte range in the original document
  int line = 1;                    // line of `begin`
};

struct BulkChunk {
  std::string container;           // "vertexbuffer" or "faces"
  int line = 1;                    // line of the container's start tag ('<')
  std::vector<BulkBatch> batches;  // the content, cut before child start tags
};

struct BulkSplit {
  std::string skeleton;  // the document with chunk contents cut out
  std::vector<BulkChunk> chunks;
};

// Splits `doc` (nullopt: smaller than `min_bytes`, no bulk element, or something unexpected;
// parse it whole). `batch_bytes` is the size a batch grows to before the next child starts
// a new one.
std::optional<BulkSplit> SplitBulk(std::span<const std::uint8_t> doc, std::size_t min_bytes,
                                   std::size_t batch_bytes);

}  // namespace meshpress::formats::ogre_xml
