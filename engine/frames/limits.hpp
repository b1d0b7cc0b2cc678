// The limits on what a frame file and a knowledge base may hold, checked before the work they bound, so
// that a hostile or broken file is a clear apo::InputError instead of a crash, a hang or an out-of-memory
// abort. Each is far above what the shipped knowledge base needs (about 100 frames in 30 files of at most
// 20 kB, nesting 6 deep, is-a 8 deep, no alias); the figures say what the limit costs at its value.
#pragma once

#include <cstddef>
#include <cstdint>

namespace apo::frames {

/// Largest frame file read, in bytes (16 MiB). yaml-cpp reads about 7 MB a second, so a file at the
/// limit loads in a few seconds; a 200 MB file of one string took 29 s before this limit.
inline constexpr std::uintmax_t kMaxFrameFileBytes = std::uintmax_t{16} << 20;

/// Deepest nesting of maps and sequences in a frame file, aliases expanded. yaml-cpp's own parser
/// recurses once per level and stops itself at 2000 with a bare "bad file"; this limit is checked first,
/// so the message names the place and the limit.
inline constexpr std::size_t kMaxYamlNesting = 128;

/// Most nodes that aliases (`*name`) may add to one frame file once expanded. Each alias stands for a
/// copy of its anchored node when read as a value, so without a bound a few lines ("billion laughs")
/// expand to 10^9 nodes.
inline constexpr std::size_t kMaxAliasExpansion = 100000;

/// Most slots written in one frame.
inline constexpr std::size_t kMaxSlotsPerFrame = 200000;

/// Most frames in a knowledge base. A frame with a few slots costs about 2 kB loaded.
inline constexpr std::size_t kMaxFrames = 1000000;

/// Longest is-a chain, counted in frames from a frame to its most distant ancestor. A frame's
/// linearisation and inherited slots are as long as its chain, so the memory of a chain of n frames grows
/// as n^2: at the limit, a chain of frames of one slot each holds 500,000 inherited slots.
inline constexpr std::size_t kMaxIsADepth = 1000;

}  // namespace apo::frames
