// SPDX-License-Identifier: GPL-3.0-or-later
// The .skeleton writer: Ogre's chunk layout and lengths (Appendix A), the file's own where kept.
#include <array>
#include <string>

#include "formats/ogre_skeleton/internal.h"
#include "formats/ogre_skeleton/ogre_skeleton.h"
#include "src/base/byte_io.h"

namespace meshpress::formats::ogre_skeleton {
namespace {

using model::Skeleton;

Status Refuse(std::string message) { return Status(ErrorCode::kProcessing, std::move(message)); }

std::string Quoted(const std::string& raw) { return "'" + model::OgreName(raw) + "'"; }

// The chunk order to write: the file's (chunk_order) when it still describes the skeleton's
// content, else Ogre's; the blend-mode chunk where it stood, or first when it is added.
std::vector<std::uint16_t> TopLevelOrder(const Skeleton& s, bool write_blend) {
  std::array<std::size_t, 6> want = {s.blend_mode ? 1u : 0u, s.bones.size(),
                                     s.parents.size(),       s.animations.size(),
                                     s.links.size(),         s.opaque_chunks.size()};
  auto slot = [](std::uint16_t id) -> int {
    switch (id) {
      case model::kSkeletonBlendMode:
        return 0;
      case model::kSkeletonBone:
        return 1;
      case model::kSkeletonBoneParent:
        return 2;
      case model::kSkeletonAnimation:
        return 3;
      case model::kSkeletonAnimationLink:
        return 4;
      case model::kSkeletonOpaqueMarker:
        return 5;
      default:
        return -1;
    }
  };
  bool usable = !s.chunk_order.empty();
  std::array<std::size_t, 6> have = {};
  for (std::uint16_t id : s.chunk_order) {
    const int k = slot(id);
    if (k < 0) {
      usable = false;
      break;
    }
    ++have[static_cast<std::size_t>(k)];
  }
  const std::vector<std::uint16_t>& base =
      usable && have == want ? s.chunk_order : model::CanonicalSkeletonOrder(s);
  std::vector<std::uint16_t> order;
  order.reserve(base.size() + 1);
  bool placed = false;
  for (std::uint16_t id : base) {
    if (id == model::kSkeletonBlendMode) {
      if (write_blend && !placed) order.push_back(id);
      placed = true;
      continue;
    }
    order.push_back(id);
  }
  if (write_blend && !placed) order.insert(order.begin(), model::kSkeletonBlendMode);
  return order;
}

class Writer {
 public:
  Writer(const Skeleton& s, ByteOrder order, Diagnostics& diag) : s_(s), out_(order), diag_(diag) {}

  Result<std::vector<std::uint8_t>> Run(const std::string& header, const char* version);

 private:
  std::size_t Begin(std::uint16_t id) {
    const std::size_t at = out_.size();
    out_.U16(id);
    out_.U32(0);
    return at;
  }
  // Patches the chunk's length: `declared` when the model keeps one, else Ogre's (the size
  // less `uncounted`, the bone name).
  Status End(std::size_t at, std::uint16_t id, std::optional<std::uint32_t> declared,
             std::size_t uncounted = 0) {
    const std::uint64_t length = out_.size() - at - uncounted;
    if (length > 0xFFFFFFFFu)
      return Refuse(std::string(ChunkName(id)) + " would be " + std::to_string(length) +
                    " bytes, more than a chunk length (u32) can hold");
    out_.PatchU32(at + 2, declared.value_or(static_cast<std::uint32_t>(length)));
    return Status::Ok();
  }
  void Name(const std::string& s) {
    out_.Text(s);
    out_.U8('\n');
  }
  void Floats(const Float32* v, std::size_t n) {
    for (std::size_t i = 0; i < n; ++i) out_.F32(v[i]);
  }
  // A stored length that says "scale" (above `plain`) when there is none, or the other way
  // round, would make Ogre (and us) read another layout: such a length is not written.
  std::optional<std::uint32_t> ScaleConsistent(std::optional<std::uint32_t> declared,
                                               std::uint32_t plain, bool scale) {
    if (declared && (*declared > plain) != scale) {
      ++contradicting_lengths_;
      return std::nullopt;
    }
    return declared;
  }

  Status Validate(const std::vector<std::uint16_t>& order) const;
  Status WriteBone(const model::Bone& b);
  Status WriteAnimation(const model::SkeletonAnimation& a, bool base_info);

