#include "emusim/foundation/Progress.h"

#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <iostream>

namespace emusim {

namespace {

double steadySeconds() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

constexpr double kTerminalRefresh_s = 0.2;

}  // namespace

Progress::Progress(std::string what, std::size_t total, std::string unit, Options options)
    : what_(std::move(what)), unit_(std::move(unit)), options_(std::move(options)), fraction_(total, 0.0) {
  if (!options_.out) options_.out = &std::cerr;
  if (!options_.clock_s) options_.clock_s = steadySeconds;
  start_ = lastLine_ = options_.clock_s();
}

Progress::~Progress() {
  // Not finished: the work stopped (an error on its way). No last line, so the error is the
  // program's one line on stderr; only an open terminal line is ended, for the error to start
  // on its own line.
  try {
    const std::lock_guard<std::mutex> lock(mutex_);
    if (!finished_ && lineOpen_) *options_.out << '\n' << std::flush;
  } catch (...) {
  }
}

bool Progress::stderrIsTerminal() { return isatty(STDERR_FILENO) == 1; }

Progress::Options Progress::onStderr(double logEvery_s) {
  Options o;
  o.out = &std::cerr;
  o.terminal = stderrIsTerminal();
  o.logEvery_s = logEvery_s;
  return o;
}

std::string Progress::formatDuration(double seconds) {
  const long s = std::lround(std::max(0.0, seconds));
  char b[48];
  if (s < 60) std::snprintf(b, sizeof b, "%ld s", s);
  else if (s < 3600) std::snprintf(b, sizeof b, "%ld min %02ld s", s / 60, s % 60);
  else std::snprintf(b, sizeof b, "%ld h %02ld min", s / 3600, (s % 3600) / 60);
  return b;
}

std::string Progress::lineLocked(double now) const {
  double sum = 0;
  for (double f : fraction_) sum += f;
  const double total = static_cast<double>(fraction_.size());
  const double part = total > 0 ? sum / total : 1.0, elapsed = now - start_;
  char percent[16];
  std::snprintf(percent, sizeof percent, "%.0f %%", std::floor(100 * part));
  std::string line = what_ + ": " + std::to_string(done_) + "/" + std::to_string(fraction_.size()) + " " + unit_ + ", " +
                     percent + ", " + formatDuration(elapsed) + " elapsed";
  if (done_ < fraction_.size())
    line += part > 0 ? ", about " + formatDuration(elapsed / part * (1 - part)) + " left" : ", time left not yet known";
  return line;
}

void Progress::writeLocked(double now, bool last) {
  std::ostream& out = *options_.out;
  if (options_.terminal) {
    out << '\r' << lineLocked(now) << "\033[K";
    if (last) out << '\n';
    lineOpen_ = !last;
  } else {
    out << lineLocked(now) << '\n';
  }
  out.flush();
  lastLine_ = now;
  doneAtLastLine_ = done_;
}

void Progress::itemProgress(std::size_t k, double fraction) {
  const std::lock_guard<std::mutex> lock(mutex_);
  if (finished_ || k >= fraction_.size()) return;
  fraction = std::clamp(std::isfinite(fraction) ? fraction : 0.0, 0.0, 1.0);
  if (fraction < fraction_[k]) return;  // a part done is not undone (a retried phase)
  if (fraction == 1.0 && fraction_[k] < 1.0) ++done_;
  fraction_[k] = fraction;
  const double now = options_.clock_s();
  const bool due = options_.terminal ? now - lastLine_ >= kTerminalRefresh_s || done_ == fraction_.size()
                                     : now - lastLine_ >= options_.logEvery_s ||
                                           (options_.logEveryItems > 0 && done_ >= doneAtLastLine_ + options_.logEveryItems);
  if (due && !(done_ == fraction_.size() && !options_.terminal)) writeLocked(now, false);
}

void Progress::print(std::ostream& to, const std::string& text) {
  whilePrinting([&] { to << text << std::flush; });
}

void Progress::whilePrinting(const std::function<void()>& write) {
  const std::lock_guard<std::mutex> lock(mutex_);
  if (lineOpen_) *options_.out << "\r\033[K" << std::flush;
  write();
  if (lineOpen_) writeLocked(options_.clock_s(), false);
}

void Progress::finish() {
  const std::lock_guard<std::mutex> lock(mutex_);
  if (finished_) return;
  finished_ = true;
  writeLocked(options_.clock_s(), true);
}

}  // namespace emusim
