// OFF and PLY layout checks (mesh_layout.h): a walk over the bytes that mirrors what
// OpenMesh 9's OFFReader and PLYReader will do with them, refusing each count, token or
// layout on which those readers would allocate without bound, loop without end, or lose
// their place. Every walk is linear in the file's size, and every count is compared with
// its limit and with the bytes left before the walk relies on it.
#include "mesh_layout.h"

#include <algorithm>
#include <array>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <vector>

#include "base/error.h"
#include "sim/input_limits.h"

namespace skylit::scene::detail {
namespace {

using limits::limitMessage;

bool isSpace(char c) {
    return c == ' ' || c == '\t' || c == '\n' || c == '\r' || c == '\v' || c == '\f';
}

// Tokens of a text as operator>> reads them (separated by any whitespace, newlines
// included), with line and column for messages; and raw bytes for binary bodies.
class Cursor {
public:
    Cursor(const std::string& file, std::string_view all) : file_(file), all_(all) {}

    // The next token; empty at the end of the file.
    std::string_view token() {
        while (pos_ < all_.size() && isSpace(all_[pos_])) step();
        tokLine_ = line_;
        tokCol_ = static_cast<long>(pos_ - lineStart_ + 1);
        const std::size_t start = pos_;
        while (pos_ < all_.size() && !isSpace(all_[pos_])) ++pos_;
        return all_.substr(start, pos_ - start);
    }
    // A token that must be there: `what` says what was expected.
    std::string_view need(const std::string& what) {
        const std::string_view t = token();
        if (t.empty()) fail("the file ends where " + what + " was expected");
        return t;
    }
    // As std::getline: the rest of the line, and its newline.
    std::string_view restOfLine() {
        std::size_t end = all_.find('\n', pos_);
        if (end == std::string_view::npos) end = all_.size();
        const std::string_view rest = all_.substr(pos_, end - pos_);
        pos_ = end;
        if (pos_ < all_.size()) step();
        return rest;
    }

    std::size_t pos() const { return pos_; }
    std::size_t left() const { return all_.size() - pos_; }
    long line() const { return line_; }
    std::string_view all() const { return all_; }
    const std::string& file() const { return file_; }

    // Messages at the last token (text) or without a line (binary).
    [[noreturn]] void fail(const std::string& message) const { throw InputError(file_, tokLine_, tokCol_, message); }
    [[noreturn]] void failAtLine(const std::string& message) const { throw InputError(file_, line_, 0, message); }

    // Unsigned decimal integer token (digits only), at most `max`.
    std::uint64_t unsignedToken(const std::string& what, std::uint64_t max) {
        const std::string_view t = need(what);
        std::uint64_t v = 0;
        const auto [end, ec] = std::from_chars(t.data(), t.data() + t.size(), v);
        if (ec == std::errc::result_out_of_range || (ec == std::errc() && end == t.data() + t.size() && v > max)) {
            fail(what + " '" + std::string(t) + "' is too large; expected at most " + std::to_string(max));
        }
        if (ec != std::errc() || end != t.data() + t.size()) {
            fail(what + " '" + std::string(t) + "' is not an unsigned integer; expected " + what);
        }
        return v;
    }
    // Signed decimal integer token that fits an int32.
    void intToken(const std::string& what) {
        const std::string_view t = need(what);
        std::int32_t v = 0;
        const auto [end, ec] = std::from_chars(t.data(), t.data() + t.size(), v);
        if (ec != std::errc() || end != t.data() + t.size()) {
            fail(what + " '" + std::string(t) + "' is not a 32-bit integer; expected an integer");
        }
    }
    // Decimal number that a float reader takes: finite and within float range ("1e39" and
    // "nan" make the reader's stream fail, and every later value with it).
    double floatToken(const std::string& what) {
        const std::string_view t = need(what);
        std::string_view s = t;
        if (!s.empty() && s.front() == '+') s.remove_prefix(1);
        double v = 0.0;
        const auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
        if (ec != std::errc() || end != s.data() + s.size()) {
            fail(what + " '" + std::string(t) + "' is not a number; expected a finite decimal number");
        }
        if (!std::isfinite(v) || std::fabs(v) > std::numeric_limits<float>::max()) {
            fail(what + " '" + std::string(t) + "' is not a finite float; expected a finite number");
        }
        return v;
    }

