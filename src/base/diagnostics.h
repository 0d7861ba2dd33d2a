// SPDX-License-Identifier: GPL-3.0-or-later
// The warnings sink: readers and writers report what they could not keep, callers decide.
#pragma once

#include <string>
#include <vector>

namespace meshpress {

// One warning. `part` names the piece of the Asset that is affected ("lod", "edge_lists",
// "pose_normals", ...) so that tests and --strict can reason about it; `message` is for people.
// A warning is a loss (something of the input is not in the output: --strict refuses it) or
// a note (worth knowing, nothing lost: unknown chunks kept, wrong lengths in old files).
struct Warning {
  std::string part;
  std::string message;
  bool loss = true;
  bool operator==(const Warning&) const = default;
};

class Diagnostics {
 public:
  void Warn(std::string part, std::string message) {
    warnings_.push_back({std::move(part), std::move(message), true});
  }
  void Note(std::string part, std::string message) {
    warnings_.push_back({std::move(part), std::move(message), false});
  }
  bool HasLoss() const {
    for (const Warning& w : warnings_)
      if (w.loss) return true;
    return false;
  }
  const std::vector<Warning>& warnings() const { return warnings_; }
  bool empty() const { return warnings_.empty(); }
  // True when some warning names `part`.
  bool Names(const std::string& part) const {
    for (const Warning& w : warnings_)
      if (w.part == part) return true;
    return false;
  }
  void Clear() { warnings_.clear(); }

 private:
  std::vector<Warning> warnings_;
};

}  // namespace meshpress
