// Builds a ZIP archive in memory with libzip, for the tests and the fuzz target of the
// zipped-ACMI reader: one entry, stored or deflated. Header-only; returns "" when libzip
// refuses (it does not for any name or content, but a caller must not assume).
#pragma once

#include <zip.h>

#include <cstdio>
#include <string>
#include <string_view>

namespace skylit::testing {

inline std::string zipOf(const std::string& entryName, std::string_view content, bool deflate = true) {
    zip_error_t err;
    zip_error_init(&err);
    zip_source_t* out = zip_source_buffer_create(nullptr, 0, 0, &err);
    zip_error_fini(&err);
    if (!out) return "";
    zip_t* za = zip_open_from_source(out, ZIP_TRUNCATE, nullptr);
    if (!za) {
        zip_source_free(out);
        return "";
    }
    zip_source_keep(out);  // zip_close frees the archive, not the buffer it wrote
    zip_source_t* entry = zip_source_buffer(za, content.data(), content.size(), 0);
    const zip_int64_t idx = entry ? zip_file_add(za, entryName.c_str(), entry, ZIP_FL_OVERWRITE) : -1;
    if (idx < 0) {
        if (entry) zip_source_free(entry);
        zip_discard(za);
        zip_source_free(out);
        return "";
    }
    zip_set_file_compression(za, static_cast<zip_uint64_t>(idx), deflate ? ZIP_CM_DEFLATE : ZIP_CM_STORE, 0);
    std::string bytes;
    if (zip_close(za) == 0 && zip_source_open(out) == 0) {
        zip_source_seek(out, 0, SEEK_END);
        const zip_int64_t size = zip_source_tell(out);
        zip_source_seek(out, 0, SEEK_SET);
        if (size > 0) {
            bytes.resize(static_cast<std::size_t>(size));
            if (zip_source_read(out, bytes.data(), static_cast<zip_uint64_t>(size)) != size) bytes.clear();
        }
        zip_source_close(out);
    } else {
        zip_discard(za);
    }
    zip_source_free(out);
    return bytes;
}

}  // namespace skylit::testing
