// Where a program finds what its installation ships, relative to the program itself (never a
// path baked in at build time), so an installed tree works wherever its prefix is.
//
// The layout is docs/DESIGN.md section 10, made by cmake/UpwashInstall.cmake: in an installed
// tree (PREFIX/bin/upwash-*) and in the build tree that mirrors it (build/services/<folder>/upwash-*)
// the data folder is `../share/upwash` from the program's folder, and the programs the launcher
// starts are beside it, in program_dir().
#pragma once

#include <filesystem>
#include <stdexcept>
#include <string_view>

namespace upwash::program {

/// A file or folder the installation should hold is missing; the message names the path.
class MissingData : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// The folder holding the running program (from /proc/self/exe, symbolic links resolved).
std::filesystem::path program_dir();

/// The data folder of an installation whose programs live in `program_folder`:
/// `program_folder/../share/upwash` (cmake/UpwashInstall.cmake), lexically normalised.
std::filesystem::path data_dir(const std::filesystem::path& program_folder);

/// The running program's data folder, `data_dir(program_dir())`. Does not check that it exists.
std::filesystem::path data_dir();

/// `relative` (e.g. "dds/fastdds-loopback.xml") inside the running program's data folder, for
/// a file the program must not run without. Throws MissingData, naming the path, when it is missing.
std::filesystem::path data_path(std::string_view relative);

}  // namespace upwash::program
