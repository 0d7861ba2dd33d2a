// SPDX-License-Identifier: GPL-3.0-or-later
// The resolver's rules: exact, letter case, backslashes, base name.
#include "tools/pipeline/resolve.h"

#include <algorithm>
#include <string>
#include <system_error>

namespace meshpress::pipeline {
namespace {

namespace fs = std::filesystem;

bool EqualIgnoringCase(std::string_view a, std::string_view b) {
  auto lower = [](char c) { return c >= 'A' && c <= 'Z' ? static_cast<char>(c - 'A' + 'a') : c; };
  return a.size() == b.size() && std::equal(a.begin(), a.end(), b.begin(),
                                            [&](char x, char y) { return lower(x) == lower(y); });
}

bool IsFile(const fs::path& p) {
  std::error_code ec;
  return fs::is_regular_file(p, ec);
}

bool IsFolder(const fs::path& p) {
  std::error_code ec;
  return fs::is_directory(p, ec);
}

// `relative` under `folder`, each component matched ignoring letter case where no entry has
// it exactly (several candidates: the first by byte order, so the answer does not depend on
// the order a folder lists its entries in).
std::optional<fs::path> FindIgnoringCase(const fs::path& folder, const fs::path& relative) {
  fs::path at = folder;
  std::vector<fs::path> parts(relative.begin(), relative.end());
  for (std::size_t i = 0; i < parts.size(); ++i) {
    const bool last = i + 1 == parts.size();
    auto fits = [&](const fs::path& p) { return last ? IsFile(p) : IsFolder(p); };
    if (fits(at / parts[i])) {
      at /= parts[i];
      continue;
    }
    const std::string want = parts[i].string();
    std::optional<std::string> best;
    std::error_code ec;
    for (fs::directory_iterator it(at.empty() ? fs::path(".") : at, ec), end; !ec && it != end;
         it.increment(ec)) {
      std::string entry = it->path().filename().string();
      if (EqualIgnoringCase(entry, want) && fits(at / entry) && (!best || entry < *best))
        best = std::move(entry);
    }
    if (!best) return std::nullopt;
    at /= *best;
  }
  return at;
}

// A relative name that stays inside the folder it is looked up in.
bool StaysInside(const fs::path& p) {
  if (p.empty() || p.has_root_path()) return false;
  return std::none_of(p.begin(), p.end(), [](const fs::path& c) { return c == ".."; });
}

}  // namespace

std::optional<Found> Resolver::Find(std::string_view name) const {
  struct Candidate {
    fs::path relative;
    model::Resolution resolution;
  };
  const std::string written(name);
  std::string slashed = written;
  std::replace(slashed.begin(), slashed.end(), '\\', '/');
  const bool backslashes = slashed != written;
  std::vector<Candidate> candidates;
  if (StaysInside(written)) candidates.push_back({written, {}});
  if (backslashes && StaysInside(slashed)) candidates.push_back({slashed, {.backslashes = true}});
  const fs::path base = fs::path(slashed).filename();
  if (base != fs::path(slashed) && StaysInside(base))
    candidates.push_back({base, {.backslashes = backslashes, .base_name = true}});

  for (const Candidate& c : candidates) {
    for (const fs::path& folder : folders_)
      if (IsFile(folder / c.relative)) return Found{folder / c.relative, c.resolution};
    for (const fs::path& folder : folders_)
      if (std::optional<fs::path> p = FindIgnoringCase(folder, c.relative)) {
        Found f{*p, c.resolution};
        f.resolution.letter_case = *p != folder / c.relative;
        return f;
      }
  }
  return std::nullopt;
}

}  // namespace meshpress::pipeline
