// An advisory lock on a file (flock(2)). The kernel drops it when the
// holder closes the file or dies, SIGKILL included, so a lock can never be
// left behind by a crashed process. Locks from two open() calls conflict
// even within one process.
//
// Shared file systems (cluster runs share a run folder between hosts):
// - NFS: the Linux client (2.6.12 and later) emulates flock() with a
//   whole-file POSIX byte-range lock held by the server's lock manager
//   (NLM for NFSv3, the protocol itself for NFSv4), so locks do conflict
//   between hosts. They also conflict with fcntl() locks on the same file,
//   and a host that crashes holds its locks until the server notices (the
//   NFSv4 lease, 90 s by default; NLM at the client's reboot), not at once.
//   Mounted with `nolock` or `local_lock=flock|all`, locks are local to one
//   host and protect nothing between hosts.
// - Lustre: flock() is coherent between clients only when mounted with
//   `-o flock`; `-o localflock` makes it local to one node; with neither
//   (`noflock`, the default) flock() fails with ENOSYS, which is an error
//   here ("cannot lock ...").
// Run shards of one sweep on several hosts only where locks are coherent
// between them; otherwise give each host its own --out and merge them with
// `limbmpc report`.
#pragma once

#include <filesystem>
#include <optional>

namespace limbmpc {

class FileLock {
 public:
  enum class Mode { shared, exclusive };

  // Creates the file if needed. try_lock returns nullopt when another
  // holder's lock conflicts; lock waits for it. Both throw
  // std::runtime_error when the file cannot be opened.
  static std::optional<FileLock> try_lock(const std::filesystem::path& path, Mode mode);
  static FileLock lock(const std::filesystem::path& path, Mode mode);

  // Converts the held lock (waits). Not atomic: flock drops the old lock
  // before it takes the new one, so another process may take a lock in
  // between. Callers that need no gap serialise with a second lock
  // (RunFolder holds .locks/open around it).
  void relock(Mode mode);

  FileLock(FileLock&& other) noexcept;
  FileLock& operator=(FileLock&& other) noexcept;
  FileLock(const FileLock&) = delete;
  FileLock& operator=(const FileLock&) = delete;
  ~FileLock();

 private:
  explicit FileLock(int fd) : fd_(fd) {}
  int fd_ = -1;
};

}  // namespace limbmpc
