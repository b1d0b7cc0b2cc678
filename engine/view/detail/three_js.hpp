// three.js r111 and its OrbitControls as Debian's libjs-three ships them, with the package's copyright
// file, compiled into apo (engine/view/CMakeLists.txt generates the definitions) so that the HTML view
// inlines them and opens without network access.
#pragma once

#include <string_view>

namespace apo::view::detail {

std::string_view three_js();
std::string_view orbit_controls_js();
/// /usr/share/doc/libjs-three/copyright, every "--" written "- -" (it is put in an HTML comment).
std::string_view three_licence();

}  // namespace apo::view::detail
