#pragma once
// One quoting function per place a string from a file can end up, each safe for any input
// (quotes, backquotes, '$', '@', backslashes, newlines, NUL, any length). They are the only
// way the harness writes such a string into a script, a command or a page.
#include <string>
#include <string_view>

namespace ttdyn::harness {

// A gnuplot string literal. gnuplot substitutes `command` backquotes and @macros on every command
// line except inside single-quoted strings, and processes backslashes only in double-quoted
// ones, so the text goes in single quotes with ' doubled (gnuplot's own escape). A newline would
// end the command and other control characters have no literal form: each becomes a space.
std::string gnuplot_quoted(std::string_view s);

// A word for /bin/sh: single quotes, within which the shell expands nothing; an embedded ' is
// written '\'' (close, escaped quote, reopen). NUL cannot be passed to a shell: it is refused.
std::string shell_quoted(std::string_view s);

// Text for HTML element content and (double- or single-quoted) attribute values: & < > " '
// become entities, control characters other than tab and newline become U+FFFD.
std::string html_escaped(std::string_view s);

// Text for XML 1.0 element content and (double- or single-quoted) attribute values, as in a
// JUnit file: & < > " ' become entities; tab, newline and CR become character references, so an
// attribute keeps them (a parser turns a literal one into a space, XML 1.0 §3.3.3); the other
// control characters (no XML 1.0 document may hold them, §2.2 "Char"; DEL is discouraged there),
// U+FFFE, U+FFFF and bytes that are not well-formed UTF-8 (a parser must reject the file, §4.3.3)
// become U+FFFD.
std::string xml_escaped(std::string_view s);

// `s` on one line: every control character (newline, CR, NUL, …) becomes a space. For comments
// in data files (a newline there would start a line the reader parses as data).
std::string single_line(std::string_view s);

}  // namespace ttdyn::harness
