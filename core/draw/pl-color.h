/* SPDX-License-Identifier: GPL-3.0-or-later */
/* pl-color.h: the colour type of the cairo painters. */
#pragma once

#include <glib.h>

G_BEGIN_DECLS

/* Non-premultiplied components in [0, 1]. */
typedef struct { double r, g, b, a; } PlRgba;

/* 0xRRGGBB with alpha a. */
static inline PlRgba
pl_rgba_from_hex (guint32 hex, double a)
{
  PlRgba c = { ((hex >> 16) & 0xff) / 255.0, ((hex >> 8) & 0xff) / 255.0, (hex & 0xff) / 255.0, a };
  return c;
}

G_END_DECLS
