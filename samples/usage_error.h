// The error of a bad argument or unreadable input: one line for the user, exit status 2 in the CLI.
#pragma once
#include <stdexcept>

namespace svgen::cli {

// A usage problem the user can fix: reported on one line, exit status 2.
struct UsageError : std::runtime_error {
    using std::runtime_error::runtime_error;
};

}  // namespace svgen::cli
