#include "progress.h"

#include <unistd.h>

#include <algorithm>

namespace svgen::cli {

std::string progressLine(int done, int total, const std::string& what, int width) {
    width = std::max(1, width);
    done = std::clamp(done, 0, std::max(total, 0));
    const int filled = total > 0 ? int(int64_t(done) * width / total) : width;
    std::string line = "[" + std::string(size_t(filled), '#') + std::string(size_t(width - filled), ' ') + "] " +
                       std::to_string(done) + "/" + std::to_string(std::max(total, 0));
    if (!what.empty()) line += " " + what;
    return line;
}

bool stderrIsTerminal() { return isatty(STDERR_FILENO) != 0; }

Progress::Progress(int total, bool enabled, std::ostream& out) : total_(total), enabled_(enabled), out_(out) {}

Progress::~Progress() {
    if (drawn_) out_ << "\n" << std::flush;
}

void Progress::show(int done, const std::string& what) {
    if (!enabled_) return;
    // \033[K erases what a longer previous line left to the right.
    out_ << "\r" << progressLine(done, total_, what) << "\033[K";
    drawn_ = done < total_;
    if (!drawn_) out_ << "\n";
    out_ << std::flush;
}

void Progress::interrupt() {
    if (!enabled_ || !drawn_) return;
    out_ << "\r\033[K" << std::flush;
    drawn_ = false;
}

}  // namespace svgen::cli
