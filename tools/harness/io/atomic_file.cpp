#include "tools/harness/io/atomic_file.hpp"

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <system_error>

#include <fcntl.h>
#include <unistd.h>

#include "tools/harness/io/interruption.hpp"
#include "tools/harness/io/output_error.hpp"

namespace ttdyn::harness {

std::string output_failure(const std::string& what, const std::string& path, int err) {
  return "cannot " + what + " " + path + ": " + std::strerror(err);
}

void create_output_folder(const std::string& dir) {
  if (dir.empty()) return;
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  if (ec) throw OutputError(output_failure("create the folder", dir, ec.value()));
}

void remove_output_file(const std::string& path) {
  if (::unlink(path.c_str()) != 0 && errno != ENOENT)
    throw OutputError(output_failure("remove", path, errno));
}

std::string temporary_name(const std::string& path) {
  return path + ".tmp" + std::to_string(::getpid());
}

AtomicFile::AtomicFile(std::string path) : path_(std::move(path)), tmp_(temporary_name(path_)) {
  create_output_folder(std::filesystem::path(path_).parent_path().string());
}

namespace {

// write(2) until everything is written; false with errno set on failure (a short write of a
// full disk is retried and then reports ENOSPC; EFBIG likewise).
bool write_all(int fd, const char* data, std::size_t size) {
  while (size > 0) {
    const ssize_t n = ::write(fd, data, size);
    if (n < 0) {
      if (errno == EINTR) continue;
      return false;
    }
    data += n;
    size -= static_cast<std::size_t>(n);
  }
  return true;
}

}  // namespace

namespace {

// Writes the temporary, closes it and renames it to `path`; on any failure the temporary is
// removed and OutputError names `path`.
void write_and_rename(const std::string& path, const std::string& tmp, const std::string& text) {
  const OutputSection writing;  // a stop deadline waits for this file (io/interruption.hpp)
  const int fd = ::open(tmp.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0666);
  if (fd < 0) throw OutputError(output_failure("write", path, errno));
  int err = 0;
  if (!write_all(fd, text.data(), text.size())) err = errno;
  // close() reports write errors that some file systems (NFS, quotas) only notice at the end.
  if (::close(fd) != 0 && err == 0) err = errno;
  if (err == 0 && std::rename(tmp.c_str(), path.c_str()) != 0) err = errno;
  if (err != 0) {
    ::unlink(tmp.c_str());
    throw OutputError(output_failure("write", path, err));
  }
}

}  // namespace

void AtomicFile::commit() { write_and_rename(path_, tmp_, text_.str()); }

void write_file_atomically(const std::string& path, const std::string& text) {
  create_output_folder(std::filesystem::path(path).parent_path().string());
  write_and_rename(path, temporary_name(path), text);
}

}  // namespace ttdyn::harness