  const Skeleton& s_;
  ByteSink out_;
  Diagnostics& diag_;
  std::size_t contradicting_lengths_ = 0;
};

Status Writer::Validate(const std::vector<std::uint16_t>& order) const {
  if (s_.bones.size() > model::kOgreMaxBones)
    return Refuse(std::to_string(s_.bones.size()) +
                  " bones: Ogre accepts at most 256 per skeleton (\"Exceeded the maximum number "
                  "of bones per skeleton\")");
  auto has_lf = [](const std::string& s) { return s.find('\n') != std::string::npos; };
  for (const model::Bone& b : s_.bones)
    if (has_lf(b.name))
      return Refuse("bone name " + Quoted(b.name) + " contains a line feed, which ends a name");
  for (const model::SkeletonAnimation& a : s_.animations) {
    if (has_lf(a.name)) return Refuse("animation name " + Quoted(a.name) + " contains a line feed");
    if (a.base_info && has_lf(a.base_info->animation))
      return Refuse("the base animation name of " + Quoted(a.name) + " contains a line feed");
  }
  for (const model::AnimationLink& l : s_.links)
    if (has_lf(l.skeleton))
      return Refuse("linked skeleton name " + Quoted(l.skeleton) + " contains a line feed");
  // An unknown chunk is written as it is; it must be a chunk of its own that a reader can step
  // over (1.5): its own header, an id Ogre does not know at the top level, the next chunk a
  // known one, and nothing the animation before it would take as its child.
  std::size_t o = 0, a = 0;
  for (std::size_t i = 0; i < order.size(); ++i) {
    if (order[i] == model::kSkeletonAnimation) ++a;
    if (order[i] != model::kSkeletonOpaqueMarker) continue;
    const model::SkeletonOpaqueChunk& c = s_.opaque_chunks[o++];
    const std::string what =
        "kept unknown chunk " + std::to_string(o - 1) + " (id " + HexOffset(c.id) + ")";
    const ByteOrder src = s_.source.byte_order;
    if (c.bytes.size() < kChunkHeaderSize ||
        LoadUnsigned<std::uint16_t>(c.bytes.data(), src) != c.id ||
        LoadUnsigned<std::uint32_t>(c.bytes.data() + 2, src) != c.bytes.size())
      return Refuse(what + ": its bytes do not start with its own id and length");
    if (IsTopLevelId(c.id))
      return Refuse(what + ": the id of a known chunk, which would be read as one");
    if (i + 1 < order.size() && order[i + 1] == model::kSkeletonOpaqueMarker)
      return Refuse(what +
                    " is followed by another unknown chunk: a reader could not tell "
                    "where the next chunk starts");
    if (i > 0 && order[i - 1] == model::kSkeletonAnimation) {
      const model::SkeletonAnimation& prev = s_.animations[a - 1];
      if (c.id == model::kSkeletonAnimationTrack ||
          (c.id == model::kSkeletonAnimationKeyframe && !prev.tracks.empty()) ||
          (c.id == model::kSkeletonAnimationBaseInfo && !prev.base_info && prev.tracks.empty()))
        return Refuse(what + " follows animation " + Quoted(prev.name) +
                      ", which would read it as its own child");
    }
  }
  return Status::Ok();
}

Status Writer::WriteBone(const model::Bone& b) {
  const std::size_t at = Begin(model::kSkeletonBone);
  Name(b.name);
  out_.U16(b.handle);
  Floats(b.position.data(), 3);
  Floats(b.orientation.data(), 4);
  if (b.scale) Floats(b.scale->data(), 3);
  return End(at, model::kSkeletonBone,
             ScaleConsistent(b.declared_length, kBoneLength, b.scale.has_value()),
             b.name.size() + 1);
}

Status Writer::WriteAnimation(const model::SkeletonAnimation& a, bool base_info) {
  const std::size_t at = Begin(model::kSkeletonAnimation);
  Name(a.name);
  out_.F32(a.length);
  if (base_info && a.base_info) {
    const std::size_t b = Begin(model::kSkeletonAnimationBaseInfo);
    Name(a.base_info->animation);
    out_.F32(a.base_info->time);
    RETURN_IF_ERROR(End(b, model::kSkeletonAnimationBaseInfo, a.base_info->declared_length));
  }
  for (const model::BoneTrack& t : a.tracks) {
    const std::size_t tat = Begin(model::kSkeletonAnimationTrack);
    out_.U16(t.bone);
    for (const model::BoneKeyframe& k : t.keyframes) {
      const std::size_t kat = Begin(model::kSkeletonAnimationKeyframe);
      out_.F32(k.time);
      Floats(k.rotation.data(), 4);
      Floats(k.translation.data(), 3);
      if (k.scale) Floats(k.scale->data(), 3);
      RETURN_IF_ERROR(
          End(kat, model::kSkeletonAnimationKeyframe,
              ScaleConsistent(k.declared_length, kKeyframeLength, k.scale.has_value())));
    }
    RETURN_IF_ERROR(End(tat, model::kSkeletonAnimationTrack, t.declared_length));
  }
  return End(at, model::kSkeletonAnimation, a.declared_length);
}

Result<std::vector<std::uint8_t>> Writer::Run(const std::string& header, const char* version) {
  // Ogre's v1.10 writer has no blend-mode chunk and no base info, its v1.80 writer always puts
  // a blend mode (2.2); its readers take both in either version. So the same version keeps
  // what the skeleton has; v1.10 from another version drops them; v1.80 from v1.10 adds the
  // default blend mode (0, average), as Ogre would.
  const char* source = FindVersionByHeader(s_.source.version);
  const bool drop = SameVersion(version, model::kSkeletonVersion110) &&
                    !SameVersion(source, model::kSkeletonVersion110);
  const bool write_blend =
      !drop && (s_.blend_mode || (SameVersion(version, model::kSkeletonVersion180) &&
                                  SameVersion(source, model::kSkeletonVersion110)));
  std::vector<std::uint16_t> order = TopLevelOrder(s_, write_blend);
  RETURN_IF_ERROR(Validate(order));

  if (drop && s_.blend_mode) {
    if (*s_.blend_mode == 0)
      diag_.Note("blend_mode",
                 "[Serializer_v1.10] has no blend-mode chunk: dropped; it held 0 (average), "
                 "which is also what its absence means");
    else
      diag_.Warn("blend_mode", "[Serializer_v1.10] has no blend-mode chunk: blend mode " +
                                   std::to_string(*s_.blend_mode) +
                                   " is lost (the file says average)");
  }
  std::size_t base_infos = 0;
  for (const model::SkeletonAnimation& a : s_.animations) base_infos += a.base_info.has_value();
  if (drop && base_infos > 0)
    diag_.Warn("base_info",
               std::to_string(base_infos) +
                   " animations lose their base keyframe (SKELETON_ANIMATION_BASEINFO): "
                   "[Serializer_v1.10] cannot hold it, so their keyframes become "
                   "relative to the binding pose");
  if (!s_.opaque_chunks.empty() && out_.order() != s_.source.byte_order)
    diag_.Warn("chunks", std::to_string(s_.opaque_chunks.size()) +
                             " unknown chunks are written in the source's byte order: their "
                             "content is not understood, so it cannot be swapped");

  std::size_t size = 2 + header.size() + 1;
  for (const model::Bone& b : s_.bones) size += 54 + b.name.size();
  for (const model::SkeletonAnimation& a : s_.animations)
    for (const model::BoneTrack& t : a.tracks) size += 8 + 50 * t.keyframes.size();
  out_.Reserve(size);

  out_.U16(model::kSkeletonHeader);
  Name(header);
  std::size_t bone = 0, parent = 0, anim = 0, link = 0, opaque = 0;
  for (std::uint16_t id : order) {
    switch (id) {
      case model::kSkeletonBlendMode: {
        const std::size_t at = Begin(id);
        out_.U16(s_.blend_mode.value_or(0));
        RETURN_IF_ERROR(End(at, id, s_.blend_mode ? s_.blend_mode_declared_length : std::nullopt));
        break;
      }
      case model::kSkeletonBone:
        RETURN_IF_ERROR(WriteBone(s_.bones[bone++]));
        break;
      case model::kSkeletonBoneParent: {
        const model::BoneParent& p = s_.parents[parent++];
        const std::size_t at = Begin(id);
        out_.U16(p.child);
        out_.U16(p.parent);
        RETURN_IF_ERROR(End(at, id, p.declared_length));
        break;
      }
      case model::kSkeletonAnimation:
        RETURN_IF_ERROR(WriteAnimation(s_.animations[anim++], !drop));
        break;
      case model::kSkeletonAnimationLink: {
        const model::AnimationLink& l = s_.links[link++];
        const std::size_t at = Begin(id);
        Name(l.skeleton);
        out_.F32(l.scale);
        RETURN_IF_ERROR(End(at, id, l.declared_length));
        break;
      }
      default:
        out_.Bytes(s_.opaque_chunks[opaque++].bytes);
        break;
    }
  }
  if (contradicting_lengths_ > 0)
    diag_.Warn("chunk_lengths", std::to_string(contradicting_lengths_) +
                                    " kept chunk lengths contradict the presence of a scale (Ogre "
                                    "reads a scale iff a bone's length is above 36, a keyframe's "
                                    "above 38); Ogre's lengths written instead");
  return out_.Take();
}

}  // namespace

Result<std::vector<std::uint8_t>> Write(const model::Skeleton& skeleton,
                                        const WriteOptions& options, Diagnostics& diag) {
  std::string header = options.version;
  const char* version = nullptr;
  if (header.empty()) {
    version = FindVersionByHeader(skeleton.source.version);
    header = version != nullptr ? skeleton.source.version : model::kSkeletonVersion180;
    if (version == nullptr) version = model::kSkeletonVersion180;
  } else {
    version = FindVersionByHeader(header);
    if (version == nullptr)
      return Status(ErrorCode::kUnsupported,
                    "unknown Ogre skeleton version '" + header +
                        "' (Ogre writes [Serializer_v1.10] and [Serializer_v1.80])")
          .About(Setting::kVersionOrByteOrder);
  }
  Writer writer(skeleton, options.byte_order.value_or(skeleton.source.byte_order), diag);
  return writer.Run(header, version);
}

}  // namespace meshpress::formats::ogre_skeleton
