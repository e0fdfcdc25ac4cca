#include "file_text.hpp"

#include <zlib.h>

#include <algorithm>
#include <array>
#include <memory>
#include <stdexcept>

namespace tma::traffic {
namespace {

struct GzCloser {
  void operator()(gzFile_s* f) const { gzclose(f); }
};

std::string zlib_error(gzFile_s* file) {
  int code = Z_OK;
  const char* what = gzerror(file, &code);
  if (code == Z_OK || code == Z_STREAM_END) return {};
  return what && *what ? what : "zlib error " + std::to_string(code);
}

} // namespace

FileText read_file_text(const std::filesystem::path& path) {
  std::unique_ptr<gzFile_s, GzCloser> file(gzopen(path.c_str(), "rb"));
  if (!file) throw std::runtime_error(path.string() + ": cannot open");
  FileText out;
  std::array<char, 1 << 16> buf{};
  for (;;) {
    const int n = gzread(file.get(), buf.data(), static_cast<unsigned>(buf.size()));
    if (n <= 0) break;
    out.text.append(buf.data(), static_cast<std::size_t>(n));
  }
  // A cut gzip stream ends like a whole one as far as gzread's count goes; gzerror tells.
  out.damage = zlib_error(file.get());
  return out;
}

std::size_t line_of_offset(std::string_view text, std::size_t offset) {
  offset = std::min(offset, text.size());
  const auto end = text.begin() + static_cast<std::ptrdiff_t>(offset);
  return 1 + static_cast<std::size_t>(std::count(text.begin(), end, '\n'));
}

} // namespace tma::traffic
