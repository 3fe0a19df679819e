// core/quoting.h: names as data in generated text (docs/rendering.md, "Hostile names").
#include <string>

#include <catch2/catch.hpp>

#include "core/error.h"
#include "core/quoting.h"

using namespace flypath;

TEST_CASE("shellQuote keeps plain words and single-quotes the rest", "[quoting]") {
    CHECK(shellQuote("frames/frame_0001.png") == "frames/frame_0001.png");
    CHECK(shellQuote("") == "''");
    CHECK(shellQuote("a b") == "'a b'");
    CHECK(shellQuote("it's $(x)\n") == "'it'\\''s $(x)\n'");
}

TEST_CASE("pythonString is ASCII and decodes as os.fsdecode does", "[quoting]") {
    CHECK(pythonString("plain.yaml") == "\"plain.yaml\"");
    CHECK(pythonString("a\"b\\c") == "\"a\\\"b\\\\c\"");
    // Line breaks and other control characters never appear raw: no comment or string ends.
    CHECK(pythonString("a\nb\r\t\x7f") == "\"a\\x0ab\\x0d\\x09\\x7f\"");
    // UTF-8 as code points (é, U+2028, U+1F600).
    CHECK(pythonString("\xc3\xa9") == "\"\\u00e9\"");
    CHECK(pythonString("\xe2\x80\xa8") == "\"\\u2028\"");
    CHECK(pythonString("\xf0\x9f\x98\x80") == "\"\\U0001f600\"");
    // Bytes that are not UTF-8 as surrogateescape does: each byte b as U+DC00 + b, the way
    // Python's decoder splits them (a truncated sequence, an overlong form, a surrogate).
    CHECK(pythonString("\xff\xfe") == "\"\\udcff\\udcfe\"");
    CHECK(pythonString("\xe2\x82"
                       "A") == "\"\\udce2\\udc82A\"");
    CHECK(pythonString("\xc0\x80") == "\"\\udcc0\\udc80\"");
    CHECK(pythonString("\xed\xa0\x80") == "\"\\udced\\udca0\\udc80\"");
    CHECK(pythonString("\xf4\x90\x80\x80") == "\"\\udcf4\\udc90\\udc80\\udc80\"");
}

TEST_CASE("commentName and isUtf8", "[quoting]") {
    CHECK(commentName("tiny.yaml") == "tiny.yaml");
    CHECK(commentName("a\nfps: 1000") == "\"a\\x0afps: 1000\"");
    CHECK(isUtf8("plain \xc3\xa9 \xf0\x9f\x98\x80"));
    CHECK_FALSE(isUtf8("\xff"));
    CHECK_FALSE(isUtf8("\xc3"));
    CHECK_FALSE(isUtf8("\xed\xa0\x80"));
}

TEST_CASE("ffmpeg's concat list quotes names and refuses line breaks", "[quoting]") {
    CHECK(ffmpegConcatQuoted("frames/it's.png") == "'frames/it'\\''s.png'");
    CHECK_THROWS_AS(ffmpegConcatQuoted("a\nb.png"), Error);
    CHECK_THROWS_AS(ffmpegConcatQuoted("a\rb.png"), Error);
}
