#pragma once
/// @file file_text.hpp
/// @brief Reads a whole file into memory, gunzipping it when it is gzip-compressed.
#include <cstddef>
#include <filesystem>
#include <string>
#include <string_view>

namespace tma::traffic {

struct FileText {
  std::string text;    ///< everything that could be read
  std::string damage;  ///< "" or why reading stopped early (a damaged or cut gzip stream)
};

/// The file's bytes, decompressed when it is gzip (zlib reads a plain file unchanged, so a
/// user's uncompressed copy reads too). A damaged stream keeps what came before the damage,
/// so the records there are not lost. Throws std::runtime_error naming the file when it
/// cannot be opened.
FileText read_file_text(const std::filesystem::path& path);

/// 1-based line number of byte `offset` in `text`, for error messages.
std::size_t line_of_offset(std::string_view text, std::size_t offset);

} // namespace tma::traffic
