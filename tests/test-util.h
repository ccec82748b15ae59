/* SPDX-License-Identifier: GPL-3.0-or-later */
/* test-util.h: small helpers that test programs of any suite share (core,
 * render, UI alike), so it needs GLib only. Header-only: each function is
 * static inline, and a program includes what it uses. The helpers are
 * named test_util_*. */
#pragma once

#include <glib.h>

/* The number of lines of `text` (NULL fails the test), counted as its
 * newline characters. The CSV files the tests read (the statistics export,
 * the benchmark's frames) end every row, header included, with '\n', so
 * this is their row count; a last row cut short of its newline is not
 * counted, which a test comparing counts then reports. */
static inline guint
test_util_count_lines (const char *text)
{
  g_assert_nonnull (text);
  guint n = 0;
  for (const char *p = text; *p; p++)
    n += *p == '\n';
  return n;
}
