// A run's output files, all or none. Each output is checked before any work (check: its folder
// exists and a file can be created and written there), written under a temporary name beside its
// target (add), and renamed onto the target only when the whole run has succeeded (commit). A run
// that fails or throws leaves no new file and no temporary one, and a file already at a target
// path stays as it was; SIGINT and SIGTERM remove the temporaries before the process dies of the
// signal. A run commits its files one rename at a time, each atomic: a crash inside commit itself
// can leave some targets renamed and others not, never a half-written file.
#pragma once
#include <memory>
#include <string>
#include <vector>

namespace svgen::cli {

class OutputFiles {
public:
    // At most one alive at a time in a process (the signal handlers serve it); installs them.
    OutputFiles();
    // Removes every temporary not committed, restores the previous signal handlers.
    ~OutputFiles();
    OutputFiles(const OutputFiles&) = delete;
    OutputFiles& operator=(const OutputFiles&) = delete;

    // Throws UsageError "FLAG: cannot write 'PATH': WHY" unless path's folder exists and a new file
    // can be created and written there, and path is not a folder. Creates nothing that stays.
    static void check(const std::string& path, const std::string& flag);

    // Makes folder dir (and any missing parents) for this run's outputs, UsageError "FLAG: ..." when
    // it cannot; the folders it made are removed again unless the run commits.
    void folder(const std::string& dir, const std::string& flag);

    // The temporary file to write for target (same folder, same extension, so writers that pick a
    // format by the name pick the same one); it is removed unless commit renames it onto target.
    std::string add(const std::string& target);

    // Renames every temporary onto its target, in the order added. Throws UsageError when a rename
    // fails (the remaining temporaries are then removed by the destructor).
    void commit();

    struct Entry;

private:
    Entry* entries_ = nullptr;  // newest first; read by the signal handler
    unsigned long serial_ = 0;
    std::vector<std::string> madeFolders_;  // outermost first
    bool committed_ = false;
};

// Writes text to path (typically a temporary from OutputFiles::add); UsageError when it cannot.
void writeText(const std::string& path, const std::string& text);

}  // namespace svgen::cli
