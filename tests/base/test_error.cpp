// InputError's message: the location as file:line:col (what is unknown is left out), control
// bytes from the input escaped so that they cannot reach a terminal, and a huge message cut
// in the middle so that an 8 MB name does not make an 8 MB error.
#include <gtest/gtest.h>

#include <string>

#include "base/error.h"

namespace {

using skylit::InputError;

TEST(InputError, FormatsTheLocationItKnows) {
    const InputError e("scene.toml", 3, 4, "bad colour; expected #rrggbb");
    EXPECT_STREQ(e.what(), "scene.toml:3:4: bad colour; expected #rrggbb");
    EXPECT_EQ(e.file(), "scene.toml");
    EXPECT_EQ(e.line(), 3);
    EXPECT_EQ(e.column(), 4);
    EXPECT_STREQ(InputError("scene.toml", 3, 0, "m").what(), "scene.toml:3: m");
    EXPECT_STREQ(InputError("scene.toml", 0, 4, "m").what(), "scene.toml: m");  // no column without a line
    EXPECT_STREQ(InputError("m").what(), "m");
}

// Raw bytes from a file reached the terminal in messages (an escape sequence could recolour
// or retitle it); InputError escapes them in the file name and in the message.
TEST(InputError, ControlBytesAreEscaped) {
    const InputError e("esc\x1b[31m.acmi", 1, 0, "field \"\x1b]0;owned\x07\"");
    EXPECT_STREQ(e.what(), "esc\\x1B[31m.acmi:1: field \"\\x1B]0;owned\\x07\"");
    // C1 controls as UTF-8 (U+009B is a CSI on many terminals) too; other UTF-8 passes, as
    // do newline and tab.
    EXPECT_EQ(skylit::escapeControlBytes("a\xC2\x9B"
                                         "b \xC3\xA9\n\t\x7F"),
              "a\\xC2\\x9Bb \xC3\xA9\n\t\\x7F");
}

// A message quoting a huge input is cut in the middle (an 8 MB unknown name once made an
// 8 MB error), at character boundaries, keeping the location and the reason at its end.
TEST(InputError, HugeMessagesAreCutInTheMiddleWithACount) {
    const std::string name(10'000, 'n');
    const InputError e("f.toml", 3, 4, "no object \"" + name + "\"; expected one of the scene's");
    const std::string m = e.what();
    EXPECT_EQ(m.rfind("f.toml:3:4: no object \"nnn", 0), 0u) << m.substr(0, 80);
    EXPECT_LT(m.size(), 3200u);
    EXPECT_NE(m.find(" bytes left out] ... "), std::string::npos);
    EXPECT_NE(m.find("\"; expected one of the scene's"), std::string::npos);
    // Never inside a UTF-8 sequence: 2-byte characters are cut between characters.
    std::string accents;
    for (int i = 0; i < 3000; ++i) accents += "\xC3\xA9";
    const std::string c = skylit::cutLongMessage(accents);
    const std::size_t head = c.find(" ... [");
    ASSERT_NE(head, std::string::npos);
    EXPECT_EQ(head % 2, 0u);
    EXPECT_EQ((c.size() - (c.find("] ... ") + 6)) % 2, 0u);
    EXPECT_EQ(skylit::cutLongMessage("short"), "short");
}

}  // namespace
