/* SPDX-License-Identifier: GPL-3.0-or-later */
/* pl-json-locate.h: positions in JSON text, for error messages. Internal to core.
 *
 * cJSON keeps no source positions, so the loaders re-scan the text they
 * parsed to turn a JSON path ("cells[3].polygon") into a byte offset, and the
 * offset into a 1-based line and column. The scanner follows cJSON 1.7's
 * lexical rules (whitespace is any byte <= 32, a UTF-8 byte order mark may
 * open the text, a backslash in a string escapes the next byte), so it agrees
 * with the parser on every text the parser accepted. It is iterative and
 * bounds-checked: on text cJSON refused it still returns some offset inside
 * the text and never reads past `len`. */
#pragma once

#include <glib.h>

G_BEGIN_DECLS

/* Deepest nesting of arrays and objects any loader accepts. The scene format
 * itself needs 5 levels; cJSON's own limit (1000) recurses far deeper. */
#define PL_JSON_MAX_DEPTH 64

/* Scans text[0..len) and checks that arrays and objects nest at most
 * `max_depth` levels. Brackets inside strings do not count. Returns TRUE when
 * the limit holds; otherwise FALSE with *offset set to the bracket that opened
 * level max_depth + 1. An unterminated string ends the scan with TRUE (the
 * parser then reports it). */
gboolean pl_json_check_depth (const char *text, gsize len, guint max_depth, gsize *offset);

/* Byte offset of the value named by `path` in text[0..len): "name",
 * "cells[3]", "cells[3].polygon[2]", "" for the root. Components that do not
 * exist are dropped: the result is the offset of the deepest value on the
 * path that does exist (an object missing a field gives the object's offset).
 * The text should be one that cJSON accepted. */
gsize    pl_json_locate      (const char *text, gsize len, const char *path);

/* Finds the first syntax error in text[0..len) by JSON's grammar as cJSON 1.7
 * reads it (any byte <= 32 is whitespace, numbers are what strtod reads from
 * a run of [0-9+-.eE], raw control bytes may appear in strings). Returns a
 * static description ("expected ',' or '}'", "unexpected end of the file"...)
 * and its offset, or NULL when the grammar finds no error. cJSON reports
 * errors inside strings one byte late and says nothing of what it expected;
 * the loaders call this once cJSON has refused a text. Nesting beyond
 * PL_JSON_MAX_DEPTH is reported as an error too. */
const char *pl_json_syntax_error (const char *text, gsize len, gsize *offset);

/* 1-based line and column of byte `offset` (clamped to len). Lines end at
 * '\n'; columns count UTF-8 characters, so a tab or a multi-byte character is
 * one column. */
void     pl_json_line_column (const char *text, gsize len, gsize offset, guint *line, guint *column);

/* When `message` starts with a JSON path followed by ": " ("walls[2].height:
 * ..."), returns the length of the path; otherwise 0. */
gsize    pl_json_path_prefix (const char *message);

G_END_DECLS
