#include "upwash/program/paths.hpp"

#include <string>
#include <system_error>

namespace upwash::program {

std::filesystem::path program_dir() {
  std::error_code ec;
  const std::filesystem::path self = std::filesystem::canonical("/proc/self/exe", ec);
  if (ec) throw MissingData("/proc/self/exe: cannot resolve this program's path: " + ec.message());
  return self.parent_path();
}

std::filesystem::path data_dir(const std::filesystem::path& program_folder) {
  // cmake/UpwashInstall.cmake: the data folder as seen from the programs' folder.
  return (program_folder / UPWASH_DATA_FROM_PROGRAM_DIR).lexically_normal();
}

std::filesystem::path data_dir() { return data_dir(program_dir()); }

std::filesystem::path data_path(std::string_view relative) {
  const std::filesystem::path path = data_dir() / relative;
  std::error_code ec;
  if (!std::filesystem::exists(path, ec))
    throw MissingData(path.string() + ": not found (this installation's data folder is incomplete)");
  return path;
}

}  // namespace upwash::program
