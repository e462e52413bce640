#include "core/input_file.hpp"

#include <cstdio>
#include <fstream>
#include <system_error>

#include "core/error.hpp"

namespace panelsim::core {

std::string formatBytes(std::uintmax_t bytes) {
  if (bytes < kMiB) return std::to_string(bytes) + " bytes";
  char text[32];
  const double mib = static_cast<double>(bytes) / static_cast<double>(kMiB);
  if (mib < 1024) {
    std::snprintf(text, sizeof text, "%.3g MiB", mib);
  } else {
    std::snprintf(text, sizeof text, "%.3g GiB", mib / 1024);
  }
  return text;
}

std::uintmax_t checkInputFile(const std::filesystem::path& file, std::uintmax_t maxBytes, const std::string& what) {
  const std::string name = file.string();
  std::error_code ec;
  const auto status = std::filesystem::status(file, ec);
  if (status.type() == std::filesystem::file_type::not_found) throw InputError({name, 0}, "", "no such file");
  if (ec) throw InputError({name, 0}, "", "cannot open: " + ec.message());  // a name too long, a folder not searchable
  if (std::filesystem::is_directory(status)) throw InputError({name, 0}, "", "is a folder, not " + what);
  // A device or a pipe has no size to check beforehand (/dev/zero never ends).
  if (!std::filesystem::is_regular_file(status)) throw InputError({name, 0}, "", "is not a regular file (" + what + " must be one)");
  const std::uintmax_t size = std::filesystem::file_size(file, ec);
  if (ec) throw InputError({name, 0}, "", "cannot read: " + ec.message());
  if (size > maxBytes) {
    throw InputError({name, 0}, "", "is " + formatBytes(size) + ", more than the " + formatBytes(maxBytes) + " " + what + " may have");
  }
  return size;
}

std::string readInputFile(const std::filesystem::path& file, std::uintmax_t maxBytes, const std::string& what) {
  const std::uintmax_t size = checkInputFile(file, maxBytes, what);
  std::ifstream in(file, std::ios::binary);
  if (!in) throw InputError({file.string(), 0}, "", "cannot open it");
  // Read at most one byte past the limit: the file may have grown since it was measured.
  std::string text(static_cast<std::size_t>(size) + 1, '\0');
  in.read(text.data(), static_cast<std::streamsize>(text.size()));
  text.resize(static_cast<std::size_t>(in.gcount()));
  if (text.size() > maxBytes) throw InputError({file.string(), 0}, "", "is more than the " + formatBytes(maxBytes) + " " + what + " may have");
  return text;
}

}  // namespace panelsim::core
