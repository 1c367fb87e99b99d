#pragma once
// A PCD file's header checked before PCL reads it. PCL trusts its header:
// a binary_compressed file whose header gives an uncompressed size of 0
// crashes its reader, a COUNT of -1 makes it loop. So the header is parsed
// here first and the data's size checked against the file's, and only a
// file whose layout adds up is handed to PCL.

#include <cstdint>
#include <string>
#include <vector>

namespace plocrl {

struct PcdLayout {
  std::vector<std::string> fields;
  std::vector<int> sizes, counts;
  std::vector<char> types;
  std::uint64_t width = 0, height = 0;
  std::string data;                 // ascii, binary or binary_compressed
  std::uint64_t data_offset = 0;    // where the data starts
  std::uint64_t point_step = 0;     // bytes per point, sum of size x count
};

// Throws InputError naming the file and what does not add up: a header line
// missing or malformed, a field without a positive COUNT or a SIZE of 1, 2,
// 4 or 8, more points than the file can hold, compressed sizes that
// disagree with the header or the file, an ascii point that is not its
// header's count of numbers.
PcdLayout check_pcd_layout(const std::string& path);

}  // namespace plocrl
