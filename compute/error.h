// The one way svgen's library reports a failure: it throws svgen::Error (never prints, never
// aborts). InvalidInput: what the caller passed breaks a documented contract (bad sizes, indices,
// settings); vk::VulkanError (compute/vk/check.h): the device failed or lacks something. Any other
// Error is an internal inconsistency worth a bug report.
#pragma once
#include <stdexcept>
#include <string>

namespace svgen {

struct Error : std::runtime_error {
    using std::runtime_error::runtime_error;
};

struct InvalidInput : Error {
    using Error::Error;
};

}  // namespace svgen
