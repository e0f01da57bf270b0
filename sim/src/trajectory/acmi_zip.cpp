// Zipped Tacview ACMI (.zip.acmi): a ZIP archive holding one .txt.acmi, read from memory
// with libzip and handed to the text loader. Inflation is bounded (a zip bomb must fail,
// not exhaust memory): the entry may not grow past limits::kMaxAcmiInflatedBytes (a ratio
// cap cannot stop a bomb, since deflate reaches about 1032:1 and real text compresses
// 10-30:1), and the bound is enforced on the bytes actually inflated, not on the size the
// archive claims. Stored and deflated entries are accepted; CRC errors, other
// compression methods and encrypted entries fail with the entry's name.
#include <zip.h>

#include <algorithm>
#include <memory>

#include "sim/input_limits.h"
#include "trajectory/common.h"

namespace skylit::sim::traj {

void loadAcmiZip(std::string_view bytes, LoadContext& ctx) {
    zip_error_t err;
    zip_error_init(&err);
    zip_source_t* src = zip_source_buffer_create(bytes.data(), bytes.size(), 0, &err);
    if (!src) {
        std::string m = zip_error_strerror(&err);
        zip_error_fini(&err);
        ctx.fail(0, 0, "cannot read as a ZIP archive: " + m);
    }
    zip_t* za = zip_open_from_source(src, ZIP_RDONLY | ZIP_CHECKCONS, &err);
    if (!za) {
        zip_source_free(src);
        std::string m = zip_error_strerror(&err);
        zip_error_fini(&err);
        ctx.fail(0, 0, "expected a ZIP archive holding one .txt.acmi: " + m);
    }
    zip_error_fini(&err);
    std::unique_ptr<zip_t, int (*)(zip_t*)> guard(za, zip_close);

    zip_int64_t n = zip_get_num_entries(za, 0);
    zip_int64_t chosen = -1;
    long acmiCount = 0;
    std::string chosenName;
    for (zip_int64_t i = 0; i < n; ++i) {
        const char* name = zip_get_name(za, static_cast<zip_uint64_t>(i), 0);
        if (!name) continue;
        std::string_view nm(name);
        if (nm.size() >= 5 && iequals(nm.substr(nm.size() - 5), ".acmi")) {
            ++acmiCount;
            if (chosen < 0) {
                chosen = i;
                chosenName = name;
            }
        }
    }
    if (chosen < 0) ctx.fail(0, 0, "archive has no .acmi entry (" + std::to_string(n) + " entries)");
    if (acmiCount > 1 || n > 1)
        ctx.warn(0, "archive has " + std::to_string(n) + " entries; using " + quoted(chosenName));

    zip_stat_t st;
    zip_stat_init(&st);
    if (zip_stat_index(za, static_cast<zip_uint64_t>(chosen), 0, &st) != 0)
        ctx.fail(0, 0, "cannot read entry " + quoted(chosenName));
    if ((st.valid & ZIP_STAT_COMP_METHOD) && st.comp_method != ZIP_CM_STORE && st.comp_method != ZIP_CM_DEFLATE)
        ctx.fail(0, 0,
                 "entry " + quoted(chosenName) + " uses compression method " + std::to_string(st.comp_method) +
                     "; expected stored (0) or deflate (8)");
    if ((st.valid & ZIP_STAT_ENCRYPTION_METHOD) && st.encryption_method != ZIP_EM_NONE)
        ctx.fail(0, 0, "entry " + quoted(chosenName) + " is encrypted; expected a plain entry");

    const std::size_t cap = std::min<std::size_t>(ctx.options().maxInflatedBytes, limits::kMaxAcmiInflatedBytes);

    zip_file_t* zf = zip_fopen_index(za, static_cast<zip_uint64_t>(chosen), 0);
    if (!zf) ctx.fail(0, 0, "cannot open entry " + quoted(chosenName) + ": " + zip_strerror(za));
    std::unique_ptr<zip_file_t, int (*)(zip_file_t*)> fguard(zf, zip_fclose);
    std::string text;
    if ((st.valid & ZIP_STAT_SIZE) && st.size <= cap) text.reserve(static_cast<std::size_t>(st.size));
    char buf[1 << 16];
    while (true) {
        zip_int64_t got = zip_fread(zf, buf, sizeof buf);
        if (got < 0) ctx.fail(0, 0, "entry " + quoted(chosenName) + " is damaged (" + zip_file_strerror(zf) + ")");
        if (got == 0) break;
        if (text.size() + static_cast<std::size_t>(got) > cap)
            ctx.fail(0, 0,
                     "entry " + quoted(chosenName) + " inflates past " + std::to_string(cap) + " bytes, the " +
                         limits::limitMessage("kMaxAcmiInflatedBytes", cap,
                                              "unzip the archive and load the .txt.acmi, "
                                              "which only kMaxInputFileBytes bounds"));
        text.append(buf, static_cast<std::size_t>(got));
    }
    fguard.reset();
    guard.reset();
    // Errors from the text name the entry, so the user knows which file inside is meant.
    std::string outer = ctx.file();
    ctx.setFileForMessages(outer + "!" + chosenName);
    loadAcmiText(text, ctx);
    ctx.setFileForMessages(outer);
}

}  // namespace skylit::sim::traj
