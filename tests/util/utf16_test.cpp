// UTF-8 to UTF-16 and back, against code units worked out by hand from the Unicode code points.
#include "util/utf16.hpp"

#include <gtest/gtest.h>

namespace blocksim {
namespace {

TEST(Utf16, BmpCharactersAreOneUnitEach) {
  // θ U+03B8 (CE B8), ₁ U+2081 (E2 82 81)
  EXPECT_EQ(utf8_to_utf16("\xCE\xB8\xE2\x82\x81 (rad)"), (std::u16string{0x03B8, 0x2081, ' ', '(', 'r', 'a', 'd', ')'}));
  EXPECT_EQ(utf8_to_utf16(""), u"");
}

TEST(Utf16, CharactersBeyondTheBmpTakeASurrogatePair) {
  // U+1F600 (F0 9F 98 80): 0x1F600 - 0x10000 = 0xF600 -> high 0xD800 + 0x3D, low 0xDC00 + 0x200
  EXPECT_EQ(utf8_to_utf16("\xF0\x9F\x98\x80"), (std::u16string{0xD83D, 0xDE00}));
  EXPECT_EQ(utf16_to_utf8(std::u16string{0xD83D, 0xDE00}), "\xF0\x9F\x98\x80");
}

TEST(Utf16, RoundTripsEveryKindOfCharacter) {
  const std::string text = "a\xC3\xA9\xE2\x82\xAC\xF0\x9F\x98\x80\xF4\x8F\xBF\xBF";  // a é € 😀 U+10FFFF
  EXPECT_EQ(utf16_to_utf8(utf8_to_utf16(text)), text);
}

TEST(Utf16, WhatIsNotUtf8BecomesTheReplacementCharacter) {
  EXPECT_EQ(utf8_to_utf16("a\xFF" "b"), (std::u16string{'a', 0xFFFD, 'b'}));
  EXPECT_EQ(utf8_to_utf16("\xC0\xAF"), (std::u16string{0xFFFD, 0xFFFD}));  // an overlong '/'
  EXPECT_EQ(utf8_to_utf16("\xED\xA0\x80"), (std::u16string{0xFFFD, 0xFFFD, 0xFFFD}));  // a surrogate
  EXPECT_EQ(utf8_to_utf16("\xE2\x82"), (std::u16string{0xFFFD, 0xFFFD}));  // cut short
  EXPECT_EQ(utf16_to_utf8(std::u16string{0xDC00, 'x'}), "\xEF\xBF\xBDx");  // an unpaired low surrogate
  EXPECT_EQ(utf16_to_utf8(std::u16string{0xD83D}), "\xEF\xBF\xBD");        // a high one at the end
}

}  // namespace
}  // namespace blocksim
