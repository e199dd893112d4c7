#pragma once
// Writes a file under a temporary name in the same folder (<path>.tmp<pid>) and renames it into
// place when complete, so an interrupted or failed write never leaves a half-written output: the
// reader sees the old file or the new one. Every write, the close and the rename are checked; a
// failure (full disk, EFBIG under `ulimit -f`, an unwritable folder) removes the temporary and
// throws OutputError naming the final path.
#include <sstream>
#include <string>

namespace ttdyn::harness {

class AtomicFile {
 public:
  // Creates the parent folder if needed. The text is held in memory: the temporary exists only
  // inside commit(), so an AtomicFile destroyed without commit leaves nothing on disk.
  explicit AtomicFile(std::string path);
  AtomicFile(const AtomicFile&) = delete;
  AtomicFile& operator=(const AtomicFile&) = delete;

  // The text to write (held in memory until commit).
  std::ostream& stream() { return text_; }
  // Writes the temporary, closes it and renames it to the final path; on failure removes it and
  // throws OutputError.
  void commit();

 private:
  std::string path_, tmp_;
  std::ostringstream text_;
};

// Writes `text` atomically to `path` (OutputError naming `path` on failure).
void write_file_atomically(const std::string& path, const std::string& text);

// The temporary name of `path` while it is written: "<path>.tmp<pid>".
std::string temporary_name(const std::string& path);

}  // namespace ttdyn::harness
