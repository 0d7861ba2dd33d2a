// SPDX-License-Identifier: GPL-3.0-or-later
// A program outside the tree, built against an installed meshpress: read, optimize, write .glb.
#include <cstdio>
#include <string>

#include "formats/registry.h"
#include "src/base/file_io.h"
#include "src/merge/merge.h"

namespace {

int Fail(const meshpress::Status& status) {
  std::fprintf(stderr, "consumer: %s\n", status.ToString().c_str());
  return 2;
}

}  // namespace

int main(int argc, char** argv) {
  using namespace meshpress;
  if (argc != 3) {
    std::fprintf(stderr, "usage: %s IN OUT.glb\n", argv[0]);
    return 1;
  }
  const std::string in = argv[1], out = argv[2];
  Diagnostics diag;
  Result<FileBytes> file = FileBytes::Open(in);
  if (!file.ok()) return Fail(file.status());
  Result<model::Asset> asset = formats::ReadAsset(in, file->bytes(), diag);
  if (!asset.ok()) return Fail(asset.status());
  Result<merge::MergeReport> report = merge::Optimize(*asset, merge::MergeOptions{}, diag);
  if (!report.ok()) return Fail(report.status());
  const formats::Format* glb = formats::FindFormatByPath(out);
  if (glb == nullptr || glb->write == nullptr)
    return Fail({ErrorCode::kUnsupported, "no writer for " + out});
  Result<std::vector<std::uint8_t>> bytes =
      formats::WriteToMemory(*glb, *asset, formats::WriteOptions{}, diag);
  if (!bytes.ok()) return Fail(bytes.status());
  if (Status written = WriteFileAtomic(out, *bytes); !written.ok()) return Fail(written);
  std::printf("%s: %llu -> %llu triangles, %zu bytes\n", out.c_str(),
              static_cast<unsigned long long>(report->triangles_before),
              static_cast<unsigned long long>(report->triangles_after), bytes->size());
  return 0;
}
