// Stage progress on stderr (progress.h): buffered until the delay passes, then one line per stage
// (or a line redrawn in place on a terminal), and the final total line.
#include "orbifold/core/progress.h"
#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdio>
#include "orbifold/core/errors.h"

namespace orb {

bool ProgressOptions::valid(std::string* why) const {
  auto bad = [&](const char* m) {
    if (why) *why = m;
    return false;
  };
  if (!(std::isfinite(delay_s) && delay_s >= 0)) return bad("progress delay_s must be finite and >= 0");
  if (!(std::isfinite(redraw_s) && redraw_s >= 0)) return bad("progress redraw_s must be finite and >= 0");
  return true;
}

namespace {

std::string seconds_text(double s) {
  char b[32];
  std::snprintf(b, sizeof b, s < 10 ? "%.2f s" : "%.1f s", s);
  return b;
}

std::atomic<ProgressReporter*> g_current{nullptr};

}  // namespace

ProgressReporter::ProgressReporter(const ProgressOptions& o, Sink sink, Clock clock)
    : opt_(o), sink_(std::move(sink)), clock_(std::move(clock)) {
  std::string why;
  if (!opt_.valid(&why)) throw InputError(why);
  if (!sink_)
    sink_ = [](const std::string& t) {
      std::fputs(t.c_str(), stderr);
      std::fflush(stderr);
    };
  if (!clock_)
    clock_ = [] {
      return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
    };
  t0_ = clock_();
}

double ProgressReporter::elapsed() const { return clock_() - t0_; }

std::string ProgressReporter::stage_line(const ProgressStage& s) const {
  return opt_.prefix + s.name + " " + seconds_text(s.seconds) + (s.detail.empty() ? "" : ", " + s.detail) +
         " (elapsed " + seconds_text(s.start + s.seconds) + ")";
}

void ProgressReporter::emit_locked(const std::string& text) {
  if (opt_.quiet) return;
  sink_(text);
}

void ProgressReporter::flush_pending_locked(double now) {
  if (!printing_ && now >= opt_.delay_s) printing_ = true;
  if (!printing_) return;
  for (; printed_stages_ < done_.size(); ++printed_stages_) {
    std::string text = stage_line(done_[printed_stages_]);
    if (opt_.terminal) text = "\r" + text + "\x1b[K";
    emit_locked(text + "\n");
    dirty_line_ = false;
  }
}

void ProgressReporter::end_stage() {
  std::lock_guard<std::mutex> lock(mu_);
  if (!running_) return;
  const double now = elapsed();
  done_.push_back({current_, current_start_, now - current_start_, current_detail_});
  running_ = false;
  flush_pending_locked(now);
}

void ProgressReporter::stage(const std::string& name) {
  end_stage();
  std::lock_guard<std::mutex> lock(mu_);
  current_ = name;
  current_detail_.clear();
  current_fraction_ = -1;
  current_start_ = elapsed();
  running_ = true;
  last_redraw_ = -1e300;
}

void ProgressReporter::redraw_locked(double now) {
  flush_pending_locked(now);
  if (!printing_ || !opt_.terminal || now - last_redraw_ < opt_.redraw_s) return;
  last_redraw_ = now;
  std::string line = "\r" + opt_.prefix + current_;
  if (current_fraction_ >= 0) {
    char pct[16];
    std::snprintf(pct, sizeof pct, "%3.0f%%", 100 * current_fraction_);
    line += std::string(" ") + pct;
  }
  if (!current_detail_.empty()) line += " " + current_detail_;
  emit_locked(line + " (elapsed " + seconds_text(now) + ")\x1b[K");
  dirty_line_ = true;
}

void ProgressReporter::fraction(double f) {
  std::lock_guard<std::mutex> lock(mu_);
  if (!running_) return;
  if (!(f >= 0)) f = 0;
  current_fraction_ = std::min(f, 1.0);
  redraw_locked(elapsed());
}

void ProgressReporter::detail(const std::string& text) {
  std::lock_guard<std::mutex> lock(mu_);
  if (!running_) return;
  current_detail_ = text;
  redraw_locked(elapsed());
}

void ProgressReporter::finish(const std::string& inside) {
  end_stage();
  std::lock_guard<std::mutex> lock(mu_);
  const double now = elapsed();
  flush_pending_locked(now);
  if (!printing_) return;
  std::string text = opt_.prefix + "total " + seconds_text(now) + (inside.empty() ? "" : " " + inside);
  if (opt_.terminal) text = "\r" + text + "\x1b[K";
  emit_locked(text + "\n");
  dirty_line_ = false;
}

std::vector<ProgressStage> ProgressReporter::stages() const {
  std::lock_guard<std::mutex> lock(mu_);
  return done_;
}

bool ProgressReporter::printed() const {
  std::lock_guard<std::mutex> lock(mu_);
  return printing_ && !opt_.quiet;
}

ProgressScope::ProgressScope(ProgressReporter* r) : previous_(g_current.exchange(r)) {}
ProgressScope::~ProgressScope() { g_current.store(previous_); }

void progress_stage(const char* name) {
  if (ProgressReporter* r = g_current.load()) r->stage(name);
}
void progress_fraction(double f) {
  if (ProgressReporter* r = g_current.load()) r->fraction(f);
}
void progress_detail(const std::string& text) {
  if (ProgressReporter* r = g_current.load()) r->detail(text);
}
bool progress_installed() { return g_current.load() != nullptr; }
void progress_end_stage() {
  if (ProgressReporter* r = g_current.load()) r->end_stage();
}

}  // namespace orb
