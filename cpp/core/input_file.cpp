#include "input_file.hpp"

#include "errors.hpp"

#include <algorithm>
#include <cctype>
#include <filesystem>
#include <fstream>
#include <iterator>

namespace plocrl {

namespace fs = std::filesystem;

void require_regular_file(const std::string& path) {
  std::error_code ec;
  const fs::file_status st = fs::status(path, ec);
  if (ec || !fs::exists(st)) throw InputError::missing(path);
  if (fs::is_directory(st)) throw InputError(path, "is a directory, not a file");
  // A FIFO blocks the reader until someone writes to it and a device such
  // as /dev/zero never ends (the status follows a symbolic link to them).
  if (!fs::is_regular_file(st)) throw InputError(path, "is not a regular file (a FIFO, device or socket)");
}

std::vector<unsigned char> read_file_bytes(const std::string& path) {
  require_regular_file(path);
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError::unreadable(path, "cannot open for reading");
  std::vector<unsigned char> bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  if (in.bad()) throw InputError(path, "read error");
  return bytes;
}

std::string lower_extension(const std::string& path) {
  std::string ext = fs::path(path).extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return char(std::tolower(c)); });
  return ext;
}

}  // namespace plocrl
