#pragma once
// Where `lgp` finds the shipped assets when the user names none.

#include <string>

namespace lgp::app {

/// The tower domain when --domain is not given: beside the working directory's assets, or the
/// source tree's assets seen from the executable (build-*/bin/lgp). Returns the path as found
/// (relative to the working directory or the executable). Throws InputError (field "--domain")
/// listing where it looked.
std::string findTowerDomain();

/// A shipped asset by its path below assets/ (e.g. "scenes/reach7.yaml"), searched like the
/// tower domain. Throws InputError naming `field` and where it looked.
std::string findAsset(const std::string& relative, const std::string& field);

}  // namespace lgp::app
