// One writer per transient file. The transient journal is written in place (not staged and
// renamed like the modal and sweep files), so two runs with one -o would interleave their frames
// under one set of attributes. A WriterLock is an exclusive claim on the file, held while the
// writer lives and released by the kernel when the process ends, however it ends (no stale lock
// after kill -9).
//
// It is an open-file-description lock (Linux fcntl F_OFD_SETLK), chosen because it is
// independent of the flock() locks HDF5 and h5py take: readers of a running journal (h5py with
// default settings, read_last_frame) are not blocked; and, unlike classic POSIX record locks,
// it is not dropped when some other descriptor of the same file is closed in this process, and
// two writers in one process (e.g. the Python module) exclude each other too.
#pragma once

#include <string>

namespace spinflate::output {

class WriterLock {
 public:
  /// Claims `path` for writing, creating it empty when it does not exist and
  /// `create_if_missing` (so that the claim holds from before HDF5 creates the file: that
  /// truncates the same inode). Throws std::runtime_error when it cannot be opened, and
  /// before anything is written, when another writer holds the claim:
  /// "'<path>' is being written by another run ...". created() says whether this call made it.
  static WriterLock acquire(const std::string& path, bool create_if_missing = true);

  WriterLock() = default;
  ~WriterLock();
  WriterLock(WriterLock&& other) noexcept;
  WriterLock& operator=(WriterLock&& other) noexcept;
  WriterLock(const WriterLock&) = delete;
  WriterLock& operator=(const WriterLock&) = delete;

  bool held() const { return fd_ >= 0; }
  bool created() const { return created_; }
  /// Gives up the claim now (also done by the destructor).
  void release();

 private:
  WriterLock(int fd, bool created) : fd_(fd), created_(created) {}
  int fd_ = -1;
  bool created_ = false;
};

}  // namespace spinflate::output
