#pragma once
/// Names as data in the text flypath writes for other languages: one quoting function per
/// language, so that a file or folder name (whatever its bytes) lands in a script as the
/// value it is, never as code (docs/rendering.md, "Reliability").

#include <string>

namespace flypath {

/// `word` as one sh word that means exactly `word`: as is when it holds only
/// characters sh never interprets (letters, digits, `+-_./=:,`), else in single
/// quotes, a quote itself written `'\''`. Spaces, `$(`, backquotes, newlines
/// and `'` in folder names are safe.
std::string shellQuote(const std::string& word);

/// `bytes` as a Python string literal, ASCII only, that evaluates to the str Python gives a
/// file name of these bytes (os.fsdecode: UTF-8, each byte that is not as U+DC00 + byte):
/// printable ASCII as is (`\` and `"` escaped), everything else as \xNN, \uNNNN or
/// \UNNNNNNNN. It never holds a line break, so it is also how a name is written in a
/// `#` comment of Python, sh or YAML.
std::string pythonString(const std::string& bytes);

/// A name for a `#` comment in Python, sh or YAML: as is when it is printable ASCII, else
/// pythonString(name), so that no byte of it can end the comment.
std::string commentName(const std::string& name);

/// A file name for ffmpeg's concat list (`file '...'`): in single quotes, a quote itself
/// as '\''. A line break cannot be written there: throws Error(BadInput) naming the file.
std::string ffmpegConcatQuoted(const std::string& name);

/// `text` as HTML text or a quoted attribute value: `&`, `<`, `>` and `"` as entities, and
/// bytes that are not UTF-8 (a file name is any bytes; the page is UTF-8) and control
/// characters other than tab and newline as U+FFFD, as the report's JSON writes them.
std::string htmlEscaped(const std::string& text);

/// Whether `bytes` is UTF-8 text (no overlong forms, surrogates or code points past
/// U+10FFFF), as YAML and JSON files must be.
bool isUtf8(const std::string& bytes);

}  // namespace flypath
