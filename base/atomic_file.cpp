#include "base/atomic_file.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <ostream>
#include <random>
#include <streambuf>
#include <vector>

#include "base/detail/temporary_name.hpp"
#include "base/error.hpp"

namespace ricecal {

namespace {

namespace fs = std::filesystem;

std::string why(int e) { return std::strerror(e); }

// Writes all of [p, p + n), retrying after signals and short writes; 0 or the errno.
int write_all(int fd, const char* p, std::size_t n) {
  while (n > 0) {
    const ssize_t w = ::write(fd, p, n);
    if (w < 0) {
      if (errno == EINTR) continue;
      return errno;
    }
    p += w;
    n -= static_cast<std::size_t>(w);
  }
  return 0;
}

// An ostream buffer over a file descriptor that keeps the first write error.
class DescriptorBuffer : public std::streambuf {
 public:
  explicit DescriptorBuffer(int fd) : fd_(fd), buffer_(std::size_t{1} << 16) {
    setp(buffer_.data(), buffer_.data() + buffer_.size());
  }
  int error() const { return error_; }
  bool drain() {
    if (error_ == 0) error_ = write_all(fd_, pbase(), static_cast<std::size_t>(pptr() - pbase()));
    setp(buffer_.data(), buffer_.data() + buffer_.size());
    return error_ == 0;
  }

 protected:
  int_type overflow(int_type ch) override {
    if (!drain()) return traits_type::eof();
    if (!traits_type::eq_int_type(ch, traits_type::eof())) {
      *pptr() = traits_type::to_char_type(ch);
      pbump(1);
    }
    return traits_type::not_eof(ch);
  }
  std::streamsize xsputn(const char* s, std::streamsize n) override {
    const auto room = static_cast<std::streamsize>(epptr() - pptr());
    if (n <= room) {
      std::memcpy(pptr(), s, static_cast<std::size_t>(n));
      pbump(static_cast<int>(n));
      return n;
    }
    if (!drain()) return 0;
    if (n < static_cast<std::streamsize>(buffer_.size())) return xsputn(s, n);
    error_ = write_all(fd_, s, static_cast<std::size_t>(n));  // large pieces bypass the buffer
    return error_ == 0 ? n : 0;
  }
  int sync() override { return drain() ? 0 : -1; }

 private:
  int fd_;
  std::vector<char> buffer_;
  int error_ = 0;
};

// The file to replace: symbolic links followed, so that a link keeps pointing at the new content.
fs::path resolved_target(const fs::path& target) {
  std::error_code ec;
  if (fs::is_symlink(fs::symlink_status(target, ec))) {
    const fs::path real = fs::weakly_canonical(target, ec);
    if (!ec) return real;
  }
  return target;
}

fs::path folder_of(const fs::path& target) {
  return target.parent_path().empty() ? fs::path(".") : target.parent_path();
}

// Refuses a target that cannot be replaced by a file; returns true for a character device.
bool check_target(const fs::path& target, const std::string& error_id) {
  const std::string where = target.string();
  const std::string name = target.filename().string();
  if (name.empty() || name == "." || name == "..")
    throw Error(error_id, where, "is a directory; give the path of a file to write");
  struct stat st {};
  if (::stat(target.c_str(), &st) == 0) {
    if (S_ISDIR(st.st_mode)) throw Error(error_id, where, "is a directory; give the path of a file to write");
    if (S_ISCHR(st.st_mode)) return true;
    if (!S_ISREG(st.st_mode))
      throw Error(error_id, where, "is a pipe, socket or device, not a regular file; give the path of a file to write");
    if (::access(target.c_str(), W_OK) != 0 && errno == EACCES)
      throw Error(error_id, where, "the file is read-only; make it writable or give another path");
    return false;
  }
  const int e = errno;
  const fs::path folder = folder_of(target);
  struct stat dir {};
  if (::stat(folder.c_str(), &dir) != 0) {
    if (errno == ENOENT)
      throw Error(error_id, where, "the folder " + folder.string() + " does not exist; create it or give another path");
    throw Error(error_id, where, "cannot use the folder " + folder.string() + ": " + why(errno));
  }
  if (!S_ISDIR(dir.st_mode)) throw Error(error_id, where, folder.string() + " is not a folder; give another path");
  if (e != ENOENT) throw Error(error_id, where, "cannot write the file: " + why(e));
  return false;
}

}  // namespace

struct AtomicFileWriter::State {
  fs::path target, temporary;
  std::string error_id;
  int fd = -1;
  bool direct = false;  // a character device, written in place
  bool committed = false;
  std::unique_ptr<DescriptorBuffer> buffer;
  std::unique_ptr<std::ostream> stream;

