#pragma once
// Where `lgp` finds the shipped assets when the user names none.

#include <string>

namespace lgp::app {

/// The tower domain when --domain is not given: beside the working directory's assets, or the
/// source tree's assets seen from the executable (build-*/bin/lgp). Returns the path as found
/// (relative to the working directory or the executable). Throws InputError (field "--domain")
/// listing where it looked.
std::string findTowerDomain();

}  // namespace lgp::app
