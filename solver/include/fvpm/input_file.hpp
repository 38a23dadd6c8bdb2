#pragma once
// Opening the files a run reads (scene, CSV, checkpoint): a regular file of bounded size, or an
// error naming the path. A device, a FIFO or a folder is refused before a byte is read, so no
// input can make a reader loop or allocate without bound.
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <string>
#include <string_view>

namespace fvpm {

// Size limits per kind of input [bytes]. The largest shipped scene is ~3 KB; a CSV of 2^31 bytes
// holds ~2e7 particles; a checkpoint is also bounded by the machine's memory (it is read whole).
inline constexpr std::uintmax_t scene_file_limit = std::uintmax_t{1} << 20;
inline constexpr std::uintmax_t csv_file_limit = std::uintmax_t{1} << 31;
inline constexpr std::uintmax_t checkpoint_file_limit = std::uintmax_t{1} << 36;

// Physical memory of this machine [bytes] (sysconf), 0 if unknown.
std::uintmax_t physical_memory_bytes();

// The size of `path` after checking that it is a regular file (following a symlink to one) no
// larger than `limit`. Throws IoError "PATH: cannot read WHAT: ..." if it is missing, a folder or
// a special file; InputError if it is too large.
std::uintmax_t checked_input_size(const std::filesystem::path& path, std::uintmax_t limit, std::string_view what);

// The whole file, checked as above; IoError on a read failure.
std::string read_input_file(const std::filesystem::path& path, std::uintmax_t limit, std::string_view what);

// A stream on the file, checked as above.
std::ifstream open_input_file(const std::filesystem::path& path, std::uintmax_t limit, std::string_view what);

}  // namespace fvpm
