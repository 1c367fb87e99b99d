#pragma once
// The on-disk segmentation cache: one file per (frame content, parameters),
// so that a second process, or the same one after its memory cache was
// flushed or evicted, starts warm. Features are not stored: they are cheap
// next to segmentation and are recomputed lazily.
//
// File DIR/<frame hash>-<key hash>.plseg, binary, native byte order:
//   "PLOCRLSEG\2"                  magic and format version
//   u64 key length, key text       everything the segmentation depends on
//   u64 region count, then per region:
//     f32 x 3 mass, f32 x 3 normal, u64 point count, f32 x 3 per point
//   u8 1 and the scene's curved summary (curved_summary.hpp), or u8 0
//   u64 FNV-1a of all the bytes before it
// Floats are stored bit for bit, so a disk hit gives the very regions the
// segmentation gave. A file whose magic, key, sizes or checksum do not match
// is ignored (and rewritten by the caller); written atomically.
//
// The curved summary is computed after the segmentation, on the first
// curved query, and the file is then written again with it; it is keyed
// by the same text (the library's own hash is in it, so another build of
// the fits never reads this one's), so it goes and comes with the regions.

#include "curved_summary.hpp"
#include "scene_data.hpp"
#include "scene_spec.hpp"

#include <optional>
#include <string>
#include <vector>

namespace plocrl::foreign {

struct DiskKey {
  std::string text;       // full key, checked on read
  std::string file_name;  // <frame hash>-<key hash>.plseg
};

// Hashes the frame (and its loc and mask files, given or found beside it)
// and the parameters. Throws InputError for a missing or unreadable frame.
DiskKey disk_key(const SceneSpec& spec, const CoreOptions& options);

// $PLOCRL_CACHE, else $HOME/.cache/plocrl, else /tmp/plocrl-cache.
std::string default_cache_dir();

enum class DiskRead { hit, missing, corrupt };

// Reads DIR/key.file_name into regions, and its curved summary into curved
// (nullopt when the file holds none); never throws for a bad file. On a
// miss or a corrupt file, regions and curved are left as they were.
DiskRead read_disk_cache(const std::string& dir, const DiskKey& key, std::vector<RegionData>& regions,
                         std::optional<CurvedSummary>& curved);
DiskRead read_disk_cache(const std::string& dir, const DiskKey& key, std::vector<RegionData>& regions);

// Writes atomically, with the curved summary when given (one entry per
// region); returns false (and leaves nothing behind) on failure, since a
// cache that cannot be written only costs time.
bool write_disk_cache(const std::string& dir, const DiskKey& key, const std::vector<RegionData>& regions,
                      const CurvedSummary* curved = nullptr);

// Removes every .plseg file in dir (and their temporaries); returns how many.
std::size_t clear_disk_cache(const std::string& dir);

}  // namespace plocrl::foreign
