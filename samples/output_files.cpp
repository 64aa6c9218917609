#include "output_files.h"

#include <atomic>
#include <cerrno>
#include <csignal>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <vector>

#include <fcntl.h>
#include <unistd.h>

#include "usage_error.h"

namespace svgen::cli {

// Entries are published to the signal handler through an atomic head and never changed after, but
// for `live`; they are freed only after the handler is uninstalled.
struct OutputFiles::Entry {
    std::string target, temp;
    std::atomic<bool> live{true};
    Entry* next = nullptr;
};

namespace {

// The one OutputFiles alive (its newest entry) and whether there is one: what the handler reads.
std::atomic<OutputFiles::Entry*> g_head{nullptr};
std::atomic<bool> g_alive{false};
struct sigaction g_previous[2];
constexpr int kSignals[2] = {SIGINT, SIGTERM};

void removeTemporaries(int sig) {
    for (OutputFiles::Entry* e = g_head.load(); e; e = e->next)
        if (e->live.load()) unlink(e->temp.c_str());  // async-signal-safe
    signal(sig, SIG_DFL);
    raise(sig);
}

std::filesystem::path folderOf(const std::string& path) {
    const std::filesystem::path parent = std::filesystem::path(path).parent_path();
    return parent.empty() ? std::filesystem::path(".") : parent;
}

}  // namespace

OutputFiles::OutputFiles() {
    if (g_alive.exchange(true)) throw std::logic_error("OutputFiles: one run's outputs at a time");
    struct sigaction action {};
    action.sa_handler = removeTemporaries;
    sigemptyset(&action.sa_mask);
    for (int i = 0; i < 2; ++i) sigaction(kSignals[i], &action, &g_previous[i]);
}

OutputFiles::~OutputFiles() {
    for (Entry* e = entries_; e; e = e->next)
        if (e->live.exchange(false)) unlink(e->temp.c_str());
    for (int i = 0; i < 2; ++i) sigaction(kSignals[i], &g_previous[i], nullptr);
    g_head.store(nullptr);
    if (!committed_)
        for (auto it = madeFolders_.rbegin(); it != madeFolders_.rend(); ++it) {
            std::error_code ec;
            std::filesystem::remove(*it, ec);  // only when empty
        }
    while (entries_) {
        Entry* next = entries_->next;
        delete entries_;
        entries_ = next;
    }
    g_alive.store(false);
}

void OutputFiles::check(const std::string& path, const std::string& flag) {
    const std::string what = flag + ": cannot write '" + path + "': ";
    if (path.empty()) throw UsageError(flag + ": the path is empty");
    std::error_code ec;
    if (std::filesystem::is_directory(path, ec)) throw UsageError(what + "it is a folder");
    const std::filesystem::path folder = folderOf(path);
    if (!std::filesystem::exists(folder, ec)) throw UsageError(what + "no folder '" + folder.string() + "'");
    if (!std::filesystem::is_directory(folder, ec)) throw UsageError(what + "'" + folder.string() + "' is not a folder");
    const std::string probe = (folder / (".svgen-probe-" + std::to_string(getpid()))).string();
    const int fd = open(probe.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0644);
    if (fd < 0) throw UsageError(what + std::strerror(errno));
    const bool written = write(fd, "x", 1) == 1;
    const int writeErrno = errno;
    close(fd);
    unlink(probe.c_str());
    if (!written) throw UsageError(what + std::strerror(writeErrno));
}

void OutputFiles::folder(const std::string& dir, const std::string& flag) {
    if (dir.empty()) throw UsageError(flag + ": the path is empty");
    std::error_code ec;
    std::vector<std::filesystem::path> missing;
    for (std::filesystem::path p = std::filesystem::absolute(dir, ec); !p.empty() && !std::filesystem::exists(p, ec); p = p.parent_path()) {
        missing.push_back(p);
        if (p == p.parent_path()) break;
    }
    for (auto it = missing.rbegin(); it != missing.rend(); ++it) {
        if (!std::filesystem::create_directory(*it, ec) && ec)
            throw UsageError(flag + ": cannot create '" + dir + "': " + ec.message());
        madeFolders_.push_back(it->string());
    }
    if (!std::filesystem::is_directory(dir, ec)) throw UsageError(flag + ": '" + dir + "' is not a folder");
    check((std::filesystem::path(dir) / "probe").string(), flag);
}

std::string OutputFiles::add(const std::string& target) {
    const std::filesystem::path t(target);
    const std::string name = ".svgen-" + std::to_string(getpid()) + "-" + std::to_string(serial_++) + "-" + t.filename().string();
    Entry* e = new Entry;
    e->target = target;
    e->temp = (folderOf(target) / name).string();
    e->next = entries_;
    entries_ = e;
    g_head.store(e);
    return e->temp;
}

void OutputFiles::commit() {
    std::vector<Entry*> order;
    for (Entry* e = entries_; e; e = e->next)
        if (e->live.load()) order.push_back(e);
    for (auto it = order.rbegin(); it != order.rend(); ++it) {
        Entry* e = *it;
        std::error_code ec;
        if (!std::filesystem::exists(e->temp, ec)) {  // a writer that skipped its file: nothing to rename
            e->live.store(false);
            continue;
        }
        if (std::rename(e->temp.c_str(), e->target.c_str()) != 0)
            throw UsageError("cannot write '" + e->target + "': " + std::strerror(errno));
        e->live.store(false);
    }
    committed_ = true;
}

void writeText(const std::string& path, const std::string& text) {
    std::ofstream f(path, std::ios::binary | std::ios::trunc);
    f << text;
    f.close();
    if (!f) throw UsageError("cannot write '" + path + "'");
}

}  // namespace svgen::cli
