#include "harness/report/progress.h"

#include <cmath>

namespace glc {
namespace {

std::string clock_text(double seconds) {
  const long s = std::lround(seconds);
  char buf[32];
  std::snprintf(buf, sizeof buf, "%ld:%02ld", s / 60, s % 60);
  return buf;
}

}  // namespace

Progress::Progress(int total, std::FILE* out, bool terminal)
    : total_(total), out_(out), terminal_(terminal) {}

double Progress::elapsed_seconds() const {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
}

std::string Progress::line(int done, int total, double elapsed) {
  const int width = static_cast<int>(std::to_string(total).size());
  const int percent = total ? done * 100 / total : 100;
  // The ETA assumes the remaining cases take as long on average as the finished ones.
  const std::string eta = done ? clock_text(elapsed / done * (total - done)) : "?";
  char buf[128];
  std::snprintf(buf, sizeof buf, "[%*d/%d] %3d%% elapsed %s ETA %s", width, done, total, percent,
                clock_text(elapsed).c_str(), eta.c_str());
  return buf;
}

void Progress::case_done(const std::string& name, const std::string& outcome) {
  ++done_;
  const std::string text = line(done_, total_, elapsed_seconds()) + "  " + outcome + "  " + name;
  if (terminal_)
    std::fprintf(out_, "\r\033[K%s", text.c_str());
  else
    std::fprintf(out_, "%s\n", text.c_str());
  std::fflush(out_);
}

void Progress::note(const std::string& text) {
  std::fprintf(out_, "%s%s\n", terminal_ ? "\r\033[K" : "", text.c_str());
  std::fflush(out_);
}

void Progress::finish() {
  if (terminal_ && done_ > 0) std::fprintf(out_, "\n");
  std::fflush(out_);
}

}  // namespace glc
