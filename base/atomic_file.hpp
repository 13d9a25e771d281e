#pragma once
// Output files are whole or absent: every file a verb writes (JSON results,
// CSV curves, VTK snapshots) is written to a temporary file in the target's
// folder, flushed to the disk (fsync) and then renamed over the target. POSIX
// rename within one filesystem is atomic, so a reader, a crash or a SIGKILL
// sees the old file (or none) or the complete new one, never a partial file.
// The fsync before the rename makes the same hold across a power cut: the
// data are on the disk before the new name is; the folder is synced after
// the rename so that the new name itself persists.
//
// Temporary files are named  .<target name>.tmp.<pid>.<random>  (hidden; the
// name cut to 200 bytes for long targets), so that the temporary file of a
// killed run is recognisable: before writing, the temporaries of the same
// target whose process is gone are removed (see remove_stale_temporaries).
//
// A character device (/dev/null) is written directly: there is no file to replace.
// Errors are ricecal::Error(error_id, target, message): a target that is a
// directory, a missing or unwritable folder, a read-only target, a failed
// write (disk full), each in words.
#include <filesystem>
#include <iosfwd>
#include <memory>
#include <string>
#include <string_view>

namespace ricecal {

// Writes `bytes` (text or binary) as the whole content of `target`.
void write_file_atomically(const std::filesystem::path& target, std::string_view bytes,
                           const std::string& error_id);

// Removes the temporary files of `target` left by writers that were killed:
// .<name>.tmp.<pid>.<random> (and <name>.tmp.<pid>, the form earlier versions
// wrote) whose process is no longer alive, or which were last written before
// the process now holding that pid started (the pid was reused, as happens in
// containers). Temporaries of live writers are kept. Returns how many were
// removed; never throws (a folder it cannot list has nothing it can remove).
std::size_t remove_stale_temporaries(const std::filesystem::path& target);

// A large output written piece by piece (a CSV curve, a VTK snapshot): the
// bytes go to the temporary file; commit() makes them the target. A writer
// destroyed without commit() (an exception, an interrupted run) removes its
// temporary file and leaves the target as it was.
//
//   AtomicFileWriter out("curve.csv", "sims.io.300");
//   out.stream() << "time_s,force_N\n";
//   for (...) out.stream() << t << ',' << f << '\n';
//   out.commit();
class AtomicFileWriter {
 public:
  // Checks the target and its folder, removes stale temporaries and creates
  // the temporary file; throws Error(error_id, target, ...) when it cannot.
  AtomicFileWriter(const std::filesystem::path& target, std::string error_id);
  ~AtomicFileWriter();  // removes the temporary file unless committed
  AtomicFileWriter(const AtomicFileWriter&) = delete;
  AtomicFileWriter& operator=(const AtomicFileWriter&) = delete;
  AtomicFileWriter(AtomicFileWriter&&) noexcept;
  AtomicFileWriter& operator=(AtomicFileWriter&&) noexcept;

  std::ostream& stream();             // buffered; a failed write is reported by commit()
  void write(std::string_view bytes);  // the same as stream() << bytes
  // Flushes, fsyncs, closes and renames the temporary file over the target;
  // throws Error (and removes the temporary) when any step fails. Once only.
  void commit();

  bool committed() const;
  const std::filesystem::path& target() const;     // the file replaced (symbolic links followed)
  const std::filesystem::path& temporary() const;  // empty for a device written directly

 private:
  struct State;
  std::unique_ptr<State> state_;
};

}  // namespace ricecal
