#pragma once
// Builds a folder under a temporary name next to its final place (<path>.tmp<pid>/) and swaps it
// in as a whole when complete, so a reader (and a signal, a full disk or a crash of the writer)
// sees the old folder or the new one, never a mix of their files (golden folders).
//
// The swap is one renameat2(RENAME_EXCHANGE) where the file system supports it (ext4, xfs, btrfs,
// tmpfs, overlayfs): the final name never goes missing. Elsewhere the old folder is moved aside,
// the new one moved in and the old one removed; a failure between the two renames moves the old
// one back.
#include <string>

#include "tools/harness/io/interruption.hpp"

namespace ttdyn::harness {

class AtomicFolder {
 public:
  // Creates the empty temporary folder (removing a stale one of this process); OutputError
  // naming `path` on failure.
  explicit AtomicFolder(std::string path);
  ~AtomicFolder();  // removes the temporary folder if commit() did not complete
  AtomicFolder(const AtomicFolder&) = delete;
  AtomicFolder& operator=(const AtomicFolder&) = delete;

  // Where to write the files while the folder is being built.
  const std::string& temporary() const { return tmp_; }
  // Replaces `path` (if it exists) by the temporary folder; OutputError on failure, with `path`
  // left as it was.
  void commit();

 private:
  OutputSection writing_;  // a stop deadline waits for the whole folder (io/interruption.hpp)
  std::string path_, tmp_;
  bool committed_ = false;
};

}  // namespace ttdyn::harness
