#include "segfile.hpp"

#include "atomic_file.hpp"
#include "errors.hpp"
#include "input_file.hpp"

#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstring>
#include <fstream>
#include <iomanip>
#include <limits>
#include <sstream>
#include <stdexcept>

namespace plocrl {

namespace {

bool has_white_space(const std::string& s) {
  return s.find_first_of(" \t\r\n\v\f") != std::string::npos;
}

void check_finite(const Point& p, int region, const char* what) {
  if (!p.allFinite())
    throw std::invalid_argument("write_segmentation_file: region " + std::to_string(region) + " has a non-finite " + what);
}

void write_vector(std::ostream& out, const Point& p) { out << p.x() << ' ' << p.y() << ' ' << p.z() << '\n'; }

// Line-by-line reader that knows its line number, for error messages.
class LineReader {
 public:
  LineReader(std::istream& in, const std::string& path) : in_(in), path_(path) {}

  [[noreturn]] void fail(const std::string& reason) const {
    throw InputError(path_, "line " + std::to_string(line_number_) + ": " + reason);
  }

  // The next line split into white-space separated fields; `what` names the
  // expected content for the truncation message.
  std::vector<std::string> fields(const std::string& what) {
    std::string line;
    if (!std::getline(in_, line)) {
      ++line_number_;
      fail("unexpected end of file, expected " + what);
    }
    ++line_number_;
    std::vector<std::string> out;
    std::size_t i = 0;
    while (true) {
      i = line.find_first_not_of(" \t\r", i);
      if (i == std::string::npos) break;
      const std::size_t end = line.find_first_of(" \t\r", i);
      out.push_back(line.substr(i, end == std::string::npos ? std::string::npos : end - i));
      if (end == std::string::npos) break;
      i = end;
    }
    return out;
  }

  int integer(const std::string& field, const std::string& what) const {
    int value = 0;
    const char* begin = field.data();
    const char* end = begin + field.size();
    const auto [ptr, ec] = std::from_chars(begin, end, value);
    if (ec != std::errc() || ptr != end) fail("expected " + what + " (an integer), got \"" + field + "\"");
    return value;
  }

  int count_line(const std::string& what) {
    const std::vector<std::string> f = fields(what);
    if (f.size() != 1) fail("expected " + what + " alone on the line, got " + std::to_string(f.size()) + " fields");
    return integer(f[0], what);
  }

  // std::from_chars is locale independent, unlike strtof (SWI-Prolog may
  // have set LC_NUMERIC in the same process).
  Point vector_line(const std::string& what) {
    const std::vector<std::string> f = fields(what);
    if (f.size() != 3) fail("expected " + what + " as 3 numbers, got " + std::to_string(f.size()) + " fields");
    Point p;
    for (int k = 0; k < 3; ++k) {
      const std::string& s = f[std::size_t(k)];
      float value = 0;
      const char* begin = s.data();
      const char* end = begin + s.size();
      const auto [ptr, ec] = std::from_chars(begin, end, value);
      if (ec != std::errc() || ptr != end || !std::isfinite(value))
        fail("bad number \"" + s + "\" in " + what);
      p(k) = value;
    }
    return p;
  }

  // True when only blank lines remain.
  bool at_end() {
    std::string line;
    while (std::getline(in_, line)) {
      ++line_number_;
      if (line.find_first_not_of(" \t\r") != std::string::npos) return false;
    }
    return true;
  }

 private:
  std::istream& in_;
  const std::string& path_;
  int line_number_ = 0;
};

}  // namespace

void write_segmentation_file(const std::string& path, const SegmentationFile& file) {
  if (file.object_name.empty() || has_white_space(file.object_name))
    throw std::invalid_argument("write_segmentation_file: object name \"" + file.object_name +
                                "\" must be one non-empty token without white space");
  for (std::size_t i = 0; i < file.regions.size(); ++i) {
    const RegionSummary& r = file.regions[i];
    if (r.number != int(i) + 1)
      throw std::invalid_argument("write_segmentation_file: region at position " + std::to_string(i + 1) +
                                  " is numbered " + std::to_string(r.number));
    check_finite(r.mass, r.number, "mass");
    check_finite(r.normal, r.number, "normal");
    for (const Point& p : r.obb) check_finite(p, r.number, "OBB corner");
    for (const Point& p : r.hull) check_finite(p, r.number, "hull point");
  }
  write_stream_atomically(path, [&](std::ostream& out) {
    out << std::setprecision(std::numeric_limits<float>::max_digits10);
    out << file.object_name << ' ' << file.regions.size() << '\n';
    for (const RegionSummary& r : file.regions) {
      out << r.number << '\n';
      write_vector(out, r.mass);
      write_vector(out, r.normal);
      out << r.obb.size() << '\n';
      for (const Point& p : r.obb) write_vector(out, p);
      out << r.hull.size() << '\n';
      for (const Point& p : r.hull) write_vector(out, p);
    }
  });
}

SegmentationFile read_segmentation_file(const std::string& path) {
  require_regular_file(path);
  errno = 0;
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError::unreadable(path, std::string("cannot open: ") + std::strerror(errno));
  LineReader reader(in, path);

  SegmentationFile out;
  const std::vector<std::string> header = reader.fields("the header \"OBJECT_NAME NUMBER_OF_REGIONS\"");
  if (header.size() != 2)
    reader.fail("expected the header \"OBJECT_NAME NUMBER_OF_REGIONS\", got " + std::to_string(header.size()) + " fields");
  out.object_name = header[0];
  const int count = reader.integer(header[1], "the number of regions");
  if (count < 0) reader.fail("negative number of regions " + std::to_string(count));

  for (int n = 1; n <= count; ++n) {
    const std::string region = "region " + std::to_string(n);
    RegionSummary r;
    r.number = reader.count_line("the number of " + region);
    if (r.number != n) reader.fail("expected region number " + std::to_string(n) + ", got " + std::to_string(r.number));
    r.mass = reader.vector_line("the mass of " + region);
    r.normal = reader.vector_line("the normal of " + region);
    const int corners = reader.count_line("the OBB point count of " + region);
    if (corners != 8) reader.fail("the OBB of " + region + " must have 8 points, got " + std::to_string(corners));
    for (int k = 0; k < 8; ++k)
      r.obb[std::size_t(k)] = reader.vector_line("OBB point " + std::to_string(k + 1) + " of " + region);
    const int hull_count = reader.count_line("the hull point count of " + region);
    if (hull_count < 0) reader.fail("negative hull point count " + std::to_string(hull_count));
    // No reserve(hull_count): a corrupt count must not allocate; a
    // truncated file fails at its end instead.
    for (int k = 0; k < hull_count; ++k)
      r.hull.push_back(reader.vector_line("hull point " + std::to_string(k + 1) + " of " + region));
    out.regions.push_back(std::move(r));
  }
  if (!reader.at_end()) reader.fail("unexpected content after the last region");
  return out;
}

}  // namespace plocrl
