#pragma once
// Progress of a long command on stderr: the stage (read, check, cut, weights, assemble,
// factor/solve, measure, write, draw), a percentage for stages that report one, and the elapsed
// time. Nothing is printed for a command that ends within `delay_s`; past it, the stages done so
// far are printed and every later one as it ends. On a terminal the running stage is one line
// redrawn in place ("\r"); otherwise one line per finished stage. finish() prints the "total"
// line (full wall time, plus what the caller names inside it, e.g. the solve).
// A stage may carry a detail (e.g. "AMG-CG iteration 12" while it runs, "24 CG iterations" once
// done): shown after the percentage on a terminal and after the stage's time in its line.
// Library code reports through progress_stage / progress_fraction / progress_detail, which go to
// the reporter a ProgressScope installed (none installed: they do nothing). Thread-safe.
#include <functional>
#include <mutex>
#include <string>
#include <vector>

namespace orb {

struct ProgressOptions {
  bool quiet = false;      ///< print nothing at all (--quiet)
  bool terminal = false;   ///< redraw the running stage in place; else one line per finished stage
  double delay_s = 2.0;    ///< print only once the command has run this long
  double redraw_s = 0.1;   ///< terminal: at most one redraw per this many seconds
  std::string prefix = "orbifold: ";
  bool valid(std::string* why = nullptr) const;  ///< delay_s, redraw_s >= 0 and finite
};

/// One finished stage: name, start and duration (seconds since the reporter was made), and the
/// last detail reported during it ("" = none).
struct ProgressStage {
  std::string name;
  double start = 0, seconds = 0;
  std::string detail;
};

class ProgressReporter {
public:
  using Sink = std::function<void(const std::string&)>;  ///< receives text (whole lines, or a "\r" redraw)
  using Clock = std::function<double()>;                 ///< monotonic seconds
  /// Throws InputError if !o.valid(). Default sink: stderr; default clock: steady_clock.
  explicit ProgressReporter(const ProgressOptions& o = {}, Sink sink = nullptr, Clock clock = nullptr);
  /// Ends the running stage (if any) and starts `name`.
  void stage(const std::string& name);
  /// Fraction in [0, 1] of the running stage done (clamped; ignored without a running stage).
  void fraction(double f);
  /// What the running stage is doing or did (replaces the previous detail; ignored without a
  /// running stage), e.g. an iteration count.
  void detail(const std::string& text);
  /// Ends the running stage.
  void end_stage();
  /// Ends the running stage; if anything was printed (or the delay has passed), prints
  /// "total S s" followed by `inside` (e.g. "(solve 1.2 s)") when not empty.
  void finish(const std::string& inside = "");
  double elapsed() const;                     ///< seconds since construction
  std::vector<ProgressStage> stages() const;  ///< finished stages in order
  bool printed() const;                       ///< whether any line was printed

private:
  void emit_locked(const std::string& text);
  void redraw_locked(double now);
  void flush_pending_locked(double now);
  std::string stage_line(const ProgressStage& s) const;
  ProgressOptions opt_;
  Sink sink_;
  Clock clock_;
  double t0_ = 0;
  mutable std::mutex mu_;
  std::vector<ProgressStage> done_;
  size_t printed_stages_ = 0;  ///< done_[0, printed_stages_) have their line out
  bool printing_ = false;      ///< the delay has passed (or a line went out)
  bool running_ = false;
  std::string current_, current_detail_;
  double current_fraction_ = -1;  ///< < 0: none reported
  double current_start_ = 0, last_redraw_ = -1e300;
  bool dirty_line_ = false;    ///< terminal: a redrawn line without its newline is on screen
};

/// Installs `r` as the reporter progress_stage / progress_fraction go to, for the scope's life
/// (the previous one comes back after). r may be null (reports then go nowhere).
class ProgressScope {
public:
  explicit ProgressScope(ProgressReporter* r);
  ~ProgressScope();
  ProgressScope(const ProgressScope&) = delete;
  ProgressScope& operator=(const ProgressScope&) = delete;

private:
  ProgressReporter* previous_;
};

void progress_stage(const char* name);  ///< to the installed reporter, if any
void progress_fraction(double f);       ///< to the installed reporter, if any
void progress_detail(const std::string& text);  ///< to the installed reporter, if any
bool progress_installed();              ///< a reporter is installed (skip building details otherwise)
void progress_end_stage();              ///< to the installed reporter, if any

}  // namespace orb
