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
// The splitter is a tag scanner, not a parser: it knows comments, CDATA, processing
// instructions, declarations and quoted attribute values, counts the containers' direct
// children and finds batch boundaries between them. Whenever the document does something it
// does not expect (an unterminated construct, a mismatched end tag inside a bulk element),
// it gives up and the reader parses the whole document as before, so tinyxml2 still reports
// every malformation with its line.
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
  std::uint64_t children = 0;      // direct children named as the container expects
  std::vector<BulkBatch> batches;  // whole direct children, in order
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
