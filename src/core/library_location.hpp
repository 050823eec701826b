#pragma once
// Where the running libcolibri is (private to the library). The plugin folder
// and the data folder are found relative to it, so that an installed colibri
// finds its own files wherever it was installed, and a build tree, laid out
// like the install (<build>/lib, <build>/share/colibri), finds the build's —
// and neither ever looks at the other's.

#include <string>

namespace colibri::internal {

/// The folder holding the file that holds this code (libcolibri.so, or the
/// executable of a static build), "" if the loader cannot tell.
std::string LibraryDir();

}  // namespace colibri::internal
