// Private to scene: strict checks of OFF and PLY files, run on the bytes before OpenMesh
// sees them. OpenMesh 9's readers trust their input: they reserve what a header claims,
// push one handle per corner a face record claims whether or not the file holds it, and
// when a token fails to parse their stream stops but their loops go on (repeating the last
// count for every later face, or looping forever on a truncated PLY header). These checks
// walk the file exactly as those readers will (token by token as operator>> reads text,
// byte by byte for binary, starting binary PLY data where OpenMesh's reader does), and
// refuse, as a located InputError, anything on which the reader would go wrong: a count
// over its limit in sim/input_limits.h or over what the bytes left could hold, a token
// that is not the number the reader expects, a vertex index out of range, or a layout the
// reader misreads (list properties it skips as one value, x/y/z of a type it cannot
// convert). A file that passes is read by OpenMesh in time and memory linear in its size.
#pragma once

#include <cstddef>
#include <string>
#include <string_view>

namespace skylit::scene::detail {

// What a checked header declared.
struct MeshLayout {
    std::size_t vertices = 0;
    std::size_t faces = 0;
};

// `file` names the file in messages; `all` is its whole content.
MeshLayout checkOffLayout(const std::string& file, std::string_view all);
MeshLayout checkPlyLayout(const std::string& file, std::string_view all);

}  // namespace skylit::scene::detail
