/* SPDX-License-Identifier: GPL-3.0-or-later */
/* pl-follow.h: a widget following a source object (the document, the 3D
 * view) through its signals, the setter every panel has. */
#pragma once

#include <glib-object.h>

G_BEGIN_DECLS

/* Makes `*slot` (a strong reference owned by `owner`) `source` (NULL
 * allowed): drops every handler `owner` has on the old source, takes a
 * reference on the new one and connects the (signal name, GCallback) pairs
 * that follow `source`, up to a NULL name, with `owner` as their data
 * (g_signal_connect_object: they go when `owner` goes). FALSE, and nothing
 * done, when `*slot` already is `source`. */
gboolean pl_follow (gpointer owner, gpointer *slot, gpointer source, ...) G_GNUC_NULL_TERMINATED;

G_END_DECLS
