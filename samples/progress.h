// Progress of a long command on a terminal: one line on stderr, redrawn in place,
//   [##########                              ] 3/12 torus 1000000, 16 lights: gpu
// (done and total, then what runs now). Nothing at all is written when stderr is not a terminal,
// so logs and pipes see only the command's own output. Used by animate and the benches.
#pragma once
#include <iostream>
#include <string>

namespace svgen::cli {

// The line without the carriage return: a bar of `width` characters, done/total, then what (when
// not empty). done is clamped to [0, total]; total 0 shows a full bar.
std::string progressLine(int done, int total, const std::string& what, int width = 40);

bool stderrIsTerminal();

class Progress {
public:
    // Draws on out only where enabled (by default: when stderr is a terminal).
    explicit Progress(int total, bool enabled = stderrIsTerminal(), std::ostream& out = std::cerr);
    ~Progress();
    Progress(const Progress&) = delete;
    Progress& operator=(const Progress&) = delete;

    // Redraws the line at done/total with what is running now; at done == total the line ends.
    void show(int done, const std::string& what = "");
    // Erases a line being shown, so that the command's own output starts at the line's start;
    // the next show draws it again.
    void interrupt();
    bool enabled() const { return enabled_; }
    int total() const { return total_; }

private:
    int total_;
    bool enabled_;
    std::ostream& out_;
    bool drawn_ = false;  // a line is on the terminal, not yet ended
};

}  // namespace svgen::cli
