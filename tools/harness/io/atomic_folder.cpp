#include "tools/harness/io/atomic_folder.hpp"

#include <cerrno>
#include <cstdio>
#include <filesystem>
#include <system_error>

#include <fcntl.h>

#include "tools/harness/io/atomic_file.hpp"
#include "tools/harness/io/output_error.hpp"

namespace ttdyn::harness {
namespace fs = std::filesystem;

namespace {

void remove_tree(const std::string& dir) {
  std::error_code ec;
  fs::remove_all(dir, ec);  // best effort: only ever a temporary of this process
}

// The fallback swap for file systems without RENAME_EXCHANGE: two renames, undone on failure.
void swap_by_two_renames(const std::string& path, const std::string& tmp) {
  const std::string old = temporary_name(path + ".old");
  remove_tree(old);
  if (std::rename(path.c_str(), old.c_str()) != 0)
    throw OutputError(output_failure("replace the folder", path, errno));
  if (std::rename(tmp.c_str(), path.c_str()) != 0) {
    const int err = errno;
    std::rename(old.c_str(), path.c_str());
    throw OutputError(output_failure("replace the folder", path, err));
  }
  remove_tree(old);
}

}  // namespace

AtomicFolder::AtomicFolder(std::string path) : path_(std::move(path)), tmp_(temporary_name(path_)) {
  remove_tree(tmp_);
  create_output_folder(tmp_);
}

AtomicFolder::~AtomicFolder() {
  if (!committed_) remove_tree(tmp_);
}

void AtomicFolder::commit() {
  std::error_code ec;
  if (!fs::exists(path_, ec)) {
    if (std::rename(tmp_.c_str(), path_.c_str()) != 0)
      throw OutputError(output_failure("write the folder", path_, errno));
    committed_ = true;
    return;
  }
  if (::renameat2(AT_FDCWD, tmp_.c_str(), AT_FDCWD, path_.c_str(), RENAME_EXCHANGE) == 0) {
    remove_tree(tmp_);  // it now holds the old folder
    committed_ = true;
    return;
  }
  if (errno != EINVAL && errno != ENOSYS && errno != ENOTSUP)
    throw OutputError(output_failure("replace the folder", path_, errno));
  swap_by_two_renames(path_, tmp_);
  committed_ = true;
}

}  // namespace ttdyn::harness
