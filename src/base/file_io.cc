// SPDX-License-Identifier: GPL-3.0-or-later
// POSIX implementation of file_io.h.
#include "src/base/file_io.h"

#include <fcntl.h>
#include <sys/mman.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>

namespace meshpress {
namespace {

Status IoError(const std::string& what, const std::string& path) {
  return {ErrorCode::kIoError, what + " '" + path + "': " + std::strerror(errno)};
}

}  // namespace

Result<std::vector<std::uint8_t>> ReadFile(const std::string& path) {
  int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC);
  if (fd < 0) return IoError("cannot open", path);
  struct stat st {};
  if (::fstat(fd, &st) != 0) {
    Status s = IoError("cannot stat", path);
    ::close(fd);
    return s;
  }
  if (!S_ISREG(st.st_mode)) {
    ::close(fd);
    return Status(ErrorCode::kIoError, "not a regular file '" + path + "'");
  }
  std::vector<std::uint8_t> bytes(static_cast<std::size_t>(st.st_size));
  std::size_t done = 0;
  while (done < bytes.size()) {
    ssize_t n = ::read(fd, bytes.data() + done, bytes.size() - done);
    if (n < 0 && errno == EINTR) continue;
    if (n < 0) {
      Status s = IoError("cannot read", path);
      ::close(fd);
      return s;
    }
    if (n == 0) break;
    done += static_cast<std::size_t>(n);
  }
  bytes.resize(done);
  ::close(fd);
  return bytes;
}

Result<FileBytes> FileBytes::Open(const std::string& path) {
  FileBytes f;
  int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC);
  if (fd < 0) return IoError("cannot open", path);
  struct stat st {};
  if (::fstat(fd, &st) == 0 && S_ISREG(st.st_mode) && st.st_size > 0) {
    // MAP_POPULATE: map every page now, in one go, instead of one fault at a time.
    void* p = ::mmap(nullptr, static_cast<std::size_t>(st.st_size), PROT_READ,
                     MAP_PRIVATE | MAP_POPULATE, fd, 0);
    if (p != MAP_FAILED) {
      ::close(fd);
      f.data_ = static_cast<const std::uint8_t*>(p);
      f.size_ = static_cast<std::size_t>(st.st_size);
      f.mapped_ = true;
      return f;
    }
  }
  ::close(fd);
  ASSIGN_OR_RETURN(f.copy_, ReadFile(path));
  f.data_ = f.copy_.data();
  f.size_ = f.copy_.size();
  return f;
}

FileBytes& FileBytes::operator=(FileBytes&& other) noexcept {
  if (this == &other) return *this;
  if (mapped_) ::munmap(const_cast<std::uint8_t*>(data_), size_);
  mapped_ = other.mapped_;
  size_ = other.size_;
  copy_ = std::move(other.copy_);
  data_ = mapped_ ? other.data_ : copy_.data();
  other.mapped_ = false;
  other.data_ = nullptr;
  other.size_ = 0;
  return *this;
}

FileBytes::~FileBytes() {
  if (mapped_) ::munmap(const_cast<std::uint8_t*>(data_), size_);
}

Result<AtomicFile> AtomicFile::Create(const std::string& path) {
  AtomicFile f;
  f.path_ = path;
  f.tmp_ = path + ".tmp-XXXXXX";
  f.fd_ = ::mkstemp(f.tmp_.data());
  if (f.fd_ < 0) return IoError("cannot create a temporary file for", path);
  return f;
}

AtomicFile& AtomicFile::operator=(AtomicFile&& other) noexcept {
  if (this == &other) return *this;
  Discard();
  path_ = std::move(other.path_);
  tmp_ = std::move(other.tmp_);
  fd_ = other.fd_;
  other.fd_ = -1;
  return *this;
}

void AtomicFile::Discard() {
  if (fd_ < 0) return;
  ::close(fd_);
  ::unlink(tmp_.c_str());
  fd_ = -1;
}

Status AtomicFile::Fail(const char* what) {
  Status s = IoError(what, path_);
  Discard();
  return s;
}

Status AtomicFile::Write(std::span<const std::uint8_t> bytes) {
  if (fd_ < 0) return {ErrorCode::kIoError, "write after a failure or a commit of '" + path_ + "'"};
  std::size_t done = 0;
  while (done < bytes.size()) {
    ssize_t n = ::write(fd_, bytes.data() + done, bytes.size() - done);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) return Fail("cannot write");
    done += static_cast<std::size_t>(n);
  }
  return Status::Ok();
}

Status AtomicFile::Commit() {
  if (fd_ < 0) return {ErrorCode::kIoError, "commit after a failure of '" + path_ + "'"};
  if (::fchmod(fd_, 0644) != 0) return Fail("cannot set permissions of");
  const int fd = fd_;
  fd_ = -1;
  if (::close(fd) != 0) {
    Status s = IoError("cannot close", path_);
    ::unlink(tmp_.c_str());
    return s;
  }
  if (::rename(tmp_.c_str(), path_.c_str()) != 0) {
    Status s = IoError("cannot rename the temporary file to", path_);
    ::unlink(tmp_.c_str());
    return s;
  }
  return Status::Ok();
}

Status WriteFileAtomic(const std::string& path, std::span<const std::uint8_t> bytes) {
  ASSIGN_OR_RETURN(AtomicFile file, AtomicFile::Create(path));
  RETURN_IF_ERROR(file.Write(bytes));
  return file.Commit();
}

}  // namespace meshpress
