#include "disk_cache.hpp"

#include "atomic_file.hpp"
#include "curved_summary.hpp"
#include "content_hash.hpp"
#include "input_file.hpp"

#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>

namespace plocrl::foreign {

namespace fs = std::filesystem;

namespace {

const char magic[] = "PLOCRLSEG\2";  // 10 bytes without the terminator
constexpr std::size_t magic_size = sizeof magic - 1;

bool exists(const std::string& path) {
  std::error_code ec;
  return !path.empty() && fs::is_regular_file(path, ec);
}

std::string optional_hash(const std::string& path) { return exists(path) ? hex64(file_hash(path)) : "none"; }

template <class T>
void put(std::string& out, const T& value) {
  out.append(reinterpret_cast<const char*>(&value), sizeof value);
}

void put_point(std::string& out, const Point& p) {
  for (int k = 0; k < 3; ++k) put(out, p[k]);
}

// A bounds-checked reader over the file's bytes.
struct Reader {
  const std::string& bytes;
  std::size_t pos = 0;
  template <class T>
  bool get(T& value) {
    if (bytes.size() - pos < sizeof value) return false;
    std::memcpy(&value, bytes.data() + pos, sizeof value);
    pos += sizeof value;
    return true;
  }
  bool get_point(Point& p) {
    for (int k = 0; k < 3; ++k)
      if (!get(p[k])) return false;
    return true;
  }
};

}  // namespace

DiskKey disk_key(const SceneSpec& spec, const CoreOptions& options) {
  const std::uint64_t frame = file_hash(spec.file);
  std::string loc = options.frame.loc_path, mask = options.frame.mask_path;
  if (options.frame.find_companions) {
    const CompanionPaths companions = companion_paths(spec.file);
    if (loc.empty()) loc = companions.loc;
    if (mask.empty()) mask = companions.mask;
  }
  DiskKey key;
  key.text = "library " + hex64(library_hash()) + "\nframe " + hex64(frame) + "\nloc " + optional_hash(loc) +
             "\nmask " + optional_hash(mask) + "\n" + parameter_text(options);
  key.file_name = hex64(frame) + "-" + hex64(fnv1a(key.text.data(), key.text.size())) + ".plseg";
  return key;
}

std::string default_cache_dir() {
  if (const char* dir = std::getenv("PLOCRL_CACHE"); dir && *dir) return dir;
  if (const char* home = std::getenv("HOME"); home && *home) return std::string(home) + "/.cache/plocrl";
  return "/tmp/plocrl-cache";
}

DiskRead read_disk_cache(const std::string& dir, const DiskKey& key, std::vector<RegionData>& regions) {
  std::optional<CurvedSummary> curved;
  return read_disk_cache(dir, key, regions, curved);
}

DiskRead read_disk_cache(const std::string& dir, const DiskKey& key, std::vector<RegionData>& regions,
                         std::optional<CurvedSummary>& curved) {
  const std::string path = dir + "/" + key.file_name;
  if (!exists(path)) return DiskRead::missing;
  std::string bytes;
  {
    std::ifstream in(path, std::ios::binary);
    if (!in) return DiskRead::corrupt;
    bytes.assign(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
    if (in.bad()) return DiskRead::corrupt;
  }
  std::uint64_t stored = 0;
  if (bytes.size() < magic_size + 3 * sizeof stored) return DiskRead::corrupt;
  std::memcpy(&stored, bytes.data() + bytes.size() - sizeof stored, sizeof stored);
  if (stored != fnv1a(bytes.data(), bytes.size() - sizeof stored)) return DiskRead::corrupt;
  if (bytes.compare(0, magic_size, magic) != 0) return DiskRead::corrupt;
  Reader r{bytes, magic_size};
  std::uint64_t key_size = 0, count = 0;
  if (!r.get(key_size) || key_size != key.text.size() || bytes.size() - r.pos < key_size) return DiskRead::corrupt;
  if (bytes.compare(r.pos, key_size, key.text) != 0) return DiskRead::corrupt;
  r.pos += key_size;
  if (!r.get(count)) return DiskRead::corrupt;
  std::vector<RegionData> out;
  for (std::uint64_t i = 0; i < count; ++i) {
    RegionData region;
    std::uint64_t n = 0;
    if (!r.get_point(region.mass) || !r.get_point(region.normal) || !r.get(n)) return DiskRead::corrupt;
    if (n > (bytes.size() - r.pos) / (3 * sizeof(float))) return DiskRead::corrupt;
    region.points.resize(n);
    for (Point& p : region.points) r.get_point(p);
    out.push_back(std::move(region));
  }
  const std::size_t end = bytes.size() - sizeof stored;
  std::uint8_t has_curved = 0;
  if (!r.get(has_curved) || has_curved > 1) return DiskRead::corrupt;
  std::optional<CurvedSummary> summary;
  if (has_curved == 1 && !read_curved_summary(bytes, r.pos, end, out.size(), summary.emplace()))
    return DiskRead::corrupt;
  if (r.pos != end) return DiskRead::corrupt;
  regions = std::move(out);
  curved = std::move(summary);
  return DiskRead::hit;
}

bool write_disk_cache(const std::string& dir, const DiskKey& key, const std::vector<RegionData>& regions,
                      const CurvedSummary* curved) {
  if (curved && (curved->region_surface.size() != regions.size() || curved->region_normals.size() != regions.size()))
    return false;
  std::string out(magic, magic_size);
  put(out, std::uint64_t(key.text.size()));
  out += key.text;
  put(out, std::uint64_t(regions.size()));
  for (const RegionData& region : regions) {
    put_point(out, region.mass);
    put_point(out, region.normal);
    put(out, std::uint64_t(region.points.size()));
    for (const Point& p : region.points) put_point(out, p);
  }
  put(out, std::uint8_t(curved ? 1 : 0));
  if (curved) append_curved_summary(out, *curved);
  put(out, fnv1a(out.data(), out.size()));
  try {
    fs::create_directories(dir);
    write_stream_atomically(dir + "/" + key.file_name,
                            [&](std::ostream& stream) { stream.write(out.data(), std::streamsize(out.size())); });
    return true;
  } catch (const std::exception&) {
    return false;
  }
}

std::size_t clear_disk_cache(const std::string& dir) {
  std::error_code ec;
  std::size_t removed = 0;
  for (fs::directory_iterator it(dir, ec), end; !ec && it != end; it.increment(ec)) {
    const std::string name = it->path().filename().string();
    const bool ours = name.size() > 6 && (name.compare(name.size() - 6, 6, ".plseg") == 0 ||
                                          name.find(".plseg.tmp.") != std::string::npos);
    std::error_code remove_ec;
    if (ours && fs::remove(it->path(), remove_ec)) ++removed;
  }
  return removed;
}

}  // namespace plocrl::foreign
