#include "core/output/writer_lock.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <stdexcept>
#include <utility>

namespace spinflate::output {

WriterLock WriterLock::acquire(const std::string& path, bool create_if_missing) {
  // O_NONBLOCK: the caller has refused FIFOs and devices (check_replaceable), but an open must
  // never hang on one that appeared since.
  bool created = false;
  int fd = ::open(path.c_str(), O_RDWR | O_CLOEXEC | O_NONBLOCK);
  if (fd < 0 && errno == ENOENT && create_if_missing) {
    fd = ::open(path.c_str(), O_RDWR | O_CREAT | O_EXCL | O_CLOEXEC | O_NONBLOCK, 0666);
    created = fd >= 0;
    if (fd < 0 && errno == EEXIST) fd = ::open(path.c_str(), O_RDWR | O_CLOEXEC | O_NONBLOCK);  // lost a race: it is there now
  }
  if (fd < 0) throw std::runtime_error("cannot open '" + path + "' for writing: " + std::strerror(errno));
  struct flock claim {};
  claim.l_type = F_WRLCK;
  claim.l_whence = SEEK_SET;
  claim.l_start = 0;
  claim.l_len = 0;  // the whole file, however long it grows
  if (::fcntl(fd, F_OFD_SETLK, &claim) != 0) {
    const int error = errno;
    ::close(fd);
    if (error == EAGAIN || error == EACCES) {
      throw std::runtime_error("'" + path + "' is being written by another run (it holds the file's write lock): "
                               "wait for that run to end, or write elsewhere with -o");
    }
    throw std::runtime_error("cannot lock '" + path + "' for writing: " + std::strerror(error));
  }
  return WriterLock(fd, created);
}

WriterLock::~WriterLock() { release(); }

WriterLock::WriterLock(WriterLock&& other) noexcept
    : fd_(std::exchange(other.fd_, -1)), created_(std::exchange(other.created_, false)) {}

WriterLock& WriterLock::operator=(WriterLock&& other) noexcept {
  if (this != &other) {
    release();
    fd_ = std::exchange(other.fd_, -1);
    created_ = std::exchange(other.created_, false);
  }
  return *this;
}

void WriterLock::release() {
  if (fd_ >= 0) ::close(fd_);  // closing the description drops its lock
  fd_ = -1;
}

}  // namespace spinflate::output