  [[noreturn]] void fail(const std::string& message) {
    discard();
    throw Error(error_id, target.string(), message);
  }
  void discard() noexcept {
    if (fd >= 0) ::close(fd);
    fd = -1;
    if (!direct && !temporary.empty()) ::unlink(temporary.c_str());
  }
};

AtomicFileWriter::AtomicFileWriter(const fs::path& target, std::string error_id) : state_(std::make_unique<State>()) {
  State& s = *state_;
  s.error_id = std::move(error_id);
  if (target.empty()) throw Error(s.error_id, "(empty path)", "no output file given; give the path of a file");
  s.target = resolved_target(target);
  s.direct = check_target(s.target, s.error_id);
  if (s.direct) {
    s.fd = ::open(s.target.c_str(), O_WRONLY | O_CLOEXEC);
    if (s.fd < 0) throw Error(s.error_id, s.target.string(), "cannot open the device: " + why(errno));
  } else {
    remove_stale_temporaries(s.target);
    const fs::path folder = folder_of(s.target);
    std::random_device entropy;
    for (int attempt = 0; s.fd < 0; ++attempt) {
      s.temporary = folder / detail::temporary_name(s.target, static_cast<long>(::getpid()), entropy());
      s.fd = ::open(s.temporary.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0666);
      if (s.fd >= 0) break;
      const int e = errno;
      if (e == EEXIST && attempt < 16) continue;
      s.temporary.clear();
      if (e == EACCES || e == EPERM || e == EROFS)
        throw Error(s.error_id, s.target.string(),
                    "cannot create a file in the folder " + folder.string() + ": " + why(e) +
                        "; choose a folder you can write to");
      throw Error(s.error_id, s.target.string(), "cannot create a file beside it: " + why(e));
    }
    // A replaced file keeps its permissions.
    struct stat old {};
    if (::stat(s.target.c_str(), &old) == 0) (void)::fchmod(s.fd, old.st_mode & 07777);
  }
  s.buffer = std::make_unique<DescriptorBuffer>(s.fd);
  s.stream = std::make_unique<std::ostream>(s.buffer.get());
}

AtomicFileWriter::~AtomicFileWriter() {
  if (state_ && !state_->committed) state_->discard();
}

AtomicFileWriter::AtomicFileWriter(AtomicFileWriter&&) noexcept = default;

AtomicFileWriter& AtomicFileWriter::operator=(AtomicFileWriter&& other) noexcept {
  if (this != &other) {
    if (state_ && !state_->committed) state_->discard();
    state_ = std::move(other.state_);
  }
  return *this;
}

std::ostream& AtomicFileWriter::stream() { return *state_->stream; }

void AtomicFileWriter::write(std::string_view bytes) { state_->stream->write(bytes.data(), static_cast<std::streamsize>(bytes.size())); }

void AtomicFileWriter::commit() {
  State& s = *state_;
  if (s.committed || s.fd < 0) throw Error(s.error_id, s.target.string(), "the file was already written (commit twice)");
  s.stream->flush();
  if (!s.buffer->drain() || s.buffer->error() != 0)
    s.fail("writing failed: " + why(s.buffer->error()) + "; the file was not replaced");
  if (!s.direct && ::fsync(s.fd) != 0) s.fail("writing failed (fsync): " + why(errno) + "; the file was not replaced");
  const int fd = s.fd;
  s.fd = -1;
  if (::close(fd) != 0 && !s.direct) s.fail("writing failed (close): " + why(errno) + "; the file was not replaced");
  if (!s.direct) {
    if (::rename(s.temporary.c_str(), s.target.c_str()) != 0) {
      const int e = errno;
      if (e == EISDIR) s.fail("is a directory; give the path of a file to write");
      s.fail("cannot replace the file: " + why(e));
    }
    // Persist the new name (best effort: some filesystems cannot sync a folder).
    const int dir = ::open(folder_of(s.target).c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
    if (dir >= 0) {
      (void)::fsync(dir);
      ::close(dir);
    }
  }
  s.committed = true;
}

bool AtomicFileWriter::committed() const { return state_->committed; }
const fs::path& AtomicFileWriter::target() const { return state_->target; }
const fs::path& AtomicFileWriter::temporary() const { return state_->temporary; }

std::size_t remove_stale_temporaries(const fs::path& target) {
  const fs::path folder = folder_of(target);
  std::error_code ec;
  fs::directory_iterator it(folder, ec), end;
  std::size_t removed = 0;
  for (; !ec && it != end; it.increment(ec)) {
    const std::string name = it->path().filename().string();
    const auto pid = detail::temporary_owner(target, name);
    if (!pid) continue;
    struct stat st {};
    if (::lstat(it->path().c_str(), &st) != 0 || !S_ISREG(st.st_mode)) continue;
    const double modified_s = static_cast<double>(st.st_mtim.tv_sec) + 1e-9 * static_cast<double>(st.st_mtim.tv_nsec);
    if (detail::may_be_writing(*pid, modified_s)) continue;
    if (::unlink(it->path().c_str()) == 0) ++removed;
  }
  return removed;
}

void write_file_atomically(const fs::path& target, std::string_view bytes, const std::string& error_id) {
  AtomicFileWriter out(target, error_id);
  out.write(bytes);
  out.commit();
}

}  // namespace ricecal
