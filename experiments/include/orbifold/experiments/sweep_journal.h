#pragma once
// The resumable record of a sweep: DIR/sweep.rows.jsonl, one JSON row (sweep_table.h) per line,
// appended with one write() per line on a file opened with O_APPEND, so a killed sweep leaves
// only whole rows (a torn last line, if any, is ignored when read and closed off before the next
// append). The file is locked (flock) while a sweep appends: a second sweep into the same
// folder is refused.
#include <string>
#include <vector>
#include "orbifold/experiments/sweep_table.h"

namespace orb {

inline constexpr const char* kSweepJournalName = "sweep.rows.jsonl";

/// Reads every well-formed row of a journal in file order; `bad_lines` (if given) counts the
/// lines skipped (torn or malformed). A missing file gives no rows. Throws IOError if it exists
/// but cannot be read.
std::vector<SweepRow> read_sweep_journal(const std::string& path, int* bad_lines = nullptr);

class SweepJournal {
public:
  /// Opens (creating) the journal for appending and takes its lock. Throws InputError if another
  /// process holds the lock, IOError if it cannot be opened.
  explicit SweepJournal(const std::string& path);
  ~SweepJournal();
  SweepJournal(const SweepJournal&) = delete;
  SweepJournal& operator=(const SweepJournal&) = delete;

  /// The rows in the file when it was opened (file order).
  const std::vector<SweepRow>& existing() const { return existing_; }
  int bad_lines() const { return bad_lines_; }
  /// The open file (a forked worker closes it so that the lock dies with the sweep).
  int fd() const { return fd_; }
  /// Appends one row as one line with a single write(). Throws IOError.
  void append(const SweepRow& r);

private:
  std::string path_;
  int fd_ = -1;
  std::vector<SweepRow> existing_;
  int bad_lines_ = 0;
};

}  // namespace orb
