// The sweep journal: whole-line appends under an exclusive lock.
#include "orbifold/experiments/sweep_journal.h"
#include <fcntl.h>
#include <sys/file.h>
#include <sys/stat.h>
#include <unistd.h>
#include <cerrno>
#include <cstring>
#include <fstream>
#include <sstream>
#include "orbifold/core/errors.h"
#include "orbifold/core/io.h"

namespace orb {

std::vector<SweepRow> read_sweep_journal(const std::string& path, int* bad_lines) {
  std::vector<SweepRow> rows;
  int bad = 0;
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    struct stat st {};
    if (::stat(path.c_str(), &st) == 0) throw IOError(path + ": cannot read the sweep journal");
    if (bad_lines) *bad_lines = 0;
    return rows;
  }
  std::stringstream ss;
  ss << in.rdbuf();
  const std::string text = ss.str();
  size_t b = 0;
  while (b < text.size()) {
    const size_t e = text.find('\n', b);
    if (e == std::string::npos) {  // torn last line: never completed
      ++bad;
      break;
    }
    const std::string line = text.substr(b, e - b);
    b = e + 1;
    if (line.empty()) continue;
    try {
      rows.push_back(sweep_row_from_json(nlohmann::json::parse(line)));
    } catch (const std::exception&) {
      ++bad;
    }
  }
  if (bad_lines) *bad_lines = bad;
  return rows;
}

SweepJournal::SweepJournal(const std::string& path) : path_(path) {
  fd_ = ::open(path.c_str(), O_WRONLY | O_APPEND | O_CREAT | O_CLOEXEC, 0644);
  if (fd_ < 0) throw IOError(path + ": cannot open the sweep journal (" + std::strerror(errno) + ")");
  // A worker forked just before its sweep was killed holds the lock until it has closed its
  // copy of the file (its first action): wait a moment before calling the folder busy.
  bool locked = false;
  for (int attempt = 0; attempt < 40 && !locked; ++attempt) {
    locked = ::flock(fd_, LOCK_EX | LOCK_NB) == 0;
    if (!locked) ::usleep(50000);
  }
  if (!locked) {
    ::close(fd_);
    fd_ = -1;
    throw InputError(path + ": another sweep is writing this folder (its journal is locked); wait for it or choose "
                     "another --out");
  }
  existing_ = read_sweep_journal(path, &bad_lines_);
  // A torn last line (killed mid-write) is closed off so the next row starts on its own line.
  std::ifstream in(path, std::ios::binary | std::ios::ate);
  const auto size = static_cast<long long>(in.tellg());
  if (size > 0) {
    in.seekg(size - 1);
    char last = '\n';
    in.get(last);
    if (last != '\n' && ::write(fd_, "\n", 1) != 1) throw IOError(path + ": cannot write (" + std::strerror(errno) + ")");
  }
}

SweepJournal::~SweepJournal() {
  if (fd_ >= 0) ::close(fd_);  // closing releases the lock
}

void SweepJournal::append(const SweepRow& r) {
  const std::string line = sweep_row_to_json(r).dump() + "\n";
  const ssize_t n = ::write(fd_, line.data(), line.size());
  if (n != static_cast<ssize_t>(line.size()))
    throw IOError(path_ + ": cannot append a row (" + (n < 0 ? std::string(std::strerror(errno)) : "short write") + ")");
}

}  // namespace orb