    // Binary reads. `need` bytes must be left; the message says what was being read.
    void requireBytes(std::uint64_t n, const std::string& what) const {
        if (n > left()) {
            throw InputError(file_, 0, 0,
                             what + " needs " + std::to_string(n) + " bytes at byte offset " + std::to_string(pos_) +
                                 ", but only " + std::to_string(left()) + " are left in the file");
        }
    }
    template <class T>
    T read(bool bigEndian, const std::string& what) {
        requireBytes(sizeof(T), what);
        std::array<unsigned char, sizeof(T)> b;
        std::memcpy(b.data(), all_.data() + pos_, sizeof(T));
        if (bigEndian) std::reverse(b.begin(), b.end());
        T v;
        std::memcpy(&v, b.data(), sizeof(T));
        pos_ += sizeof(T);
        return v;
    }
    void skip(std::uint64_t n, const std::string& what) {
        requireBytes(n, what);
        pos_ += static_cast<std::size_t>(n);
    }
    void seek(std::size_t p) { pos_ = p; }

private:
    void step() {
        if (all_[pos_] == '\n') {
            ++line_;
            lineStart_ = pos_ + 1;
        }
        ++pos_;
    }

    const std::string& file_;
    std::string_view all_;
    std::size_t pos_ = 0, lineStart_ = 0;
    long line_ = 1, tokLine_ = 0, tokCol_ = 0;
};

// A header's count against its limit and against the bytes left: each record takes at
// least minBytes, so no honest file claims more than left / minBytes of them.
void checkCount(const Cursor& c, std::uint64_t count, const char* what, std::string_view limitName, std::uint64_t limit,
                std::uint64_t minBytes) {
    if (count > limit) {
        c.fail(std::to_string(count) + " " + what + " is over the " + limitMessage(limitName, limit));
    }
    if (minBytes == 0) minBytes = 1;
    if (count > c.left() / minBytes) {
        c.fail("claims " + std::to_string(count) + " " + what + ", more than the " + std::to_string(c.left()) +
               " bytes left in the file can hold (at least " + std::to_string(minBytes) +
               " bytes each); expected the counts of the records that follow");
    }
}

void checkCorners(const Cursor& c, std::uint64_t n, std::uint64_t bytesEach) {
    if (n > limits::kMaxPolygonCorners) {
        c.fail("a face of " + std::to_string(n) + " corners is over the " +
               limitMessage("kMaxPolygonCorners", limits::kMaxPolygonCorners));
    }
    if (n > c.left() / bytesEach) {
        c.fail("a face claims " + std::to_string(n) + " corners, more than the " + std::to_string(c.left()) +
               " bytes left in the file can hold; expected its vertex indices to follow");
    }
}

[[noreturn]] void badIndex(const Cursor& c, std::uint64_t face, std::uint64_t index, std::uint64_t vertices) {
    c.fail("face " + std::to_string(face + 1) + " refers to a vertex that does not exist (index " +
           std::to_string(index) + "; the file has " + std::to_string(vertices) +
           "); expected indices of vertex records, from 0");
}

// ---- OFF -----------------------------------------------------------------------------

MeshLayout checkOffBinary(Cursor& c, bool normals, bool colours, bool texcoords) {
    // OFFReader::read_binary: little-endian uint32 counts; per vertex float32 x y z, then
    // normal (3 float32), colour (3 uint32: skylit asks for no alpha, no float colour),
    // texcoord (2 float32); per face a uint32 corner count and that many uint32 indices
    // (no face colours: skylit does not ask for them).
    const auto nV = c.read<std::uint32_t>(false, "the vertex count");
    const auto nF = c.read<std::uint32_t>(false, "the face count");
    c.read<std::uint32_t>(false, "the edge count");
    const std::uint64_t vertexBytes = 4u * (3u + (normals ? 3u : 0u) + (colours ? 3u : 0u) + (texcoords ? 2u : 0u));
    checkCount(c, nV, "vertices", "kMaxMeshVertices", limits::kMaxMeshVertices, vertexBytes);
    checkCount(c, nF, "faces", "kMaxMeshFaces", limits::kMaxMeshFaces, 4);
    c.requireBytes(vertexBytes * nV + 4ull * nF, std::to_string(nV) + " vertices and " + std::to_string(nF) + " faces");
    for (std::uint32_t i = 0; i < nV; ++i) {
        for (int k = 0; k < 3; ++k) {
            const float x = c.read<float>(false, "a vertex coordinate");
            if (!std::isfinite(x)) {
                throw InputError(c.file(), 0, 0,
                                 "vertex " + std::to_string(i) +
                                     " has a non-finite coordinate; expected finite float32 values");
            }
        }
        c.skip(vertexBytes - 12, "a vertex record");
    }
    for (std::uint32_t f = 0; f < nF; ++f) {
        const auto n = c.read<std::uint32_t>(false, "a face's corner count");
        if (n > limits::kMaxPolygonCorners) {
            throw InputError(c.file(), 0, 0,
                             "face " + std::to_string(f + 1) + " has " + std::to_string(n) + " corners, over the " +
                                 limitMessage("kMaxPolygonCorners", limits::kMaxPolygonCorners));
        }
        c.requireBytes(4ull * n, "face " + std::to_string(f + 1) + "'s " + std::to_string(n) + " corners");
        for (std::uint32_t k = 0; k < n; ++k) {
            const auto idx = c.read<std::uint32_t>(false, "a vertex index");
            if (idx >= nV) {
                throw InputError(c.file(), 0, 0,
                                 "face " + std::to_string(f + 1) + " refers to a vertex that does not exist (index " +
                                     std::to_string(idx) + "; the file has " + std::to_string(nV) +
                                     "); expected indices of vertex records, from 0");
            }
        }
    }
    return {nV, nF};
}

}  // namespace

MeshLayout checkOffLayout(const std::string& file, std::string_view all) {
    Cursor c(file, all);
    // OFFReader::can_u_read: [ST][C][N][4][n]OFF on the first line, " BINARY" after it.
    std::string_view header = c.restOfLine();
    if (!header.empty() && header.back() == '\r') header.remove_suffix(1);
    std::size_t p = 0;
    const bool texcoords = header.substr(0, 2) == "ST";
    if (texcoords) p += 2;
    const bool colours = p < header.size() && header[p] == 'C';
    if (colours) ++p;
    const bool normals = p < header.size() && header[p] == 'N';
    if (normals) ++p;
    if (p < header.size() && (header[p] == '4' || header[p] == 'n')) {
        throw InputError(file, 1, static_cast<long>(p + 1),
                         "4OFF and nOFF (vertices of other than 3 dimensions) are not supported; "
                         "expected OFF, COFF, NOFF or STOFF");
    }
    if (header.substr(p, 3) != "OFF") {
        throw InputError(file, 1, 1, "expected a first line [ST][C][N]OFF [BINARY]");
    }
    const bool binary = header.size() >= p + 10 && header.substr(p + 4, 6) == "BINARY";
    // OpenMesh ignores the rest of the first line and reads the counts from the next
    // one, so counts written on the first line would be misread: refuse them.
    std::string_view rest = header.substr(std::min(header.size(), p + (binary ? 10 : 3)));
    if (rest.find_first_not_of(" \t") != std::string_view::npos) {
        throw InputError(file, 1, static_cast<long>(p + 4),
                         "unexpected text after the OFF keyword; expected the counts "
                         "'vertices faces edges' on the next line");
    }
    if (binary) return checkOffBinary(c, normals, colours, texcoords);

    // OFFReader::read_ascii: the counts, then per vertex x y z [nx ny nz] and the rest of
    // its line (colour, texcoord), then per face its corner count and indices, and (COFF)
    // the rest of its line. A comment or a blank line is not skipped there.
    const std::uint64_t nV = c.unsignedToken("the vertex count", std::numeric_limits<std::uint64_t>::max());
    checkCount(c, nV, "vertices", "kMaxMeshVertices", limits::kMaxMeshVertices, 2 * (normals ? 6 : 3));
    const std::uint64_t nF = c.unsignedToken("the face count", std::numeric_limits<std::uint64_t>::max());
    checkCount(c, nF, "faces", "kMaxMeshFaces", limits::kMaxMeshFaces, 2);
    c.unsignedToken("the edge count", std::numeric_limits<std::uint32_t>::max());
    for (std::uint64_t i = 0; i < nV; ++i) {
        for (int k = 0; k < 3; ++k) c.floatToken("vertex coordinate");
        if (normals) {
            for (int k = 0; k < 3; ++k) c.floatToken("normal component");
        }
        c.restOfLine();
    }
    for (std::uint64_t f = 0; f < nF; ++f) {
        const std::uint64_t n = c.unsignedToken("the corner count of face " + std::to_string(f + 1),
                                                std::numeric_limits<std::uint64_t>::max());
        checkCorners(c, n, 2);
        for (std::uint64_t k = 0; k < n; ++k) {
            const std::uint64_t idx = c.unsignedToken("a vertex index", std::numeric_limits<std::uint32_t>::max());
            if (idx >= nV) badIndex(c, f, idx, nV);
        }
        if (colours) c.restOfLine();
    }
    return {static_cast<std::size_t>(nV), static_cast<std::size_t>(nF)};
}

// ---- PLY -----------------------------------------------------------------------------

namespace {

// PLYReader's value types, in the order its get_property_type tries them.
enum class PlyType { F32, F64, Float, Double, I8, U8, Char, UChar, I32, U32, Int, UInt, I16, U16, Short, UShort, None };
constexpr std::array<std::pair<std::string_view, PlyType>, 16> kPlyTypes = {{
    {"float32", PlyType::F32},
    {"float64", PlyType::F64},
    {"float", PlyType::Float},
    {"double", PlyType::Double},
    {"int8", PlyType::I8},
    {"uint8", PlyType::U8},
    {"char", PlyType::Char},
    {"uchar", PlyType::UChar},
    {"int32", PlyType::I32},
    {"uint32", PlyType::U32},
    {"int", PlyType::Int},
    {"uint", PlyType::UInt},
    {"int16", PlyType::I16},
    {"uint16", PlyType::U16},
    {"short", PlyType::Short},
    {"ushort", PlyType::UShort},
}};

PlyType typeNamed(std::string_view s) {
    for (const auto& [name, t] : kPlyTypes) {
        if (name == s) return t;
    }
    return PlyType::None;
}
bool isFloatType(PlyType t) {
    return t == PlyType::F32 || t == PlyType::F64 || t == PlyType::Float || t == PlyType::Double;
}
bool isFloat32(PlyType t) {
    return t == PlyType::F32 || t == PlyType::Float;
}
std::uint64_t sizeOf(PlyType t) {
    switch (t) {
        case PlyType::I8:
        case PlyType::U8:
        case PlyType::Char:
        case PlyType::UChar: return 1;
        case PlyType::I16:
        case PlyType::U16:
        case PlyType::Short:
        case PlyType::UShort: return 2;
        case PlyType::F64:
        case PlyType::Double: return 8;
        case PlyType::None: return 0;
        default: return 4;
    }
}

// What PLYReader does with a property.
enum class PlyRole { Coordinate, Float, Colour, TexNumber, Indices, TexCoords, Skipped };

struct PlyProperty {
    std::string name;
    PlyType type = PlyType::None;       // the value type (list entries for lists)
    PlyType countType = PlyType::None;  // lists only
    PlyRole role = PlyRole::Skipped;
    bool list = false;
};

struct PlyElement {
    enum Kind { Vertex, Face, Other } kind = Other;
    std::string name;
    std::uint64_t count = 0;
    long line = 0, column = 0;
    std::vector<PlyProperty> properties;
};

PlyRole roleOf(PlyElement::Kind kind, std::string_view name) {
    if (kind == PlyElement::Vertex) {
        if (name == "x" || name == "y" || name == "z") return PlyRole::Coordinate;
        if (name == "nx" || name == "ny" || name == "nz" || name == "u" || name == "s" || name == "v" || name == "t") {
            return PlyRole::Float;
        }
        if (name == "red" || name == "green" || name == "blue" || name == "alpha" || name == "diffuse_red" ||
            name == "diffuse_green" || name == "diffuse_blue") {
            return PlyRole::Colour;
        }
    } else if (kind == PlyElement::Face) {
        if (name == "red" || name == "green" || name == "blue" || name == "alpha") return PlyRole::Colour;
        if (name == "texnumber") return PlyRole::TexNumber;
    }
    return PlyRole::Skipped;
}

// One binary value as PLYReader's readInteger would see it, widened.
std::int64_t readBinaryInteger(Cursor& c, PlyType t, bool big, const std::string& what) {
    switch (t) {
        case PlyType::I8:
        case PlyType::Char: return c.read<std::int8_t>(big, what);
        case PlyType::U8:
        case PlyType::UChar: return c.read<std::uint8_t>(big, what);
        case PlyType::I16:
        case PlyType::Short: return c.read<std::int16_t>(big, what);
        case PlyType::U16:
        case PlyType::UShort: return c.read<std::uint16_t>(big, what);
        case PlyType::I32:
        case PlyType::Int: return c.read<std::int32_t>(big, what);
        default: return c.read<std::uint32_t>(big, what);
    }
}
double readBinaryFloat(Cursor& c, PlyType t, bool big, const std::string& what) {
    if (isFloat32(t)) return static_cast<double>(c.read<float>(big, what));
    return c.read<double>(big, what);
}

}  // namespace

MeshLayout checkPlyLayout(const std::string& file, std::string_view all) {
    Cursor c(file, all);
    std::string_view first = c.restOfLine();
    while (!first.empty() && isSpace(first.back())) first.remove_suffix(1);
    while (!first.empty() && isSpace(first.front())) first.remove_prefix(1);
    if (first != "ply" && first != "PLY") throw InputError(file, 1, 1, "expected 'ply' on the first line");
    c.need("'format'");
    const std::string fileType(c.need("the format (ascii, binary_little_endian or binary_big_endian)"));
    c.floatToken("the format version");
    const bool binary = fileType != "ascii";
    const bool big = fileType == "binary_big_endian";
    if (binary && !big && fileType != "binary_little_endian") {
        c.fail("unknown PLY format '" + fileType + "'; expected ascii, binary_little_endian or binary_big_endian");
    }

    // The header, keyword by keyword as PLYReader::can_u_read reads it. Binary data starts
    // where that reader puts it: 12 bytes ("\nend_header\n") after the end of what came
    // before the end_header keyword, or 14 after a "\r\n".
    std::vector<PlyElement> elements;
    PlyElement* vertex = nullptr;
    PlyElement* face = nullptr;
    std::size_t beforeEnd = c.pos();
    for (;;) {
        beforeEnd = c.pos();
        const std::string_view kw = c.token();
        if (kw.empty()) c.fail("the header has no end_header line");
        if (kw == "end_header") break;
        if (kw == "comment") {
            c.restOfLine();
        } else if (kw == "element") {
            PlyElement e;
            e.name = std::string(c.need("an element name"));
            e.line = c.line();
            e.count = c.unsignedToken("the count of element '" + e.name + "'",
                                      std::numeric_limits<std::uint32_t>::max());
            e.kind = e.name == "vertex" ? PlyElement::Vertex : e.name == "face" ? PlyElement::Face : PlyElement::Other;
            for (const auto& other : elements) {
                if (e.kind != PlyElement::Other && other.name == e.name) {
                    c.fail("a second '" + e.name + "' element; expected one");
                }
            }
            elements.push_back(std::move(e));
        } else if (kw == "property") {
            if (elements.empty()) c.fail("a property before any element; expected 'element <name> <count>' first");
            PlyElement& e = elements.back();
            PlyProperty p;
            const std::string_view t1 = c.need("a property type");
            if (t1 == "list") {
                p.list = true;
                const std::string_view ct = c.need("a list count type");
                p.countType = typeNamed(ct);
                if (ct != "uint8" && ct != "uint16" && ct != "uchar" && ct != "int") {
                    c.fail("list count type '" + std::string(ct) +
                           "' is not one OpenMesh reads; expected uchar, uint8, uint16 or int");
                }
                p.type = typeNamed(c.need("a list entry type"));
                if (p.type == PlyType::None) c.fail("unknown list entry type; expected a PLY scalar type");
                p.name = std::string(c.need("a property name"));
                const bool indices = p.name == "vertex_indices" || p.name == "vertex_index";
                if (e.kind != PlyElement::Face || !(indices || p.name == "texcoord")) {
                    c.fail("list property '" + p.name + "' of element '" + e.name +
                           "' is not supported; expected lists only as face vertex_indices or "
                           "texcoord");
                }
                if (indices) {
                    if (!e.properties.empty()) {
                        c.fail(
                            "face properties before vertex_indices are dropped by the reader; "
                            "expected vertex_indices first");
                    }
                    if (isFloatType(p.type))
                        c.fail("vertex_indices of a floating-point type; expected an integer type");
                    p.role = PlyRole::Indices;
                } else {
                    p.role = PlyRole::TexCoords;
                }
            } else {
                const std::string_view t2 = c.need("a property name");
                // PLYReader takes the type from either word (some writers swap them).
                PlyType type = PlyType::None;
                for (const auto& [name, t] : kPlyTypes) {
                    if (name == t1 || name == t2) {
                        type = t;
                        break;
                    }
                }
                if (type == PlyType::None) {
                    c.fail("property '" + std::string(t1) + " " + std::string(t2) +
                           "' has no known type; expected 'property <type> <name>'");
                }
                p.type = type;
                p.name = std::string(typeNamed(t1) != PlyType::None ? t2 : t1);
                p.role = roleOf(e.kind, p.name);
                if (e.kind == PlyElement::Face && e.properties.empty()) {
                    c.fail("face property '" + p.name +
                           "' before vertex_indices is dropped by the reader; expected "
                           "vertex_indices first");
                }
                if (binary && (p.role == PlyRole::Coordinate || p.role == PlyRole::Float) && !isFloatType(p.type)) {
                    c.fail("binary vertex property '" + p.name +
                           "' of an integer type is not read by OpenMesh; expected float or double");
                }
                if (binary && p.role == PlyRole::Colour && isFloatType(p.type) && !isFloat32(p.type)) {
                    c.fail("binary colour '" + p.name +
                           "' of type double is not read by OpenMesh; expected float or an integer "
                           "type");
                }
                if (p.role == PlyRole::TexNumber && isFloatType(p.type)) {
                    c.fail("texnumber of a floating-point type; expected an integer type");
                }
            }
            e.properties.push_back(std::move(p));
        }
        // Any other keyword (obj_info ...) is skipped one word at a time, as PLYReader does.
    }
    for (auto& e : elements) {
        if (e.kind == PlyElement::Vertex) vertex = &e;
        if (e.kind == PlyElement::Face) face = &e;
    }
    if (!vertex) c.fail("the header declares no vertex element; expected 'element vertex <count>'");
    int dimension = 0;
    for (const auto& p : vertex->properties) dimension += p.role == PlyRole::Coordinate;
    if (dimension != 3) c.fail("the vertex element needs properties x, y and z, once each");
    const std::uint64_t nVertices = vertex->count;
    if (nVertices > limits::kMaxMeshVertices) {
        throw InputError(file, vertex->line, 0,
                         std::to_string(nVertices) + " vertices is over the " +
                             limitMessage("kMaxMeshVertices", limits::kMaxMeshVertices));
    }
    if (face && face->count > limits::kMaxMeshFaces) {
        throw InputError(file, face->line, 0,
                         std::to_string(face->count) + " faces is over the " +
                             limitMessage("kMaxMeshFaces", limits::kMaxMeshFaces));
    }

    if (binary) {
        std::size_t start = beforeEnd + 12;
        if (beforeEnd + 1 < all.size() && all[beforeEnd] == '\r' && all[beforeEnd + 1] == '\n') start = beforeEnd + 14;
        if (start > all.size())
            throw InputError(file, c.line(), 0, "the file ends after its header; expected binary data");
        c.seek(start);
    }
    // The body, element by element up to and including the faces (the reader stops there).
    for (const auto& e : elements) {
        std::uint64_t minBytes = 0;
        for (const auto& p : e.properties) minBytes += binary ? sizeOf(p.list ? p.countType : p.type) : 2;
        if (e.count > c.left() / std::max<std::uint64_t>(minBytes, 1)) {
            throw InputError(file, e.line, 0,
                             "element '" + e.name + "' claims " + std::to_string(e.count) + " records, more than the " +
                                 std::to_string(c.left()) +
                                 " bytes left in the file can hold; expected the records that follow");
        }
        for (std::uint64_t r = 0; r < e.count; ++r) {
            for (const auto& p : e.properties) {
                if (!binary) {
                    switch (p.role) {
                        case PlyRole::Coordinate: c.floatToken("vertex coordinate"); break;
                        case PlyRole::Float: c.floatToken("vertex property '" + p.name + "'"); break;
                        case PlyRole::Colour:
                            if (isFloat32(p.type)) c.floatToken("colour '" + p.name + "'");
                            else c.intToken("colour '" + p.name + "'");
                            break;
                        case PlyRole::TexNumber:
                            c.unsignedToken("texnumber", std::numeric_limits<std::uint32_t>::max());
                            break;
                        case PlyRole::Indices: {
                            const std::uint64_t n = c.unsignedToken("a face's corner count",
                                                                    std::numeric_limits<std::uint32_t>::max());
                            checkCorners(c, n, 2);
                            for (std::uint64_t k = 0; k < n; ++k) {
                                const std::uint64_t idx = c.unsignedToken("a vertex index",
                                                                          std::numeric_limits<std::uint32_t>::max());
                                if (idx >= nVertices) badIndex(c, r, idx, nVertices);
                            }
                            break;
                        }
                        case PlyRole::TexCoords: {
                            const std::uint64_t n = c.unsignedToken("a texcoord count",
                                                                    std::numeric_limits<std::uint32_t>::max());
                            if (n > c.left() / 2)
                                c.fail("a texcoord list claims " + std::to_string(n) +
                                       " values, more than the bytes left in the file can hold");
                            for (std::uint64_t k = 0; k < n; ++k) c.need("a texcoord value");
                            break;
                        }
                        case PlyRole::Skipped: c.need("a value of '" + p.name + "'"); break;
                    }
                    continue;
                }
                switch (p.role) {
                    case PlyRole::Coordinate: {
                        const double v = readBinaryFloat(c, p.type, big, "a vertex coordinate");
                        if (!std::isfinite(v) || std::fabs(v) > std::numeric_limits<float>::max()) {
                            throw InputError(file, 0, 0,
                                             "vertex " + std::to_string(r) +
                                                 " has a non-finite coordinate; expected finite float values");
                        }
                        break;
                    }
                    case PlyRole::Float:
                        if (!isFloat32(p.type)) {
                            // Narrowed to float by the reader: keep it in range.
                            const double v = readBinaryFloat(c, p.type, big, "a vertex property");
                            if (std::fabs(v) > std::numeric_limits<float>::max()) {
                                throw InputError(file, 0, 0,
                                                 "vertex " + std::to_string(r) + " property '" + p.name +
                                                     "' is out of float range");
                            }
                        } else {
                            c.skip(4, "a vertex property");
                        }
                        break;
                    case PlyRole::Indices: {
                        const std::int64_t n = readBinaryInteger(c, p.countType, big, "a face's corner count");
                        if (n < 0)
                            throw InputError(file, 0, 0,
                                             "face " + std::to_string(r + 1) + " has a negative corner count");
                        if (static_cast<std::uint64_t>(n) > limits::kMaxPolygonCorners) {
                            throw InputError(file, 0, 0,
                                             "face " + std::to_string(r + 1) + " has " + std::to_string(n) +
                                                 " corners, over the " +
                                                 limitMessage("kMaxPolygonCorners", limits::kMaxPolygonCorners));
                        }
                        c.requireBytes(sizeOf(p.type) * static_cast<std::uint64_t>(n),
                                       "face " + std::to_string(r + 1) + "'s " + std::to_string(n) + " corners");
                        for (std::int64_t k = 0; k < n; ++k) {
                            const std::int64_t idx = readBinaryInteger(c, p.type, big, "a vertex index");
                            if (idx < 0 || static_cast<std::uint64_t>(idx) >= nVertices) {
                                throw InputError(file, 0, 0,
                                                 "face " + std::to_string(r + 1) +
                                                     " refers to a vertex that does not exist (index " +
                                                     std::to_string(idx) + "; the file has " +
                                                     std::to_string(nVertices) +
                                                     "); expected indices of vertex records, from 0");
                            }
                        }
                        break;
                    }
                    case PlyRole::TexCoords: {
                        const std::int64_t n = readBinaryInteger(c, p.countType, big, "a texcoord count");
                        if (n < 0) throw InputError(file, 0, 0, "a negative texcoord count");
                        c.skip(sizeOf(p.type) * static_cast<std::uint64_t>(n), "a texcoord list");
                        break;
                    }
                    default: c.skip(sizeOf(p.type), "a value of '" + p.name + "'"); break;
                }
            }
        }
        if (e.kind == PlyElement::Face) break;
    }
    return {static_cast<std::size_t>(nVertices), face ? static_cast<std::size_t>(face->count) : 0};
}

}  // namespace skylit::scene::detail
